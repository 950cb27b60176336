<?xml version="1.0"?>
<!-- Bad: not well-formed XML (the robot element is never closed). -->
<robot name="bad_xml">
  <link name="base"/>
