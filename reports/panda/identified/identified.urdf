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
      <origin xyz="0.003465795943 0.001464587846 -6.630201905e-07" rpy="0 0 0"/>
      <mass value="4.96148702"/>
      <inertia ixx="0.7033385597" ixy="0.0002978134005" ixz="0.005953313965" iyy="0.7066749989" iyz="0.01886014885" izz="0.008446707566"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.002685170385 -0.02845396923 0.003425236696" rpy="0 0 0"/>
      <mass value="0.6460408592"/>
      <inertia ixx="0.008879865142" ixy="-0.003175639132" ixz="0.008757621092" iyy="0.02607622903" iyz="0.0005234102604" izz="0.02227002721"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.02393904223 0.04269015356 -0.06657771769" rpy="0 0 0"/>
      <mass value="3.227874601"/>
      <inertia ixx="0.03687526523" ixy="-0.005672860975" ixz="-0.01116647949" iyy="0.03422606911" iyz="-0.0141257724" izz="0.01165849536"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05030618663 0.1033540866 0.02433985351" rpy="0 0 0"/>
      <mass value="3.576873217"/>
      <inertia ixx="0.03027009904" ixy="0.008978218206" ixz="-0.0008543409052" iyy="0.01767626152" iyz="0.007473338808" izz="0.03388342026"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.01451371188 0.04420228489 -0.04184195558" rpy="0 0 0"/>
      <mass value="1.212429487"/>
      <inertia ixx="0.04187119571" ixy="-0.002593963191" ixz="-0.004728339495" iyy="0.03494887237" iyz="0.0003477674888" izz="0.009921568318"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link6">
    <!-- c6z as tabulated; docs/robots.md notes a doubt about it. -->
    <inertial>
      <origin xyz="0.05705871751 -0.01724678712 -0.01261107696" rpy="0 0 0"/>
      <mass value="1.652877183"/>
      <inertia ixx="0.003726506371" ixy="0.0004497742695" ixz="-0.001259929726" iyy="0.004559031058" iyz="0.0004480340078" izz="0.006801536951"/>
      <!-- identified by tsm-tune identify -->
    </inertial>
  </link>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.0003325339394 -0.00236847999 0.1034543987" rpy="0 0 0"/>
      <mass value="1.451412523"/>
      <inertia ixx="0.01550108913" ixy="-0.0004330669319" ixz="-0.000685559241" iyy="0.01459184927" iyz="-0.0009556224858" izz="0.007348908105"/>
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
