<?xml version="1.0"?>
<!--
  Kawada HIRO (HiroNX) for the Accumulated Action Data planning server.

  Our own description of the robot, written for this project.
  * Kinematics (joint origins, axes, position limits) are facts about the robot and equal the public
    HIRO description (start-jsk/rtmros_hironx HiroNX.urdf, generated from kawada-hironx.dae), including
    its LARM/RARM_JOINT5 offset of x = -0.04 (NEXTAGE Open uses -0.047; see assets/hiro/README.md).
  * Velocity limits are the controller speeds published in kawada-hironx.dae (<speed>); the public
    URDF's 0.5 rad/s is a placeholder. The finger joints have no published speed and keep 0.5 rad/s.
  * Acceleration limits, the planning group, the fixed pose of the other joints and named poses live in
    the side file robot.toml next to this file.
  * Collision geometry is ours: boxes, capsules and a cylinder that enclose every vertex of the
    reference collision mesh of each link, padded by 5 mm (body and arm links) or 2 mm (finger links).
    A <capsule> is along its origin's +z; `length` is the distance between the two hemisphere centres.
  * A link's primitives may be named (<collision name="...">); the allowed-collision matrix can then
    allow one primitive pair without allowing the whole link pair (the shoulder housings of
    LARM/RARM_JOINT1_Link always touch the chest's shoulder sockets; the upper arms must still be
    checked against the chest).
  * LARM_GRASP_Link / RARM_GRASP_Link is the grasp frame: between the open finger pads, +z is the
    approach direction (-x of the J5 link), +y the closing direction of the fingers.
  There is no <visual> geometry: the server never renders the robot.
-->
<robot name="HiroNX">
  <link name="WAIST">
    <collision name="part0">
      <origin xyz="0 0 0.0242" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0633" length="0.0546"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 0 0.0852" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0558" length="0.0551"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 0 0.1534" rpy="0 0 0"/>
      <geometry><box size="0.0402 0.1272 0.0063"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0 0 0.2158" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0663" length="0.0339"/></geometry>
    </collision>
  </link>
  <link name="CHEST_JOINT0_Link">
    <collision name="part0">
      <origin xyz="0 0 0.2458" rpy="0 0 0"/>
      <geometry><box size="0.1342 0.3027 0.0387"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0291 0 0.2781" rpy="0 0 0"/>
      <geometry><box size="0.2098 0.3197 0.0384"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0323 0 0.3108" rpy="0 0 0"/>
      <geometry><box size="0.213 0.3451 0.038"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0458 0 0.3433" rpy="0 0 0"/>
      <geometry><box size="0.236 0.3057 0.0381"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0504 0 0.3757" rpy="0 0 0"/>
      <geometry><box size="0.2643 0.2184 0.0379"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.05 0 0.4069" rpy="0 0 0"/>
      <geometry><box size="0.265 0.2112 0.0355"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0522 0 0.4412" rpy="0 0 0"/>
      <geometry><box size="0.2732 0.2265 0.0368"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.0509 0 0.4729" rpy="0 0 0"/>
      <geometry><box size="0.2779 0.2373 0.0387"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.0502 0 0.5052" rpy="0 0 0"/>
      <geometry><box size="0.2673 0.4515 0.038"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.0508 0 0.5378" rpy="0 0 0"/>
      <geometry><box size="0.2634 0.4001 0.0385"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT0_Link">
    <collision name="part0">
      <origin xyz="-0.011 -0.0172 -0.0023" rpy="0 0 0"/>
      <geometry><box size="0.0826 0.0299 0.0567"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.0001 0.0073 -0.0184" rpy="0 0 0"/>
      <geometry><box size="0.064 0.0296 0.0244"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0155 0.031 -0.0023" rpy="0 0 0"/>
      <geometry><box size="0.0832 0.0302 0.0567"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT1_Link">
    <collision name="part0">
      <origin xyz="0.0267 0.0545 0.0902" rpy="0 0 0"/>
      <geometry><box size="0.1527 0.1153 0.0813"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0888 0 0.0917" rpy="0 0 0"/>
      <geometry><box size="0.1087 0.1916 0.0804"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 0.0178 0.0173" rpy="0 0 0"/>
      <geometry><box size="0.0463 0.0989 0.0809"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.0267 -0.0593 0.09" rpy="0 0 0"/>
      <geometry><box size="0.1527 0.1058 0.0809"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT0_Link">
    <collision name="part0">
      <origin xyz="0 0.0003 -0.0231" rpy="0 0 0"/>
      <geometry><box size="0.0801 0.0858 0.0828"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0014 0.0074 0.0558" rpy="0 0 0"/>
      <geometry><box size="0.093 0.1 0.0839"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT1_Link">
    <collision name="part0">
      <origin xyz="-0.0162 0.0985 -0.0274" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0715" length="0.1232"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0074 0.1237 -0.2688" rpy="0 0 0"/>
      <geometry><box size="0.0908 0.1378 0.0387"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0208 0.1197 -0.2363" rpy="0 0 0"/>
      <geometry><box size="0.1172 0.1458 0.0384"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0276 0.1197 -0.2038" rpy="0 0 0"/>
      <geometry><box size="0.0939 0.1458 0.0386"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0394 0.1197 -0.1714" rpy="0 0 0"/>
      <geometry><box size="0.0895 0.1458 0.0383"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0272 0.1192 -0.1387" rpy="0 0 0"/>
      <geometry><box size="0.085 0.1233 0.0381"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0193 0.1086 -0.1064" rpy="0 0 0"/>
      <geometry><box size="0.0864 0.1031 0.0386"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT2_Link">
    <collision name="part0">
      <origin xyz="-0.03 0.015 -0.1452" rpy="0 0 0"/>
      <geometry><box size="0.0841 0.1003 0.0218"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.03 0.0319 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.0751 0.0665 0.0472"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0195 0.0214 -0.0352" rpy="0 0 0"/>
      <geometry><box size="0.105 0.1311 0.0519"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0081 -0.004 0.0119" rpy="0 0 0"/>
      <geometry><box size="0.0924 0.0803 0.0518"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0 0.0455 -0.182" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0258" length="0.0703"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 -0.0018 -0.1665" rpy="0 0 0"/>
      <geometry><cylinder radius="0.041" length="0.0593"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 -0.0068 -0.2267" rpy="0 0 0"/>
      <geometry><box size="0.0538 0.0658 0.0691"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT4_Link">
    <collision name="part0">
      <origin xyz="0.0042 0.0077 -0.0934" rpy="0 0 0"/>
      <geometry><box size="0.0648 0.0747 0.0519"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.0001 0.0391 -0.0051" rpy="0 0 0"/>
      <geometry><box size="0.055 0.0705 0.0652"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0038 0.0126 -0.0597" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0372" length="0.0808"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT5_Link">
    <collision name="part0">
      <origin xyz="-0.0275 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0286 0.0919 0.0809"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0053 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0227 0.0919 0.0809"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.019 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0208" length="0.0262"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT0_Link">
    <collision name="part0">
      <origin xyz="0 -0.0003 -0.0231" rpy="0 0 0"/>
      <geometry><box size="0.0801 0.0858 0.0828"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0014 -0.0074 0.0558" rpy="0 0 0"/>
      <geometry><box size="0.093 0.1 0.0839"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT1_Link">
    <collision name="part0">
      <origin xyz="-0.0162 -0.0985 -0.0274" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0715" length="0.1232"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0074 -0.1237 -0.2688" rpy="0 0 0"/>
      <geometry><box size="0.0908 0.1378 0.0387"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0208 -0.1197 -0.2363" rpy="0 0 0"/>
      <geometry><box size="0.1172 0.1458 0.0384"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0276 -0.1197 -0.2038" rpy="0 0 0"/>
      <geometry><box size="0.0939 0.1458 0.0386"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0394 -0.1197 -0.1714" rpy="0 0 0"/>
      <geometry><box size="0.0895 0.1458 0.0383"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0272 -0.1192 -0.1387" rpy="0 0 0"/>
      <geometry><box size="0.085 0.1233 0.0381"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0193 -0.1086 -0.1064" rpy="0 0 0"/>
      <geometry><box size="0.0864 0.1031 0.0386"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT2_Link">
    <collision name="part0">
      <origin xyz="-0.03 -0.015 -0.1452" rpy="0 0 0"/>
      <geometry><box size="0.0841 0.1003 0.0218"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.03 -0.0319 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.0751 0.0665 0.0472"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0195 -0.0214 -0.0352" rpy="0 0 0"/>
      <geometry><box size="0.105 0.1311 0.0519"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0081 0.004 0.0119" rpy="0 0 0"/>
      <geometry><box size="0.0924 0.0803 0.0518"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0 0.0018 -0.1665" rpy="0 0 0"/>
      <geometry><cylinder radius="0.041" length="0.0593"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 0.0068 -0.2267" rpy="0 0 0"/>
      <geometry><box size="0.0538 0.0658 0.0691"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 -0.0446 -0.1825" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0258" length="0.0713"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT4_Link">
    <collision name="part0">
      <origin xyz="0.0042 -0.0077 -0.094" rpy="0 0 0"/>
      <geometry><box size="0.0648 0.0747 0.0508"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.028 -0.0114 -0.0619" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0735 0.0565"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.0242 -0.0238 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.0248 0.0681 0.0563"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.0001 -0.0391 -0.0051" rpy="0 0 0"/>
      <geometry><box size="0.055 0.0705 0.0652"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT5_Link">
    <collision name="part0">
      <origin xyz="-0.0275 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0286 0.0919 0.0809"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0053 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0227 0.0919 0.0809"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.019 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0208" length="0.0262"/></geometry>
    </collision>
  </link>
  <link name="LHAND_JOINT0_Link">
    <collision>
      <origin xyz="-0.0244 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0569 0.025 0.0359"/></geometry>
    </collision>
  </link>
  <link name="LHAND_JOINT1_Link">
    <collision>
      <origin xyz="-0.0086 0.0051 0" rpy="0 0 0"/>
      <geometry><box size="0.047 0.03 0.0359"/></geometry>
    </collision>
  </link>
  <link name="LHAND_JOINT2_Link">
    <collision>
      <origin xyz="-0.0244 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0569 0.025 0.0359"/></geometry>
    </collision>
  </link>
  <link name="LHAND_JOINT3_Link">
    <collision>
      <origin xyz="-0.0086 -0.0051 0" rpy="0 0 0"/>
      <geometry><box size="0.047 0.03 0.0359"/></geometry>
    </collision>
  </link>
  <link name="RHAND_JOINT0_Link">
    <collision>
      <origin xyz="-0.0244 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0569 0.025 0.0359"/></geometry>
    </collision>
  </link>
  <link name="RHAND_JOINT1_Link">
    <collision>
      <origin xyz="-0.0086 0.0051 0" rpy="0 0 0"/>
      <geometry><box size="0.047 0.03 0.0359"/></geometry>
    </collision>
  </link>
  <link name="RHAND_JOINT2_Link">
    <collision>
      <origin xyz="-0.0244 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0569 0.025 0.0359"/></geometry>
    </collision>
  </link>
  <link name="RHAND_JOINT3_Link">
    <collision>
      <origin xyz="-0.0086 -0.0051 0" rpy="0 0 0"/>
      <geometry><box size="0.047 0.03 0.0359"/></geometry>
    </collision>
  </link>
  <link name="LARM_GRASP_Link"/>
  <link name="RARM_GRASP_Link"/>
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="WAIST"/>
    <child link="CHEST_JOINT0_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.844" upper="2.844" effort="100" velocity="2.268"/>
  </joint>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="HEAD_JOINT0_Link"/>
    <origin xyz="0 0 0.5695" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.22173" upper="1.22173" effort="100" velocity="2.61799"/>
  </joint>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_JOINT0_Link"/>
    <child link="HEAD_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="1.22173" effort="100" velocity="4.36332"/>
  </joint>
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="LARM_JOINT0_Link"/>
    <origin xyz="0 0.145 0.370296" rpy="-0.261799 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53589" upper="1.53589" effort="100" velocity="3.00197"/>
  </joint>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_JOINT0_Link"/>
    <child link="LARM_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.44346" upper="1.0472" effort="100" velocity="2.32129"/>
  </joint>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_JOINT1_Link"/>
    <child link="LARM_JOINT2_Link"/>
    <origin xyz="0 0.095 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.75762" upper="0" effort="100" velocity="3.9968"/>
  </joint>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_JOINT2_Link"/>
    <child link="LARM_JOINT3_Link"/>
    <origin xyz="-0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87979" upper="1.8326" effort="100" velocity="2.61799"/>
  </joint>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_JOINT3_Link"/>
    <child link="LARM_JOINT4_Link"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.74533" upper="1.74533" effort="100" velocity="4.36332"/>
  </joint>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_JOINT4_Link"/>
    <child link="LARM_JOINT5_Link"/>
    <origin xyz="-0.04 0 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.84489" upper="2.84489" effort="100" velocity="5.23599"/>
  </joint>
  <joint name="LHAND_JOINT0" type="revolute">
    <parent link="LARM_JOINT5_Link"/>
    <child link="LHAND_JOINT0_Link"/>
    <origin xyz="-0.0299 -0.033 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LHAND_JOINT1" type="revolute">
    <parent link="LHAND_JOINT0_Link"/>
    <child link="LHAND_JOINT1_Link"/>
    <origin xyz="-0.0419 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LHAND_JOINT2" type="revolute">
    <parent link="LARM_JOINT5_Link"/>
    <child link="LHAND_JOINT2_Link"/>
    <origin xyz="-0.0299 0.033 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LHAND_JOINT3" type="revolute">
    <parent link="LHAND_JOINT2_Link"/>
    <child link="LHAND_JOINT3_Link"/>
    <origin xyz="-0.0419 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="RARM_JOINT0_Link"/>
    <origin xyz="0 -0.145 0.370296" rpy="0.261799 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53589" upper="1.53589" effort="100" velocity="3.00197"/>
  </joint>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_JOINT0_Link"/>
    <child link="RARM_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.44346" upper="1.0472" effort="100" velocity="2.32129"/>
  </joint>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_JOINT1_Link"/>
    <child link="RARM_JOINT2_Link"/>
    <origin xyz="0 -0.095 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.75762" upper="0" effort="100" velocity="3.9968"/>
  </joint>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_JOINT2_Link"/>
    <child link="RARM_JOINT3_Link"/>
    <origin xyz="-0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87979" upper="1.8326" effort="100" velocity="2.61799"/>
  </joint>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_JOINT3_Link"/>
    <child link="RARM_JOINT4_Link"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.74533" upper="1.74533" effort="100" velocity="4.36332"/>
  </joint>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_JOINT4_Link"/>
    <child link="RARM_JOINT5_Link"/>
    <origin xyz="-0.04 0 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.84489" upper="2.84489" effort="100" velocity="5.23599"/>
  </joint>
  <joint name="RHAND_JOINT0" type="revolute">
    <parent link="RARM_JOINT5_Link"/>
    <child link="RHAND_JOINT0_Link"/>
    <origin xyz="-0.0299 -0.033 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RHAND_JOINT1" type="revolute">
    <parent link="RHAND_JOINT0_Link"/>
    <child link="RHAND_JOINT1_Link"/>
    <origin xyz="-0.0419 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RHAND_JOINT2" type="revolute">
    <parent link="RARM_JOINT5_Link"/>
    <child link="RHAND_JOINT2_Link"/>
    <origin xyz="-0.0299 0.033 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RHAND_JOINT3" type="revolute">
    <parent link="RHAND_JOINT2_Link"/>
    <child link="RHAND_JOINT3_Link"/>
    <origin xyz="-0.0419 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LARM_GRASP_JOINT" type="fixed">
    <parent link="LARM_JOINT5_Link"/>
    <child link="LARM_GRASP_Link"/>
    <origin xyz="-0.075 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <joint name="RARM_GRASP_JOINT" type="fixed">
    <parent link="RARM_JOINT5_Link"/>
    <child link="RARM_GRASP_Link"/>
    <origin xyz="-0.075 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>
</robot>
