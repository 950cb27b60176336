<?xml version="1.0"?>
<!-- Bad: joint "elbow" names a parent link that does not exist. -->
<robot name="bad_missing_parent">
  <link name="base"/>
  <link name="upper"/>
  <joint name="elbow" type="revolute">
    <parent link="ghost_link"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
