<?xml version="1.0"?>
<!-- An unexpanded xacro file (tests/data/urdf/README.md). -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="l1" value="1.0"/>
  <xacro:macro name="link" params="name mass">
    <link name="${name}"><inertial><mass value="${mass}"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  </xacro:macro>
  <link name="base"/>
  <xacro:link name="link1" mass="10"/>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="1"/></joint>
</robot>
