<?xml version="1.0"?>
<!-- A branched test tree: revolute, continuous and prismatic joints, a mimic joint, a locked joint, fixed links,
     inertials with rotated origins, tilted axes, and a link without an inertial. -->
<robot name="test_tree">
  <link name="base">
    <inertial><origin xyz="0.1 0 0"/><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="a">
    <inertial><origin xyz="0.1 0.05 0.3" rpy="0.3 -0.2 0.7"/><mass value="2.5"/>
      <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.03"/></inertial>
  </link>
  <link name="b">
    <inertial><origin xyz="0.2 -0.1 0.05" rpy="-0.4 0.1 0.2"/><mass value="1.5"/>
      <inertia ixx="0.02" ixy="-0.001" ixz="0.002" iyy="0.03" iyz="0.001" izz="0.025"/></inertial>
  </link>
  <link name="b_fixed">
    <inertial><origin xyz="0.05 0.05 0.0"/><mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/></inertial>
  </link>
  <link name="c">
    <inertial><origin xyz="0 0.1 0.2" rpy="0.5 0.5 0.5"/><mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/></inertial>
  </link>
  <link name="d"/>
  <link name="e">
    <inertial><origin xyz="0.1 0 0.1"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0.0005" ixz="0" iyy="0.005" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="f">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.6"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="g">
    <inertial><origin xyz="0.02 0.03 0.01" rpy="0.1 0.2 0.3"/><mass value="0.3"/>
      <inertia ixx="0.0009" ixy="0" ixz="0.0001" iyy="0.0008" iyz="0" izz="0.0007"/></inertial>
  </link>
  <joint name="j_a" type="revolute">
    <origin xyz="0 0 0.4" rpy="0 0 0.3"/><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j_b" type="continuous">
    <origin xyz="0.1 0 0.3" rpy="1.2 0.1 -0.3"/><parent link="a"/><child link="b"/><axis xyz="0.3 -0.5 0.8"/>
  </joint>
  <joint name="j_b_fixed" type="fixed">
    <origin xyz="0.3 0.1 0" rpy="0.2 0.3 0.4"/><parent link="b"/><child link="b_fixed"/>
  </joint>
  <joint name="j_c" type="prismatic">
    <origin xyz="0.3 0 0" rpy="0 0.5 0"/><parent link="b_fixed"/><child link="c"/><axis xyz="1 0.2 0"/>
    <limit lower="-0.2" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j_d" type="revolute">
    <origin xyz="0 0.2 0.1" rpy="0.7 0 0"/><parent link="c"/><child link="d"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j_e" type="revolute">
    <origin xyz="0.1 0.1 0.1" rpy="0 0 0"/><parent link="d"/><child link="e"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
    <mimic joint="j_d" multiplier="-0.7" offset="0.2"/>
  </joint>
  <joint name="j_f" type="revolute">
    <origin xyz="0 0 0.2" rpy="0.3 0.2 0.1"/><parent link="a"/><child link="f"/><axis xyz="0 1 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j_g" type="revolute">
    <origin xyz="0.1 0 0.1" rpy="0 0 0"/><parent link="f"/><child link="g"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
