<?xml version="1.0"?>
<!-- Bad for planning: revolute joint "pitch" has a <limit> without lower/upper (urdfdom reads 0, 0). -->
<robot name="bad_equal_limits">
  <link name="base"/>
  <link name="upper"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="pitch" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
    <limit effort="1" velocity="1"/>
  </joint>
</robot>
