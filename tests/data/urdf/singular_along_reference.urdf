<?xml version="1.0"?>
<!-- joint1 about z moves a massless link1; joint2 about x carries a 1 kg point
     mass at (0, 0.5, 0) in link2's frame, which lies on joint1's axis when
     q2 = pi/2: then joint1 moves no mass and M(q) is singular
     (tests/data/urdf/README.md). -->
<robot name="singular">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2">
    <inertial><origin xyz="0 0.5 0"/><mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="tip"/>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-3.5" upper="3.5" effort="100" velocity="1"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/>
    <axis xyz="1 0 0"/><limit lower="-3.5" upper="3.5" effort="100" velocity="1"/></joint>
  <joint name="tool" type="fixed"><parent link="link2"/><child link="tip"/></joint>
</robot>
