<?xml version="1.0"?>
<!-- Found by fuzz_urdf: joint2's parent and child are the same link (urdfdom accepts it; it made a shared_ptr cycle). -->
<robot name="self_parent">
  <link name="base"/>
  <link name="link1">
    <inertial><origin xyz="2 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="link2">
    <inertial><origin xyz="2 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="‘oint1" type="revolute">
    <parent link="base"/><dynamchild link="link2"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="2 0 0"/><parent link="link1"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
