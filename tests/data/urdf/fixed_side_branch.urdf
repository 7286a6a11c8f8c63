<?xml version="1.0"?>
<!-- planar_2r with a sensor on link1 and a camera past the tip, on fixed joints
     (tests/data/urdf/README.md). Lumped: link1 m = 12 kg, lc1 = 5.6/12 m, I1 = 0.88 +
     10 (0.5 - lc1)^2 + 2 (0.3 - lc1)^2; link2 m = 6.5 kg, lc2 = 2.85/6.5 m, I2 = 0.321 +
     6 (0.4 - lc2)^2 + 0.5 (0.9 - lc2)^2. -->
<robot name="planar_2r">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.83" ixy="0" ixz="0" iyy="0.83" iyz="0" izz="0.83"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.32" ixy="0" ixz="0" iyy="0.32" iyz="0" izz="0.32"/>
    </inertial>
  </link>
  <link name="tip"/>
  <link name="sensor">
    <inertial>
      <origin xyz="0 0 0" rpy="0.3 -0.2 0.1"/>
      <mass value="2.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="flange"/>
  <link name="camera">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="500" velocity="10"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="500" velocity="10"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="link1"/>
    <child link="sensor"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.4"/>
  </joint>
  <joint name="flange_mount" type="fixed">
    <parent link="tip"/>
    <child link="flange"/>
    <origin xyz="0.05 0 0"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="flange"/>
    <child link="camera"/>
    <origin xyz="0.05 0 0" rpy="1.0 0 0"/>
  </joint>
</robot>
