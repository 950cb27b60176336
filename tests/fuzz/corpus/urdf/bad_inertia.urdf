<?xml version="1.0"?>
<!-- Bad: link "wrist" has an inertia tensor with a negative eigenvalue (not positive semi-definite). -->
<robot name="bad_inertia">
  <link name="base"/>
  <link name="wrist"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0.5" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="roll" type="revolute">
    <parent link="base"/><child link="wrist"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
