<?xml version="1.0"?>
<!-- Franka Emika Panda, 7 revolute joints.
     Kinematics: the modified (Craig) DH table of the Franka Control Interface
     documentation (FCI, frankaemika.github.io/docs/control_parameters.html),
     laid out as franka_ros franka_description/robots/common/franka_arm.xacro:
     joint i has origin xyz = (a_i, -d_i sin(alpha_i), d_i cos(alpha_i)),
     rpy = (alpha_i, 0, 0), axis z, so URDF frame i is DH frame i.
     Inertials: the feasible identified parameters p^ of C. Gaz, M. Cognetti,
     A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic identification of the
     Franka Emika Panda robot with retrieval of feasible parameters using
     penalty-based optimization", IEEE RA-L 4(4):4147-4154, 2019,
     doi:10.1109/LRA.2019.2931248, Supplementary Material Tables VIII and IX
     (COM in frame i, tensor about the COM with axes of frame i; the same
     numbers are in franka_ros inertial.yaml).
     Limits (effort = tau_max, velocity = qdot_max, lower/upper): FCI "Limits
     for Panda" (control-parameters-joint-panda.csv, unchanged since 2018-06).
     Tables, derivation and caveats: docs/robots.md.

     Decisions:
     - c1z = 0, as GAZ19's own DynPars2VREP.m (the paper marks it "don't care":
       with a fixed base and a vertical joint-1 axis it has no effect on the
       dynamics). franka_ros uses -0.04762, a value that is not in the paper.
     - panda_link0 (the fixed base) has no inertial: it cannot affect the
       fixed-base dynamics, and kdl_parser ignores (and warns about) a root
       link's inertia. franka_ros's unofficial values are in docs/robots.md.
     - panda_link8 is the flange F = frame 7 Tz(0.107).
     - panda_hand is the Franka Hand as one rigid body at the FCI F_T_EE =
       Tz(0.1034) Rz(-pi/4), so its frame is the FCI end-effector frame EE.
       Its load is the FCI example robot state's configured one: m_ee = 0.73 kg,
       COM F_x_Cee = (-0.01, 0, 0.03) in the flange frame, I_ee =
       diag(0.001, 0.0025, 0.0017) about the COM (flange axes), re-expressed in
       the EE frame below. A chain to panda_link8 excludes the hand; a chain to
       panda_hand includes it. Fingers are not modelled separately. -->
<robot name="panda">
  <link name="panda_link0"/>
  <link name="panda_link1">
    <!-- c1z = 0: not identifiable (see the header). -->
    <inertial>
      <origin xyz="0.0009553570775 0.0005313841825 1.454435144e-06" rpy="0 0 0"/>
      <mass value="4.688842298"/>
      <inertia ixx="0.6996265108" ixy="0.0002558115089" ixz="0.000858740293" iyy="0.7030778497" iyz="0.007045953187" izz="0.007028960175"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003412430979 -0.02885178494 0.0498184227" rpy="0 0 0"/>
      <mass value="0.6495666065"/>
      <inertia ixx="0.01055267815" ixy="-0.003256896673" ixz="0.010995202" iyy="0.02632750461" iyz="0.002873322983" izz="0.01747834864"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.02418068064 0.04271690426 -0.06661150262" rpy="0 0 0"/>
      <mass value="3.228050758"/>
      <inertia ixx="0.03639819314" ixy="-0.005948877801" ixz="-0.0110188645" iyy="0.03249378535" iyz="-0.01521299808" izz="0.01252852071"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05031389288 0.1032810021 0.02432450475" rpy="0 0 0"/>
      <mass value="3.577487725"/>
      <inertia ixx="0.03190488666" ixy="0.008967131052" ixz="-0.001138385159" iyy="0.01654990674" iyz="0.007387466744" izz="0.03621777041"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.01390146812 0.04401209422 -0.04145564666" rpy="0 0 0"/>
      <mass value="1.212357028"/>
      <inertia ixx="0.0385676493" ixy="-0.001326041135" ixz="-0.005038133236" iyy="0.0325895" iyz="5.674327525e-05" izz="0.009865587805"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link6">
    <!-- c6z as tabulated; docs/robots.md notes a doubt about it. -->
    <inertial>
      <origin xyz="0.05704584827 -0.01716851151 -0.01242732685" rpy="0 0 0"/>
      <mass value="1.652977237"/>
      <inertia ixx="0.004199762125" ixy="0.0002512383225" ixz="-0.001119966985" iyy="0.005449032189" iyz="0.0005013411608" izz="0.00654994925"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.000304244025 -0.002356559064 0.1033546582" rpy="0 0 0"/>
      <mass value="1.451482742"/>
      <inertia ixx="0.01549589314" ixy="-0.0004320696947" ixz="-0.0006875540061" iyy="0.01457693793" iyz="-0.0009484084503" izz="0.007357193347"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <!-- The flange F. -->
  <link name="panda_link8"/>
  <!-- The hand, frame EE = F Tz(0.1034) Rz(-pi/4). Its COM, (-0.01, 0, 0.03)
       in F, is Rz(pi/4) (-0.01, 0, 0.03 - 0.1034) in EE; rpy (0, 0, pi/4)
       turns the inertia frame back to the flange axes of I_ee. -->
  <link name="panda_hand">
    <!-- inertial identified into link panda_link7 -->
  </link>

  <!-- Row 1: a = 0, d = 0.333, alpha = 0. -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
  </joint>
  <!-- Row 2: a = 0, d = 0, alpha = -pi/2. -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.1750"/>
  </joint>
  <!-- Row 3: a = 0, d = 0.316, alpha = +pi/2. -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
  </joint>
  <!-- Row 4: a = 0.0825, d = 0, alpha = +pi/2. -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.1750"/>
  </joint>
  <!-- Row 5: a = -0.0825, d = 0.384, alpha = -pi/2. -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
  </joint>
  <!-- Row 6: a = 0, d = 0, alpha = +pi/2. -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.6100"/>
  </joint>
  <!-- Row 7: a = 0.088, d = 0, alpha = +pi/2. -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
  </joint>
  <!-- Flange row: d = 0.107. -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <!-- FCI F_T_EE of the Franka Hand. -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0.1034" rpy="0 0 -0.7853981633974483"/>
  </joint>
</robot>
