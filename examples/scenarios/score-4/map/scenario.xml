<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="2761" />
  <scenario:civilian scenario:location="2821" />
  <scenario:civilian scenario:location="2822" />
  <scenario:civilian scenario:location="2804" />
  <scenario:civilian scenario:location="2818" />
  <scenario:civilian scenario:location="2819" />
  <scenario:civilian scenario:location="2839" />
  <scenario:civilian scenario:location="2802" />
  <scenario:civilian scenario:location="2801" />
  <scenario:civilian scenario:location="2817" />
  <scenario:firebrigade scenario:location="2618" />
  <scenario:firebrigade scenario:location="2616" />
  <scenario:policeforce scenario:location="2660" />
  <scenario:policeforce scenario:location="2639" />
  <scenario:ambulanceteam scenario:location="2612" />
  <scenario:ambulanceteam scenario:location="2614" />
</scenario:scenario>
