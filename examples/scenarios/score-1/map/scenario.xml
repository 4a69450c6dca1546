<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="2761" />
  <scenario:civilian scenario:location="2748" />
  <scenario:civilian scenario:location="2754" />
  <scenario:civilian scenario:location="2759" />
  <scenario:civilian scenario:location="2802" />
  <scenario:civilian scenario:location="2806" />
  <scenario:civilian scenario:location="2795" />
  <scenario:civilian scenario:location="2819" />
  <scenario:civilian scenario:location="2825" />
  <scenario:civilian scenario:location="2850" />
  <scenario:firebrigade scenario:location="2636" />
  <scenario:policeforce scenario:location="2636" />
  <scenario:ambulanceteam scenario:location="2636" />
</scenario:scenario>
