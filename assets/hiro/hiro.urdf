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
    <collision name="fine/part0">
      <origin xyz="0 0.05255 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0784 0.0151 0.0122"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.0001 0.04605 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0874 0.0213 0.008"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0.03155 -0.0002 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0129 0.0564 0.0711"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.0225 0.0371 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0298 0.0048 0.0198"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.006 0.0002 0.08675" rpy="0 0 0"/>
      <geometry><box size="0.093 0.0808 0.0049"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.04525 0.00025 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0145 0.0711 0.0554"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.00005 -0.05295 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0521 0.0153 0.0554"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0 0.0539 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.045 0.0134 0.0554"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0.04505 0.00025 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0149 0.0711 0.0554"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.04115 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0227 0.051 0.0711"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.00025 0.046 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.0687 0.0132 0.0632"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0001 -0.04355 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0173 0.0632"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0431 0.00225 0.13055" rpy="0 0 0"/>
      <geometry><box size="0.0188 0.0745 0.0435"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="0.0377 0.0348 0.13055" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0094 0.0435"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.02305 0.0371 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0311 0.0048 0.0198"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="0.03 0.04145 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0162 0.0117 0.0554"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0.03215 -0.0403 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0133 0.0102 0.0554"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.03015 0.04145 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0165 0.0117 0.0554"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.03215 -0.0403 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0133 0.0102 0.0554"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.04515 -0.0024 0.13055" rpy="0 0 0"/>
      <geometry><box size="0.0145 0.0652 0.0435"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0362 -0.00005 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0326 0.0699 0.0198"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0.03595 -0.00005 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0321 0.0699 0.0198"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.0023 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0552 0.0762 0.0711"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="0 -0.0104 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.1132 0.0918 0.008"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.00105 0.00025 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0965 0.1257 0.0145"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="0.05505 0 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0159 0.083 0.0145"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.05615 -0.00005 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0139 0.0783 0.0145"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="0 -0.0499 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0888 0.0198 0.0122"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="0 0.0025 0.0067" rpy="0 0 0"/>
      <geometry><box size="0.12 0.0852 0.0136"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 -0.12455 0.29399" rpy="0.2618 0 0"/>
      <geometry><cylinder radius="0.0368" length="0.0781"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="0 0.12455 0.29399" rpy="-0.2618 0 0"/>
      <geometry><cylinder radius="0.0368" length="0.0781"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0.0658 0 0.3053" rpy="0 0 0"/>
      <geometry><box size="0.0138 0.1212 0.0794"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.0054 -0.1352 0.5316" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.1042 0.0144"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.0738 0 0.37355" rpy="0 0 0"/>
      <geometry><box size="0.007 0.1252 0.0129"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.05925 0 0.54165" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.1746 0.0101"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.06365 0 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.128 0.0129"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0049 -0.001 0.34075" rpy="0 0 0"/>
      <geometry><box size="0.0152 0.0152 0.0085"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0753 0 0.52295" rpy="0 0 0"/>
      <geometry><box size="0.083 0.2298 0.0597"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.00595 0.17425 0.52725" rpy="0 0 0"/>
      <geometry><box size="0.0523 0.0261 0.0057"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="0.0054 0 0.54635" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.2134 0.0153"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.09685 0 0.285" rpy="0 0 0"/>
      <geometry><box size="0.0439 0.1526 0.0272"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="0.0619 0 0.26" rpy="0 0 0"/>
      <geometry><box size="0.0218 0.0788 0.0114"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.1149 0 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1956 0.0129"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0 0 0.242" rpy="0 0 0"/>
      <geometry><box size="0.1276 0.1276 0.025"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.0049 -0.001 0.34825" rpy="0 0 0"/>
      <geometry><box size="0.0148 0.0148 0.0069"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.06255 0 0.25845" rpy="0 0 0"/>
      <geometry><box size="0.0231 0.077 0.0083"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="0.05965 0.0896 0.4151" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.013 0.0636"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.12725 0 0.3688" rpy="0 0 0"/>
      <geometry><box size="0.1047 0.2082 0.0224"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.006 0.21505 0.5051" rpy="0 0 0"/>
      <geometry><box size="0.0618 0.0153 0.02"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.14885 0 0.52235" rpy="0 0 0"/>
      <geometry><box size="0.0645 0.2112 0.0585"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0.00205 0.1029 0.41365" rpy="0 0 0"/>
      <geometry><box size="0.1375 0.0138 0.0665"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="0.0054 -0.16205 0.5088" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.1213 0.0314"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.1528 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.068 0.2082 0.0465"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.1241 0 0.4134" rpy="0 0 0"/>
      <geometry><box size="0.115 0.2126 0.067"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="0.006 0.2008 0.50885" rpy="0 0 0"/>
      <geometry><box size="0.0648 0.0134 0.0275"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.094 0 0.267" rpy="0 0 0"/>
      <geometry><box size="0.04 0.141 0.0092"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="0.0613 0 0.53255" rpy="0 0 0"/>
      <geometry><box size="0.0332 0.1948 0.0083"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.02335 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.1911 0.2334 0.0465"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="0.0054 0.1222 0.5316" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.0782 0.0144"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.09965 0 0.32175" rpy="0 0 0"/>
      <geometry><box size="0.0495 0.1696 0.0465"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.0647 0 0.3688" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.14 0.0224"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.1326 0 0.32175" rpy="0 0 0"/>
      <geometry><box size="0.0166 0.1402 0.0465"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="0.06265 0 0.5108" rpy="0 0 0"/>
      <geometry><box size="0.0359 0.2276 0.0354"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.1206 0 0.2674" rpy="0 0 0"/>
      <geometry><box size="0.0134 0.123 0.0084"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="0.0054 0.14785 0.5088" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.0929 0.0314"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0.00715 -0.0133 0.4134" rpy="0 0 0"/>
      <geometry><box size="0.1477 0.193 0.067"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.12595 0 0.285" rpy="0 0 0"/>
      <geometry><box size="0.0147 0.1298 0.0272"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0.07575 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.0073 0.1972 0.0465"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="0.0821 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.0058 0.0916 0.0465"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.016 -0.10352 0.3679" rpy="0.2618 0 0"/>
      <geometry><box size="0.1182 0.0077 0.0263"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.02045 -0.07911 0.31025" rpy="0.2618 0 0"/>
      <geometry><box size="0.1093 0.0098 0.1011"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="0.00005 -0.06055 0.25544" rpy="0.2618 0 0"/>
      <geometry><box size="0.0683 0.0159 0.0146"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0267 -0.09708 0.29617" rpy="0.2618 0 0"/>
      <geometry><box size="0.0546 0.0112 0.0682"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0044 -0.0866 0.29898" rpy="0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="0.06425 -0.06216 0.32406" rpy="0.2618 0 0"/>
      <geometry><box size="0.0127 0.0141 0.1324"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.0471 -0.07646 0.31619" rpy="0.2618 0 0"/>
      <geometry><box size="0.026 0.018 0.1402"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="0.0476 -0.04452 0.25823" rpy="0.2618 0 0"/>
      <geometry><box size="0.021 0.0141 0.0117"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.02765 -0.10935 0.29289" rpy="0.2618 0 0"/>
      <geometry><box size="0.0255 0.0144 0.0682"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.05455 -0.05069 0.25808" rpy="0.2618 0 0"/>
      <geometry><box size="0.0411 0.0261 0.0146"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="0.0349 -0.1131 0.30689" rpy="0.2618 0 0"/>
      <geometry><box size="0.0146 0.0144 0.0392"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="0.03255 -0.10084 0.31018" rpy="0.2618 0 0"/>
      <geometry><box size="0.0401 0.0112 0.0392"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.016 0.10352 0.3679" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1182 0.0077 0.0263"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.02045 0.07911 0.31025" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0098 0.1011"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="0.00005 0.06055 0.25544" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0683 0.0159 0.0146"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.02765 0.10935 0.29289" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0255 0.0144 0.0682"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0044 0.0866 0.29898" rpy="-0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="0.06425 0.06216 0.32406" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0127 0.0141 0.1324"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="0.0471 0.07646 0.31619" rpy="-0.2618 0 0"/>
      <geometry><box size="0.026 0.018 0.1402"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="0.0476 0.04452 0.25823" rpy="-0.2618 0 0"/>
      <geometry><box size="0.021 0.0141 0.0117"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0267 0.09708 0.29617" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0546 0.0112 0.0682"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.05455 0.05069 0.25808" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0411 0.0261 0.0146"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0.03255 0.10084 0.31018" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0401 0.0112 0.0392"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="0.0349 0.1131 0.30689" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0146 0.0144 0.0392"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="-0.00005 -0.00005 -0.0238" rpy="0 0 0"/>
      <geometry><box size="0.0421 0.0473 0.0022"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="0 -0.0007 0.01915" rpy="0 0 0"/>
      <geometry><box size="0.0288 0.046 0.0031"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0.0215 0.0304 0" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0166 0.0228"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.0197 -0.0001 -0.0188" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0202 0.008"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0259 0.0316 -0.01615" rpy="0 0 0"/>
      <geometry><box size="0.0098 0.0164 0.0027"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.0044 0.0317 0.0184" rpy="0 0 0"/>
      <geometry><box size="0.0416 0.0192 0.0046"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0 -0.0007 0.01175" rpy="0 0 0"/>
      <geometry><box size="0.0416 0.046 0.0045"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0.0254 0 -0.02625" rpy="0 0 0"/>
      <geometry><box size="0.0074 0.0378 0.0027"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0.00085 0.0067 0.02185" rpy="0 0 0"/>
      <geometry><box size="0.0181 0.0608 0.0025"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.05215 0.03195 0.0034" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0171 0.02"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.03825 0.02205 0.00335" rpy="0 0 0"/>
      <geometry><box size="0.0221 0.0029 0.0221"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03455 0.03325 0.00255" rpy="0 0 0"/>
      <geometry><box size="0.0191 0.0197 0.0349"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0383 -0.004 0.01295" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0494 0.0029"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.0382 -0.004 -0.0058" rpy="0 0 0"/>
      <geometry><box size="0.0162 0.0494 0.0038"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0 -0.0007 -0.01215" rpy="0 0 0"/>
      <geometry><box size="0.0422 0.046 0.0055"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="0 -0.0007 0.01585" rpy="0 0 0"/>
      <geometry><box size="0.0362 0.046 0.0039"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.00135 0.0097 -0.0188" rpy="0 0 0"/>
      <geometry><box size="0.0395 0.0668 0.008"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="0 -0.0007 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0462 0.046 0.0191"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0472 0.03325 0.00335" rpy="0 0 0"/>
      <geometry><box size="0.0064 0.0197 0.0289"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.00255 0.0326 0.0007" rpy="0 0 0"/>
      <geometry><box size="0.0453 0.021 0.0312"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.01115 0.00625 0.021" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.0599 0.0008"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0035 0 -0.0262" rpy="0 0 0"/>
      <geometry><box size="0.0508 0.0582 0.0028"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.03825 -0.004 0.0023" rpy="0 0 0"/>
      <geometry><box size="0.0221 0.0494 0.0128"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.03825 -0.004 0.0101" rpy="0 0 0"/>
      <geometry><box size="0.0191 0.0494 0.003"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 0.0005 0.01255" rpy="0 0 0"/>
      <geometry><box size="0.0402 0.0582 0.0653"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.047 0 0.1242" rpy="0 0 0"/>
      <geometry><box size="0.0362 0.1632 0.0094"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0 0.0005 0.0477" rpy="0 0 0"/>
      <geometry><box size="0.0402 0.0582 0.0054"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.10195 0 0.0902" rpy="0 0 0"/>
      <geometry><box size="0.0177 0.163 0.0712"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.0749 0 0.0881" rpy="0 0 0"/>
      <geometry><box size="0.009 0.1902 0.071"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.12595 0 0.09555" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.1244 0.0469"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.0042 -0.00335 0.1276" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0745 0.0022"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.07295 0 0.091" rpy="0 0 0"/>
      <geometry><box size="0.0159 0.1846 0.0728"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0.0518 0 0.09005" rpy="0 0 0"/>
      <geometry><box size="0.0146 0.2154 0.0735"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.0954 0 0.10345" rpy="0 0 0"/>
      <geometry><box size="0.0092 0.1272 0.0227"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0042 -0.0744 0.0907" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0678 0.0722"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0042 0.071 0.0909" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0746 0.0726"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0042 -0.00335 0.0525" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0745 0.0044"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.11595 0 0.08905" rpy="0 0 0"/>
      <geometry><box size="0.0107 0.1428 0.0689"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.13535 0 0.0938" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0972 0.0424"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="0.088 0 0.10745" rpy="0 0 0"/>
      <geometry><box size="0.006 0.1542 0.0197"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0.09515 0 0.0776" rpy="0 0 0"/>
      <geometry><box size="0.0087 0.0792 0.0292"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="0.0326 0 0.0913" rpy="0 0 0"/>
      <geometry><box size="0.0242 0.2182 0.0734"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="0.0647 0 0.08915" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.2058 0.0731"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.087 0 0.09055" rpy="0 0 0"/>
      <geometry><box size="0.0124 0.1734 0.0719"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="0.0822 0.00045 0.0863" rpy="0 0 0"/>
      <geometry><box size="0.006 0.1747 0.067"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0.088 0 0.07605" rpy="0 0 0"/>
      <geometry><box size="0.006 0.1002 0.0433"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.05825 0 0.0871" rpy="0 0 0"/>
      <geometry><box size="0.0137 0.1948 0.065"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.04025 0 0.0871" rpy="0 0 0"/>
      <geometry><box size="0.0227 0.2058 0.065"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 0.00825 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.0516 0.0637 0.0044"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.00155 0.014 0.0924" rpy="0 0 0"/>
      <geometry><box size="0.0731 0.0764 0.0046"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0014 0.01325 0.04445" rpy="0 0 0"/>
      <geometry><box size="0.0868 0.0821 0.0245"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0 -0.03365 0.06765" rpy="0 0 0"/>
      <geometry><box size="0.0488 0.0119 0.0277"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0 0.00025 0.02225" rpy="0 0 0"/>
      <geometry><box size="0.0646 0.0797 0.0083"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0 0.0034 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.0722 0.0418 0.0221"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0 0.00825 0.03145" rpy="0 0 0"/>
      <geometry><box size="0.0414 0.0637 0.0017"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0 0.0338 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.0342 0.0046 0.0221"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0 -0.0315 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.047 0.0092 0.0221"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0 -0.03455 -0.02055" rpy="0 0 0"/>
      <geometry><box size="0.0654 0.0101 0.0199"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="0 0.00025 0.01545" rpy="0 0 0"/>
      <geometry><box size="0.0692 0.0797 0.0055"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0013 0.014 0.0864" rpy="0 0 0"/>
      <geometry><box size="0.0834 0.0766 0.0076"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="0.00005 -0.03365 0.04015" rpy="0 0 0"/>
      <geometry><box size="0.0599 0.0119 0.0277"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="0 -0.02565 0.0285" rpy="0 0 0"/>
      <geometry><box size="0.0598 0.0043 0.0044"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0 0.00025 0.00105" rpy="0 0 0"/>
      <geometry><box size="0.074 0.0797 0.0235"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.00135 0.0125 0.07615" rpy="0 0 0"/>
      <geometry><box size="0.0843 0.0806 0.0131"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0 -0.0333 -0.03495" rpy="0 0 0"/>
      <geometry><box size="0.0404 0.0076 0.0091"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="0 -0.0222 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.063 0.0098 0.0221"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="0 0.02785 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.053 0.0075 0.0221"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0 -0.02565 0.03145" rpy="0 0 0"/>
      <geometry><box size="0.0582 0.0043 0.0017"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.00135 0.0128 0.06315" rpy="0 0 0"/>
      <geometry><box size="0.0853 0.0812 0.0131"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0 0.0248 -0.02505" rpy="0 0 0"/>
      <geometry><box size="0.0704 0.0306 0.0289"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.02805 -0.01 -0.02505" rpy="0 0 0"/>
      <geometry><box size="0.0161 0.0392 0.0289"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="0.02805 -0.01 -0.02505" rpy="0 0 0"/>
      <geometry><box size="0.0161 0.0392 0.0289"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 0.0985 0.0015" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0364" length="0.1172"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.01785 0.101 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0815 0.0638 0.0215"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.00745 0.12375 -0.25335" rpy="0 0 0"/>
      <geometry><box size="0.0849 0.1317 0.0333"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.0022 0.12375 -0.2742" rpy="0 0 0"/>
      <geometry><box size="0.062 0.1317 0.0086"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0089 0.12265 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0216 0.0165 0.0509"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.04185 0.159 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.0612 0.0396"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.016 0.1475 -0.0604" rpy="0 0 0"/>
      <geometry><box size="0.0596 0.0192 0.043"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.00225 0.10215 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.0771 0.1099 0.0391"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.01555 0.12375 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.0959 0.1317 0.0125"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.00675 0.0952 -0.1414" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0512 0.0336"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0392 0.1253 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0392 0.1282 0.0255"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03285 0.14805 -0.1033" rpy="0 0 0"/>
      <geometry><box size="0.0463 0.0203 0.043"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="0.02705 0.09495 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0105 0.0509 0.0242"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.05585 0.1228 -0.24815" rpy="0 0 0"/>
      <geometry><box size="0.0123 0.1022 0.0229"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.03625 0.06535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0523 0.0087 0.0396"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.04335 0.09455 -0.0278" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0359 0.0224"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.0131 0.06685 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.06 0.0047 0.0189"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.00035 0.12375 -0.2817" rpy="0 0 0"/>
      <geometry><box size="0.0409 0.1317 0.0068"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.02245 0.1008 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0797 0.0634 0.0216"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.01355 0.1012 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0819 0.0642 0.0189"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.05995 0.12475 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0423 0.0075 0.0396"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0703 0.11965 -0.2291" rpy="0 0 0"/>
      <geometry><box size="0.0138 0.0975 0.0094"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.01935 0.099 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0309 0.059 0.0396"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.06845 0.09535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0253 0.0517 0.0396"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.02185 0.06725 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0575 0.0041 0.0216"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.0424 0.0555 -0.18125" rpy="0 0 0"/>
      <geometry><box size="0.0252 0.0112 0.0071"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.0111 0.06345 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0172 0.0045 0.0509"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0172 0.06685 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.059 0.0047 0.0215"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0145 0.09665 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0728 0.0735 0.0242"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0653 0.1218 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0132 0.1016 0.0255"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0.00085 0.04365 -0.01745" rpy="0 0 0"/>
      <geometry><box size="0.0711 0.0075 0.0351"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0603 0.1217 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0118 0.104 0.0255"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.00155 0.12375 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0447 0.1317 0.0097"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0494 0.11975 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0574 0.1397 0.0097"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.0171 0.06235 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0478 0.0047 0.0215"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.00215 0.09615 -0.15975" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0369 0.0315"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.02115 0.0627 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0477 0.0052 0.0216"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.013 0.0623 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0488 0.0048 0.0189"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0338 0.1509 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0284 0.0558 0.0255"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.05125 0.12215 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0067 0.1133 0.0255"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0338 0.064 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0284 0.007 0.0255"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.0072 0.0717 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0182 0.0124 0.0509"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.0424 0.0555 -0.2026" rpy="0 0 0"/>
      <geometry><box size="0.04 0.0112 0.0246"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.04235 0.0555 -0.1875" rpy="0 0 0"/>
      <geometry><box size="0.0301 0.0112 0.0058"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 -0.039 0.02975" rpy="0 0 0"/>
      <geometry><box size="0.0488 0.0042 0.0101"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.02915 0.01795 -0.04665" rpy="0 0 0"/>
      <geometry><box size="0.0679 0.0303 0.0221"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0455 -0.0304 -0.00295" rpy="0 0 0"/>
      <geometry><box size="0.0158 0.0112 0.0215"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.03 -0.0091 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.064 0.0242 0.0807"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.03 -0.0149 -0.0491" rpy="0 0 0"/>
      <geometry><box size="0.0662 0.0358 0.027"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.00275 0.029 0.0207" rpy="0 0 0"/>
      <geometry><box size="0.0691 0.0082 0.0248"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.0061 0.01765 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0027 0.0932"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0048 0.02885 -0.00265" rpy="0 0 0"/>
      <geometry><box size="0.0756 0.0085 0.0221"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0144 -0.004 -0.0185" rpy="0 0 0"/>
      <geometry><box size="0.0928 0.0742 0.0098"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.03 -0.02415 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0063 0.0807"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0062 -0.0385 -0.00265" rpy="0 0 0"/>
      <geometry><box size="0.0824 0.0052 0.0221"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03 0.06005 -0.07205" rpy="0 0 0"/>
      <geometry><box size="0.0744 0.0067 0.0573"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.03005 0.08095 -0.04485" rpy="0 0 0"/>
      <geometry><box size="0.0679 0.0059 0.0181"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.03 0.0701 -0.05895" rpy="0 0 0"/>
      <geometry><box size="0.0686 0.0046 0.0461"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.0479 0.02595 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0143 0.0149"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.0186 -0.004 -0.02945" rpy="0 0 0"/>
      <geometry><box size="0.089 0.0742 0.0125"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.03 0.07515 -0.05205" rpy="0 0 0"/>
      <geometry><box size="0.0684 0.0059 0.0353"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.03 -0.02965 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0332 0.0049 0.0807"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.03 0.0656 -0.06695" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0046 0.0547"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.03 0.0609 -0.12205" rpy="0 0 0"/>
      <geometry><box size="0.0742 0.0024 0.0429"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0242 -0.0369 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0546 0.0084 0.0225"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.03 0.04535 -0.0656" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0168"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.03 0.0041 -0.10035" rpy="0 0 0"/>
      <geometry><box size="0.0662 0.0026 0.0855"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.03 0.0589 -0.1222" rpy="0 0 0"/>
      <geometry><box size="0.0744 0.002 0.0432"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.03 0.05485 -0.0506" rpy="0 0 0"/>
      <geometry><box size="0.0696 0.0039 0.0034"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.03 0.0298 -0.1034" rpy="0 0 0"/>
      <geometry><box size="0.0764 0.0044 0.0916"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.03 0.03565 -0.0868" rpy="0 0 0"/>
      <geometry><box size="0.076 0.0029 0.0128"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0017 -0.0385 0.0166" rpy="0 0 0"/>
      <geometry><box size="0.0712 0.0052 0.0166"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.03 0.03565 -0.06925" rpy="0 0 0"/>
      <geometry><box size="0.076 0.0029 0.0227"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.03005 0.04235 -0.0663" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0168"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0.0062 0.0153 -0.1047" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0022 0.0936"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.03 0.0573 -0.1223" rpy="0 0 0"/>
      <geometry><box size="0.0744 0.0016 0.0434"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.03 0.05345 -0.0764" rpy="0 0 0"/>
      <geometry><box size="0.0748 0.0067 0.0486"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.03 0.04855 -0.07835" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0035 0.0045"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.03 0.04855 -0.0739" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0035 0.0048"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.06605 0.02055 -0.1043" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0033 0.0928"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.03 0.04855 -0.06305" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0035 0.0173"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.03 0.05495 -0.1226" rpy="0 0 0"/>
      <geometry><box size="0.0746 0.0033 0.044"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.03 0.0098 -0.10535" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0092 0.0955"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.03 0.03895 -0.06915" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0039 0.0225"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0252 0.0227 -0.10385" rpy="0 0 0"/>
      <geometry><box size="0.0672 0.0014 0.0925"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.03 0.03565 -0.09655" rpy="0 0 0"/>
      <geometry><box size="0.076 0.0029 0.0069"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.03 0.04535 -0.07845" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0091"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0609 0.0331 -0.10315" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0024 0.0905"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.03015 0.01765 -0.10435" rpy="0 0 0"/>
      <geometry><box size="0.0679 0.0027 0.0935"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.02985 0.02055 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0677 0.0033 0.0005"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.0062 0.02055 -0.1043" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0033 0.0928"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.02985 0.02055 -0.15035" rpy="0 0 0"/>
      <geometry><box size="0.0677 0.0033 0.0007"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.06625 0.01765 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.0027 0.0932"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.03 0.04535 -0.1146" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0634"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.03 0.03565 -0.12395" rpy="0 0 0"/>
      <geometry><box size="0.076 0.0029 0.0481"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.06355 0.0227 -0.104" rpy="0 0 0"/>
      <geometry><box size="0.0097 0.0014 0.0922"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.03 0.03895 -0.1139" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0039 0.0672"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.03 0.05175 -0.1229" rpy="0 0 0"/>
      <geometry><box size="0.0748 0.0033 0.0446"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.03 0.04855 -0.1131" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0035 0.0652"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.03005 0.04235 -0.07915" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0091"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.03 0.02655 -0.10355" rpy="0 0 0"/>
      <geometry><box size="0.0766 0.0023 0.0919"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0248 0.0331 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.058 0.0024 0.0005"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="0.0061 0.0331 -0.10315" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0024 0.0905"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0248 0.0331 -0.14815" rpy="0 0 0"/>
      <geometry><box size="0.058 0.0024 0.0005"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.03 0.0244 -0.10375" rpy="0 0 0"/>
      <geometry><box size="0.0768 0.0022 0.0923"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.03005 0.04235 -0.1152" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0632"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.06635 0.0153 -0.1047" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.0022 0.0936"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.03015 0.0153 -0.10455" rpy="0 0 0"/>
      <geometry><box size="0.0681 0.0022 0.0939"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 0.016 -0.19585" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0196 0.0417"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="0 0.01695 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0177 0.0278"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0 0.03615 -0.181" rpy="0 0 0"/>
      <geometry><box size="0.0466 0.0211 0.0636"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0 0.00255 -0.2509" rpy="0 0 0"/>
      <geometry><box size="0.0316 0.0411 0.0048"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0 0 -0.146" rpy="0 0 0"/>
      <geometry><box size="0.0422 0.0422 0.003"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0 0.05895 -0.1962" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0083 0.031"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0 -0.02985 -0.187" rpy="0 0 0"/>
      <geometry><box size="0.0332 0.0135 0.0198"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0.02005 0 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0164 0.0278"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0 0.00255 -0.2326" rpy="0 0 0"/>
      <geometry><box size="0.0422 0.0411 0.0322"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.00015 0.05075 -0.18645" rpy="0 0 0"/>
      <geometry><box size="0.0161 0.0083 0.0511"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0001 -0.0272 -0.23345" rpy="0 0 0"/>
      <geometry><box size="0.0464 0.0188 0.0339"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="0 -0.0183 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0278 0.0056 0.0278"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.02005 0 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0164 0.0278"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.01645 -0.0118 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.0076 0.0278"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0.01645 -0.0118 -0.1612" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.0076 0.0278"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="0 0.0293 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0556 0.0136 0.0047"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0 -0.02985 -0.20675" rpy="0 0 0"/>
      <geometry><box size="0.0404 0.0135 0.0199"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="0.00005 -0.0272 -0.25425" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0188 0.0079"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="0 0.00255 -0.25465" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0411 0.0029"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.0205 0.00075 -0.19585" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0111 0.0417"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="0.00005 -0.01395 -0.19585" rpy="0 0 0"/>
      <geometry><box size="0.0407 0.0185 0.0417"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0205 0.00075 -0.19585" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0111 0.0417"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="0 -0.03025 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0516 0.0111 0.0047"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.03375 -0.00005 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.0341 0.0047"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="0.0022 -0.00115 -0.1423" rpy="0 0 0"/>
      <geometry><box size="0.0676 0.0475 0.0048"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 0.03315 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0442 0.0239 0.0348"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.0003 0.061 -0.0358" rpy="0 0 0"/>
      <geometry><box size="0.0338 0.0206 0.015"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0 0.04845 -0.07095" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0157 0.0171"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.00325 -0.0076 -0.0844" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0128 0.0638"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.02595 0.03265 -0.0595" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0085 0.0398"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0 0.0141 0" rpy="0 0 0"/>
      <geometry><box size="0.0232 0.0144 0.0232"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.00325 0.011 -0.07575" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.007 0.0789"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.03405 0.022 -0.0619" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0302 0.0504"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.01675 0.0169 -0.08775" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.005 0.0291"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.00425 -0.01745 -0.0892" rpy="0 0 0"/>
      <geometry><box size="0.0587 0.0073 0.0462"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.03405 -0.002 -0.0571" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0182 0.0242"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="0.00925 -0.02375 -0.0899" rpy="0 0 0"/>
      <geometry><box size="0.0487 0.0057 0.032"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0228 0.02575 -0.07095" rpy="0 0 0"/>
      <geometry><box size="0.0086 0.0227 0.0685"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="0 0.05285 -0.05285" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0245 0.0193"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0.00325 0.0031 -0.07995" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.009 0.0727"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="0 0.0446 -0.088" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.008 0.0172"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0.02595 0.02145 -0.0728" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0141 0.0704"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0001 0.03005 -0.0684" rpy="0 0 0"/>
      <geometry><box size="0.037 0.0215 0.0802"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0001 0.0169 -0.0353" rpy="0 0 0"/>
      <geometry><box size="0.037 0.005 0.0082"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0001 0.0169 -0.1071" rpy="0 0 0"/>
      <geometry><box size="0.037 0.005 0.0098"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="0 0.04285 -0.0358" rpy="0 0 0"/>
      <geometry><box size="0.0346 0.0045 0.015"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0 0.0336 -0.02045" rpy="0 0 0"/>
      <geometry><box size="0.0378 0.023 0.0159"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="0.0001 0.0644 -0.0234" rpy="0 0 0"/>
      <geometry><box size="0.0384 0.0138 0.01"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="0.00015 0.06475 0.003" rpy="0 0 0"/>
      <geometry><box size="0.0489 0.0131 0.043"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0.02535 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0202 0.0202"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.0135 0 0.0196" rpy="0 0 0"/>
      <geometry><box size="0.0272 0.0442 0.005"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0135 0 -0.01925" rpy="0 0 0"/>
      <geometry><box size="0.0272 0.0442 0.0057"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.03 0.033 0.0144" rpy="0 0 0"/>
      <geometry><box size="0.006 0.0062 0.003"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.00915 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0113 0.0142 0.0142"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.0134 0.022 -0.01465" rpy="0 0 0"/>
      <geometry><box size="0.0236 0.0002 0.0039"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.0165 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0352 0.0352"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0.00195 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0242 0.0242"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0134 0.022 0.0151" rpy="0 0 0"/>
      <geometry><box size="0.0236 0.0002 0.0044"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.00065 0 0.00035" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0442 0.0339"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0163 0.025 -0.0408" rpy="0 0 0"/>
      <geometry><box size="0.018 0.0302 0.0238"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0134 -0.022 0.0151" rpy="0 0 0"/>
      <geometry><box size="0.0236 0.0002 0.0044"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.03295 0.0237 0" rpy="0 0 0"/>
      <geometry><box size="0.0117 0.0036 0.0252"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.0134 -0.022 -0.01465" rpy="0 0 0"/>
      <geometry><box size="0.0236 0.0002 0.0039"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0.01995 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0242 0.0242"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.0168 -0.005 -0.0408" rpy="0 0 0"/>
      <geometry><box size="0.019 0.0302 0.0238"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.02605 0.0001 0.0151" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0666 0.0044"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.02995 -0.033 0.0144" rpy="0 0 0"/>
      <geometry><box size="0.0059 0.006 0.003"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0208 -0.0348 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.0162 0.0259"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0208 0.0341 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.0176 0.0259"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0144 -0.00065 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0256 0.0523 0.0259"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.03295 -0.02435 0" rpy="0 0 0"/>
      <geometry><box size="0.0117 0.0049 0.0252"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.03 -0.00005 -0.0143" rpy="0 0 0"/>
      <geometry><box size="0.006 0.0721 0.0032"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.02605 -0.0001 -0.01465" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0666 0.0039"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0 -0.0985 0.0015" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0364" length="0.1172"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.0271 -0.11975 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.102 0.1397 0.0097"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.00745 -0.12375 -0.25335" rpy="0 0 0"/>
      <geometry><box size="0.0849 0.1317 0.0333"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.0022 -0.12375 -0.2742" rpy="0 0 0"/>
      <geometry><box size="0.062 0.1317 0.0086"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.01785 -0.09645 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0815 0.0729 0.0215"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.0429 -0.11965 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0466 0.1183 0.0255"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.016 -0.1475 -0.0604" rpy="0 0 0"/>
      <geometry><box size="0.0596 0.0192 0.043"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0022 -0.0985 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.0772 0.1172 0.0391"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.03625 -0.0598 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0523 0.0198 0.0396"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.00675 -0.0952 -0.1414" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0512 0.0336"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.04185 -0.159 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.0612 0.0396"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03285 -0.14805 -0.1033" rpy="0 0 0"/>
      <geometry><box size="0.0463 0.0203 0.043"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.04575 -0.1253 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0523 0.1282 0.0255"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.05585 -0.1228 -0.24815" rpy="0 0 0"/>
      <geometry><box size="0.0123 0.1022 0.0229"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.0093 -0.09665 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0832 0.0735 0.0242"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.04335 -0.09455 -0.0278" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0359 0.0224"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.01555 -0.12375 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.0959 0.1317 0.0125"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.00035 -0.12375 -0.2817" rpy="0 0 0"/>
      <geometry><box size="0.0409 0.1317 0.0068"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0089 -0.09605 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0216 0.0697 0.0509"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.02245 -0.0963 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0797 0.0724 0.0216"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.01355 -0.0966 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0819 0.0734 0.0189"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0703 -0.11965 -0.2291" rpy="0 0 0"/>
      <geometry><box size="0.0138 0.0975 0.0094"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.01935 -0.099 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0309 0.059 0.0396"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.05995 -0.12475 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0423 0.0075 0.0396"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.06845 -0.09535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0253 0.0517 0.0396"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="-0.00295 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.00295 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.04805 0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.021 0.0252"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.0102 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0012"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0102 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0012"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.0138 0 0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0198 0.0021"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.0419 0 0.01485" rpy="0 0 0"/>
      <geometry><box size="0.006 0.006 0.0021"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0138 0 -0.0149" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0198 0.002"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0419 0 -0.0149" rpy="0 0 0"/>
      <geometry><box size="0.0062 0.0062 0.002"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.04045 0.0006 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.021 0.0279"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.02475 0.0006 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0217 0.021 0.0279"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0.00875 0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.0287 0.0165 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0282"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0166 0.00025 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.026 0.0113 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.004 0.0318"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0103 0.00195 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0133 0.0012"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.00875 0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.026 0.0156 0.0044" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0194"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0103 0.00195 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0133 0.0012"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0175 0.01585 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0045 0.0282"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.0138 0.0156 0.0044" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0194"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.00195 0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.00195 0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0287 0.0119 0.003" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0258"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.013 -0.002 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.013 -0.002 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.0175 0.01275 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0007 0.0318"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.0166 0.00025 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0207 0.0083 0.00495" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.01 0.0219"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0207 0.016 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0042 0.0282"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0207 0.0136 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0008 0.0282"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0138 0.00765 0.01385" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0111 0.0041"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0138 0.00085 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0027 0.0012"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.028 0.00725 0" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.0255 0.0057 0" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0012 0.0318"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.02585 0.0064 0" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0006 0.0318"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.01995 0.00225 0" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.0225 0.00385 0" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0007 0.0318"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.01725 0.0012 0" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.001 0.0318"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.01375 -0.00085 0" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0011 0.0318"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.026 0.00725 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0287 0.0095 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0012"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0175 0.01335 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0009 0.0282"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.02855 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0008 0.0318"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.02295 0.00445 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0007 0.0318"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.0175 0.00195 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0138 0.01255 -0.0011" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0013 0.026"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.0205 0.003 0" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0008 0.0318"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.0138 0.00085 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0027 0.0012"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.026 0.00835 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0011 0.0012"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.0233 0.0083 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0072 0.0012"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.026 0.009 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0012"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.01095 0.0119 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0318"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.026 0.0156 -0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0089"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.01095 0.0097 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0318"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0233 0.0083 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0072 0.0012"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.026 0.00835 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0011 0.0012"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.0138 0.0076 -0.01495" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.011 0.0019"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0175 0.0037 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0028 0.0318"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.026 0.00725 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0207 0.0083 -0.0109" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.01 0.01"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0233 0.0163 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0036 0.0282"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0233 0.0127 -0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0018 0.0021"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.0287 0.014 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.002 0.0282"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.0233 0.0136 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0282"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0233 0.01415 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0009 0.0282"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.026 0.009 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0012"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0287 0.0095 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0012"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0175 0.00875 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0077 0.0318"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.0287 0.0119 -0.01285" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0061"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0138 0.0156 -0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0089"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0233 0.0127 0.01395" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0018 0.0039"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0233 0.012 -0.00085" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0002 0.0261"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.026 0.0093 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0012"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.026 0.0093 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0012"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="-0.00295 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.00295 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0101 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.04805 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.021 0.0252"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.0102 0 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0012"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0102 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0194 0.0012"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.0138 0 0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0198 0.0021"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.0419 0 0.01485" rpy="0 0 0"/>
      <geometry><box size="0.006 0.006 0.0021"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.02965 -0.0006 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0315 0.021 0.0279"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0419 0 -0.0149" rpy="0 0 0"/>
      <geometry><box size="0.0062 0.0062 0.002"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.0138 0 -0.0149" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0198 0.002"/></geometry>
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
    <collision name="fine/part0">
      <origin xyz="0.00875 -0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.01375 0.00085 0" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0011 0.0318"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.01095 -0.0097 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0318"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.028 -0.00725 0" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0103 -0.00195 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0133 0.0012"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.00875 -0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.01725 -0.0012 0" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.001 0.0318"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="-0.0103 -0.00195 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0133 0.0012"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0255 -0.0057 0" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0012 0.0318"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.026 -0.01485 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0035 0.0282"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.00195 -0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.00195 -0.0004 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0166 -0.00025 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.013 0.002 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.013 0.002 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.0175 -0.01555 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0039 0.0282"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.0166 -0.00025 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0207 -0.015 0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0002"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0287 -0.01555 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0051 0.0282"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0138 -0.0156 0.0044" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0194"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.02855 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0008 0.0318"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0233 -0.0075 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0056 0.0012"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.0138 -0.00635 0.00595" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0137 0.0199"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.0207 -0.0136 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0008 0.0282"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.0233 -0.0119 0.002" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0034 0.0278"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.023 -0.0042 0" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0318"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.02585 -0.0064 0" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0006 0.0318"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0138 -0.00635 -0.0099" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0137 0.012"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0287 -0.0107 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0318"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0207 -0.0099 0.0149" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.006 0.002"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0207 -0.00515 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0039 0.0318"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.02045 -0.0029 0" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0008 0.0318"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.01095 -0.0119 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0318"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0199 -0.00225 0" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.0175 -0.012 -0.0011" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0002 0.026"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0175 -0.01335 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0009 0.0318"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.0233 -0.01545 0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0041 0.0002"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.0233 -0.0119 -0.01385" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0034 0.0041"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0233 -0.0075 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0056 0.0012"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.0233 -0.01775 0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0007 0.0264"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0233 -0.01545 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0041 0.0002"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.026 -0.0122 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0318"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.0175 -0.00795 0.01385" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0101 0.0041"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0175 -0.0023 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0016 0.0318"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.026 -0.0089 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0046 0.0012"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.0207 -0.01305 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0005 0.0318"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.026 -0.0089 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0046 0.0012"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0175 -0.00795 -0.01495" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0101 0.0019"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0207 -0.0099 -0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.006 0.0021"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0175 -0.01775 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0007 0.0282"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0138 -0.0156 -0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0089"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.026 -0.01725 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0017 0.0282"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.0207 -0.015 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0002"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.0207 -0.012 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0002 0.0279"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0233 -0.01775 -0.01315" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0007 0.0019"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0207 -0.017 -0.0044" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0194"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0207 -0.017 0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0089"/></geometry>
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
