<?xml version="1.0"?>
<!-- planar_2r with reflected rotor inertias: joint1 100^2 x 5e-5 = 0.5 kg m^2
     (Drake's tags), joint2 0.3 kg m^2 (<dynamics armature>) (tests/data/urdf/README.md). -->
<robot name="planar_2r" xmlns:drake="http://drake.mit.edu">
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
    <dynamics damping="0" friction="0" armature="0.3"/>
    <limit lower="-3.14159" upper="3.14159" effort="500" velocity="10"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
  </joint>
  <transmission name="joint1_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="joint1_motor">
      <mechanicalReduction>100</mechanicalReduction>
      <drake:rotor_inertia value="5E-05"/>
      <drake:gear_ratio value="100"/>
    </actuator>
  </transmission>
</robot>
