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
      <origin xyz="0.04945 -0.00025 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0143 0.0745 0.008"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 0.00015 0.0067" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1199 0.0136"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0.0426 -0.00005 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0198 0.0819 0.0554"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.03225 -0.00015 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0115 0.0539 0.0711"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.006 0.0002 0.08675" rpy="0 0 0"/>
      <geometry><box size="0.093 0.0808 0.0049"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0055 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0644 0.0762 0.0711"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.00005 -0.05295 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0521 0.0153 0.0554"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.0458 -0.0002 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.0132 0.0686 0.0632"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="0.05505 0 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0159 0.083 0.0145"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.045 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.015 0.051 0.0711"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="-0.00985 0.0076 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0853 0.106 0.0554"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.0071 0.0002 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.099 0.113 0.008"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="-0.00795 0.00025 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.1103 0.1257 0.0145"/></geometry>
    </collision>
    <collision name="part13">
      <origin xyz="0 -0.04885 0.1254" rpy="0 0 0"/>
      <geometry><box size="0.0516 0.0067 0.0538"/></geometry>
    </collision>
    <collision name="part14">
      <origin xyz="-0.0066 0.0035 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.0918 0.0982 0.0632"/></geometry>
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
      <origin xyz="0.06265 0 0.5199" rpy="0 0 0"/>
      <geometry><box size="0.0359 0.2276 0.0536"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.10745 0 0.52295" rpy="0 0 0"/>
      <geometry><box size="0.1473 0.2298 0.0597"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0509 0 0.4536" rpy="0 0 0"/>
      <geometry><box size="0.2718 0.2334 0.0792"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="0.0305 0 0.3588" rpy="0 0 0"/>
      <geometry><box size="0.0856 0.1362 0.028"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.0623 0 0.3802" rpy="0 0 0"/>
      <geometry><box size="0.0324 0.182 0.0152"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.1079 0 0.3198" rpy="0 0 0"/>
      <geometry><box size="0.066 0.1696 0.0504"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.12635 0 0.3588" rpy="0 0 0"/>
      <geometry><box size="0.1029 0.2082 0.028"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="-0.102 0 0.2728" rpy="0 0 0"/>
      <geometry><box size="0.056 0.146 0.0208"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.1037 0 0.2889" rpy="0 0 0"/>
      <geometry><box size="0.0576 0.151 0.0118"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="-0.06675 0 0.3802" rpy="0 0 0"/>
      <geometry><box size="0.2261 0.2146 0.0152"/></geometry>
    </collision>
    <collision name="part13">
      <origin xyz="-0.05035 0 0.40095" rpy="0 0 0"/>
      <geometry><box size="0.2605 0.2168 0.0265"/></geometry>
    </collision>
    <collision name="part14">
      <origin xyz="0.0054 -0.02785 0.52355" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.3897 0.0609"/></geometry>
    </collision>
    <collision name="part15">
      <origin xyz="0.006 0.1948 0.51205" rpy="0 0 0"/>
      <geometry><box size="0.0704 0.0558 0.0339"/></geometry>
    </collision>
    <collision name="part16">
      <origin xyz="-0.0007 -0.10399 0.29432" rpy="0.2618 0 0"/>
      <geometry><box size="0.1066 0.0255 0.0682"/></geometry>
    </collision>
    <collision name="part17">
      <origin xyz="-0.01125 -0.09307 0.32313" rpy="0.2618 0 0"/>
      <geometry><box size="0.1277 0.0107 0.1182"/></geometry>
    </collision>
    <collision name="part18">
      <origin xyz="-0.02045 -0.06656 0.30611" rpy="0.2618 0 0"/>
      <geometry><box size="0.1093 0.0319 0.1156"/></geometry>
    </collision>
    <collision name="part19">
      <origin xyz="0.05235 -0.06975 0.31799" rpy="0.2618 0 0"/>
      <geometry><box size="0.0365 0.0319 0.1402"/></geometry>
    </collision>
    <collision name="part20">
      <origin xyz="-0.0007 0.10399 0.29432" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1066 0.0255 0.0682"/></geometry>
    </collision>
    <collision name="part21">
      <origin xyz="0.05235 0.06975 0.31799" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0365 0.0319 0.1402"/></geometry>
    </collision>
    <collision name="part22">
      <origin xyz="-0.02045 0.06656 0.30611" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0319 0.1156"/></geometry>
    </collision>
    <collision name="part23">
      <origin xyz="-0.0044 0.0866 0.29898" rpy="-0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="part24">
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
      <origin xyz="0 0.0985 0.0015" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0364" length="0.1172"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.00485 0.1122 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.0823 0.0898 0.0391"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.02155 0.11975 -0.24995" rpy="0 0 0"/>
      <geometry><box size="0.1131 0.1397 0.0703"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0273 0.06685 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0566 0.0037 0.0509"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0.00085 0.0473 -0.01745" rpy="0 0 0"/>
      <geometry><box size="0.0711 0.0148 0.0351"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.0425 0.1241 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0772 0.131 0.0396"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.0301 0.129 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0836 0.1208 0.0509"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="-0.0082 0.06305 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.052 0.0063 0.0859"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="-0.0424 0.05435 -0.1963" rpy="0 0 0"/>
      <geometry><box size="0.04 0.0089 0.0372"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="-0.015 0.1179 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.0946 0.0806 0.0859"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="0.0008 0.06105 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.071 0.0129 0.0391"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="-0.01475 0.07495 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.0851 0.0055 0.0859"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="-0.04015 0.06395 -0.0897" rpy="0 0 0"/>
      <geometry><box size="0.0121 0.0045 0.0702"/></geometry>
    </collision>
    <collision name="part13">
      <origin xyz="-0.0271 0.06285 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0472 0.0047 0.0509"/></geometry>
    </collision>
    <collision name="part14">
      <origin xyz="-0.0424 0.0692 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.023 0.0062 0.0859"/></geometry>
    </collision>
    <collision name="part15">
      <origin xyz="0.01145 0.0692 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.0259 0.0062 0.0859"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT2_Link">
    <collision name="part0">
      <origin xyz="-0.01405 -0.004 -0.00045" rpy="0 0 0"/>
      <geometry><box size="0.0981 0.0742 0.0705"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.03 0.0736 -0.06435" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0206 0.0599"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.03 0.0502 -0.09545" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0264 0.1041"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.03 -0.002 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0782 0.0588"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.03 -0.0234 -0.1187" rpy="0 0 0"/>
      <geometry><box size="0.0564 0.0174 0.0488"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.03 0.0079 -0.1237" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0454 0.0588"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="-0.03 0.0338 -0.12145" rpy="0 0 0"/>
      <geometry><box size="0.0762 0.0066 0.0543"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0.00015 0.05485 -0.18645" rpy="0 0 0"/>
      <geometry><box size="0.0161 0.0165 0.0511"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 -0.0054 -0.20275" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0624 0.1109"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="0 0.03615 -0.181" rpy="0 0 0"/>
      <geometry><box size="0.0466 0.0211 0.0636"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0 0.0293 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0556 0.0136 0.0047"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0 -0.03025 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0516 0.0111 0.0047"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="-0.00005 -0.00115 -0.1437" rpy="0 0 0"/>
      <geometry><box size="0.0721 0.0475 0.0076"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT4_Link">
    <collision name="part0">
      <origin xyz="0.00015 0.0644 -0.00195" rpy="0 0 0"/>
      <geometry><box size="0.0489 0.0138 0.0529"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0 0.03315 -0.00315" rpy="0 0 0"/>
      <geometry><box size="0.0442 0.0239 0.0505"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.03405 0.013 -0.0619" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0482 0.0504"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="0.00325 0.0302 -0.0684" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0212 0.0802"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="0 0.05595 -0.0454" rpy="0 0 0"/>
      <geometry><box size="0.0346 0.0307 0.0342"/></geometry>
    </collision>
    <collision name="part5">
      <origin xyz="0 0.0141 0" rpy="0 0 0"/>
      <geometry><box size="0.0232 0.0144 0.0232"/></geometry>
    </collision>
    <collision name="part6">
      <origin xyz="0 0.04845 -0.0795" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0157 0.0342"/></geometry>
    </collision>
    <collision name="part7">
      <origin xyz="0.00425 -0.0226 -0.08635" rpy="0 0 0"/>
      <geometry><box size="0.0587 0.008 0.0305"/></geometry>
    </collision>
    <collision name="part8">
      <origin xyz="0.00325 0.0092 -0.07355" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0212 0.0855"/></geometry>
    </collision>
    <collision name="part9">
      <origin xyz="0.00425 -0.01645 -0.0893" rpy="0 0 0"/>
      <geometry><box size="0.0587 0.0045 0.0456"/></geometry>
    </collision>
    <collision name="part10">
      <origin xyz="0.00925 -0.0211 -0.10505" rpy="0 0 0"/>
      <geometry><box size="0.0487 0.005 0.0071"/></geometry>
    </collision>
    <collision name="part11">
      <origin xyz="0.00325 -0.01145 -0.08695" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0059 0.0559"/></geometry>
    </collision>
    <collision name="part12">
      <origin xyz="0.00325 -0.00495 -0.0844" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0075 0.0638"/></geometry>
    </collision>
</link>
  <link name="LARM_JOINT5_Link">
    <collision name="part0">
      <origin xyz="-0.0168 0.01 -0.0408" rpy="0 0 0"/>
      <geometry><box size="0.019 0.0602 0.0238"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.0163 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0256 0.0352 0.0352"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0135 0 -0.01925" rpy="0 0 0"/>
      <geometry><box size="0.0272 0.0442 0.0057"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.01755 0 0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0425 0.0858 0.0387"/></geometry>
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
      <origin xyz="0 -0.0985 0.0015" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0364" length="0.1172"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.0347 -0.11975 -0.16975" rpy="0 0 0"/>
      <geometry><box size="0.0928 0.1397 0.0903"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.02155 -0.11975 -0.24995" rpy="0 0 0"/>
      <geometry><box size="0.1131 0.1397 0.0703"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.015 -0.10905 -0.08185" rpy="0 0 0"/>
      <geometry><box size="0.0946 0.0983 0.0859"/></geometry>
    </collision>
    <collision name="part4">
      <origin xyz="-0.0048 -0.0985 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.0824 0.1172 0.0391"/></geometry>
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
      <origin xyz="-0.00295 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="-0.00295 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.04805 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.021 0.0252"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0266 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0376 0.021 0.0318"/></geometry>
    </collision>
</link>
  <link name="LHAND_JOINT1_Link">
    <collision name="part0">
      <origin xyz="0.00205 0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0215 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.00205 0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0215 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0247 0.00995 0" rpy="0 0 0"/>
      <geometry><box size="0.0108 0.0163 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.014 0.0067 0" rpy="0 0 0"/>
      <geometry><box size="0.0108 0.0228 0.0318"/></geometry>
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
      <origin xyz="-0.04805 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.021 0.0252"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.0266 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0376 0.021 0.0318"/></geometry>
    </collision>
</link>
  <link name="LHAND_JOINT3_Link">
    <collision name="part0">
      <origin xyz="0.00205 -0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0215 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part1">
      <origin xyz="0.00205 -0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0215 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="part2">
      <origin xyz="-0.0247 -0.00995 0" rpy="0 0 0"/>
      <geometry><box size="0.0108 0.0163 0.0318"/></geometry>
    </collision>
    <collision name="part3">
      <origin xyz="-0.014 -0.0067 0" rpy="0 0 0"/>
      <geometry><box size="0.0108 0.0228 0.0318"/></geometry>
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
