<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="2761" />
  <scenario:civilian scenario:location="2806" />
  <scenario:civilian scenario:location="2809" />
  <scenario:civilian scenario:location="2787" />
  <scenario:civilian scenario:location="2810" />
  <scenario:firebrigade scenario:location="2612" />
  <scenario:policeforce scenario:location="2654" />
  <scenario:ambulanceteam scenario:location="2612" />
</scenario:scenario>
