<?xml version="1.0"?>
<!-- Bad: link "forearm" has a negative mass. -->
<robot name="bad_negative_mass">
  <link name="base"/>
  <link name="forearm"><inertial><mass value="-2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="base"/><child link="forearm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
