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
  * Collision geometry is ours (numbers we measured; see assets/hiro/README.md, "Collision
    geometry"): the waist, the chest, the left arm from the upper arm on, the left fingers and the
    right upper arm are unpadded boxes and cylinders fitted by crates/robot/examples/fitprims.rs to
    enclose the reference collision mesh's surface; the other links are boxes, capsules and
    cylinders that enclose every vertex of their reference mesh, padded by 3 mm (2 mm on fingers).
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
      <origin xyz="0 0.05255 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0784 0.0151 0.0122"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.006 0.0002 0.08675" rpy="0 0 0"/>
      <geometry><box size="0.093 0.0808 0.0049"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 0 0.1837" rpy="0 0 0"/>
      <geometry><box size="0.1132 0.1212 0.0632"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.00005 0.0002 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.1049 0.1048 0.0632"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.00725 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0905 0.0762 0.0711"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="0 -0.00735 0.0067" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1049 0.0136"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.05515 -0.00025 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0159 0.0829 0.0145"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.00785 0.00025 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.1103 0.1257 0.0145"/></geometry>
    </collision>
</link>
  <link name="CHEST_JOINT0_Link">
    <collision name="part0">
      <origin xyz="0 -0.12455 0.29399" rpy="0.2618 0 0"/>
      <geometry><cylinder radius="0.0368" length="0.0781"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 0.12455 0.29399" rpy="-0.2618 0 0"/>
      <geometry><cylinder radius="0.0368" length="0.0781"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.00065 0 0.28725" rpy="0 0 0"/>
      <geometry><box size="0.1469 0.1276 0.1155"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0753 0 0.52295" rpy="0 0 0"/>
      <geometry><box size="0.083 0.2298 0.0597"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0.06265 0 0.5199" rpy="0 0 0"/>
      <geometry><box size="0.0359 0.2276 0.0536"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="0.0054 0 0.52355" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.4454 0.0609"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.14885 0 0.52235" rpy="0 0 0"/>
      <geometry><box size="0.0645 0.2112 0.0585"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.10745 0 0.3037" rpy="0 0 0"/>
      <geometry><box size="0.0669 0.1696 0.0826"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.0503 0 0.39585" rpy="0 0 0"/>
      <geometry><box size="0.2626 0.2196 0.1021"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.0509 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.2718 0.2334 0.0465"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="-0.0007 -0.10399 0.29432" rpy="0.2618 0 0"/>
      <geometry><box size="0.1066 0.0255 0.0682"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.01125 -0.09307 0.32313" rpy="0.2618 0 0"/>
      <geometry><box size="0.1277 0.0107 0.1182"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="-0.02045 -0.06656 0.30611" rpy="0.2618 0 0"/>
      <geometry><box size="0.1093 0.0319 0.1156"/></geometry>
    </collision>
    <collision name="part13">
      <origin xyz="0.0471 -0.07646 0.31619" rpy="0.2618 0 0"/>
      <geometry><box size="0.026 0.018 0.1402"/></geometry>
    </collision>
    <collision name="part14">
      <origin xyz="0.05385 -0.06115 0.32029" rpy="0.2618 0 0"/>
      <geometry><box size="0.0335 0.0141 0.1402"/></geometry>
    </collision>
    <collision name="part15">
      <origin xyz="-0.0007 0.10399 0.29432" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1066 0.0255 0.0682"/></geometry>
    </collision>
    <collision name="part16">
      <origin xyz="-0.02045 0.07911 0.31025" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0098 0.1011"/></geometry>
    </collision>
    <collision name="part17">
      <origin xyz="0.0471 0.07646 0.31619" rpy="-0.2618 0 0"/>
      <geometry><box size="0.026 0.018 0.1402"/></geometry>
    </collision>
    <collision name="part18">
      <origin xyz="0.05385 0.06115 0.32029" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0335 0.0141 0.1402"/></geometry>
    </collision>
    <collision name="part19">
      <origin xyz="-0.02045 0.05316 0.25742" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0312 0.0146"/></geometry>
    </collision>
    <collision name="part20">
      <origin xyz="-0.0044 0.0866 0.29898" rpy="-0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="part21">
      <origin xyz="-0.016 0.10352 0.3679" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1182 0.0077 0.0263"/></geometry>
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
      <origin xyz="0.001 0.042 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0362" length="0.0042"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.001 0.046 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.001 0.05 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.001 0.054 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0.001 0.058 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0175 0.1085 -0.03" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0713" length="0.0972"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0412 0.11975 -0.2061" rpy="0 0 0"/>
      <geometry><box size="0.0798 0.1397 0.0618"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.04605 0.1612 -0.154" rpy="0 0 0"/>
      <geometry><box size="0.0511 0.0564 0.0428"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.0346 0.1483 -0.1113" rpy="0 0 0"/>
      <geometry><box size="0.0446 0.0328 0.0428"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.02135 0.096 -0.1113" rpy="0 0 0"/>
      <geometry><box size="0.0845 0.072 0.0428"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="-0.03125 0.0969 -0.154" rpy="0 0 0"/>
      <geometry><box size="0.0813 0.0724 0.0428"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.0316 0.12375 -0.26095" rpy="0 0 0"/>
      <geometry><box size="0.0606 0.1317 0.0481"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="0.01225 0.12375 -0.25" rpy="0 0 0"/>
      <geometry><box size="0.0273 0.1317 0.0702"/></geometry>
    </collision>
    <collision name="part13">
      <origin xyz="0.0304 0.12375 -0.2501" rpy="0 0 0"/>
      <geometry><box size="0.0092 0.1317 0.0468"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT2_Link">
    <collision name="part0">
      <origin xyz="-0.03 0.01995 -0.09435" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0343 0.1175"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.03 0.05675 -0.0943" rpy="0 0 0"/>
      <geometry><box size="0.0748 0.0133 0.1018"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.03 0.07805 -0.05205" rpy="0 0 0"/>
      <geometry><box size="0.0684 0.0117 0.0353"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.03 0.06785 -0.0651" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0091 0.0584"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.03 0.04365 -0.10095" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0133 0.0931"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.03 -0.01905 -0.08935" rpy="0 0 0"/>
      <geometry><box size="0.0662 0.0441 0.1075"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.01405 -0.004 -0.01365" rpy="0 0 0"/>
      <geometry><box size="0.0981 0.0742 0.0441"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.0017 -0.004 0.02155" rpy="0 0 0"/>
      <geometry><box size="0.0712 0.0742 0.0265"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0 0.00235 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0469 0.0278"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.00725 0.03615 -0.181" rpy="0 0 0"/>
      <geometry><box size="0.0321 0.0211 0.0636"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 0.05895 -0.1962" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0083 0.031"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.00015 0.05075 -0.18645" rpy="0 0 0"/>
      <geometry><box size="0.0161 0.0083 0.0511"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.01595 0.0356 -0.181" rpy="0 0 0"/>
      <geometry><box size="0.0147 0.02 0.0636"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="0 -0.0054 -0.2166" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0624 0.0832"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="0 0 -0.146" rpy="0 0 0"/>
      <geometry><box size="0.0422 0.0422 0.003"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.00005 0.00015 -0.1423" rpy="0 0 0"/>
      <geometry><box size="0.0721 0.0719 0.0048"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT4_Link">
    <collision name="part0">
      <origin xyz="0 0.05595 -0.0454" rpy="0 0 0"/>
      <geometry><box size="0.0346 0.0307 0.0342"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.03405 0.022 -0.0619" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0302 0.0504"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.00325 0.0197 -0.0723" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0422 0.088"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.00325 -0.0139 -0.0844" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0254 0.0638"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.03405 -0.002 -0.0571" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0182 0.0242"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="0 0.04845 -0.0795" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0157 0.0342"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="0 0.026 -0.00315" rpy="0 0 0"/>
      <geometry><box size="0.0442 0.0382 0.0505"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.00015 0.0644 -0.00195" rpy="0 0 0"/>
      <geometry><box size="0.0489 0.0138 0.0529"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT5_Link">
    <collision name="part0">
      <origin xyz="0.02185 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0145 0.0352 0.0352"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0135 0 0.0196" rpy="0 0 0"/>
      <geometry><box size="0.0272 0.0442 0.005"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0135 0 -0.01925" rpy="0 0 0"/>
      <geometry><box size="0.0272 0.0442 0.0057"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.01755 0 0.00035" rpy="0 0 0"/>
      <geometry><box size="0.0425 0.0858 0.0339"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0.00915 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0113 0.0142 0.0142"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0168 -0.005 -0.0408" rpy="0 0 0"/>
      <geometry><box size="0.019 0.0302 0.0238"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0163 0.025 -0.0408" rpy="0 0 0"/>
      <geometry><box size="0.018 0.0302 0.0238"/></geometry>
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
      <origin xyz="0.001 -0.042 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0362" length="0.0042"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.001 -0.046 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.001 -0.05 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.001 -0.054 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0.001 -0.058 0.0005" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0361" length="0.0042"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0175 -0.1085 -0.03" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0713" length="0.0972"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="0.0168 -0.12375 -0.25" rpy="0 0 0"/>
      <geometry><box size="0.0364 0.1317 0.0702"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.03125 -0.0969 -0.154" rpy="0 0 0"/>
      <geometry><box size="0.0813 0.0724 0.0428"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.02135 -0.096 -0.1113" rpy="0 0 0"/>
      <geometry><box size="0.0845 0.072 0.0428"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.0346 -0.1483 -0.1113" rpy="0 0 0"/>
      <geometry><box size="0.0446 0.0328 0.0428"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="-0.04605 -0.1612 -0.154" rpy="0 0 0"/>
      <geometry><box size="0.0511 0.0564 0.0428"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.0316 -0.12375 -0.26095" rpy="0 0 0"/>
      <geometry><box size="0.0606 0.1317 0.0481"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="-0.0412 -0.11975 -0.2061" rpy="0 0 0"/>
      <geometry><box size="0.0798 0.1397 0.0618"/></geometry>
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
    <collision name="part0">
      <origin xyz="-0.00045 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0178 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0477 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.021 0.0252"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0102 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.02895 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0329 0.021 0.0318"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0504 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.021 0.0252"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.00545 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.00545 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.00045 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0178 0.0012"/></geometry>
    </collision>
</link>
  <link name="LHAND_JOINT1_Link">
    <collision name="part0">
      <origin xyz="0.00875 0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.022 0.00995 0" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.0163 0.0318"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0103 0.0042 0" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0178 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.01565 0.0077 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0208 0.0318"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.02735 0.0116 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.013 0.0318"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.00195 0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.00195 0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.00875 0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
</link>
  <link name="LHAND_JOINT2_Link">
    <collision name="part0">
      <origin xyz="-0.00295 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.00295 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0102 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.02895 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0329 0.021 0.0318"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0504 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.021 0.0252"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0477 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.021 0.0252"/></geometry>
    </collision>
</link>
  <link name="LHAND_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0.00875 -0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.022 -0.00995 0" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.0163 0.0318"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0103 -0.0042 0" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0178 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.01565 -0.0077 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0208 0.0318"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.02735 -0.0116 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.013 0.0318"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.00195 -0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.00195 -0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.00875 -0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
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
