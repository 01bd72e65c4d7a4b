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
      <origin xyz="-0.0351 -0.0483 0.0084" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0074"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="0.0367 0.00015 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0265 0.0711"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0.06015 0.0004 0.22315" rpy="0 0 0"/>
      <geometry><box size="0.0057 0.051 0.0131"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.0225 0.0371 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0298 0.0048 0.0198"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.0489 -0.00015 0.1037" rpy="0 0 0"/>
      <geometry><box size="0.0062 0.0477 0.0104"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="-0.04525 0.00025 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0145 0.0711 0.0554"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.0487 0 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0076 0.0534 0.0554"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0 0.0539 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.045 0.0134 0.0554"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="0.0492 -0.00035 0.13055" rpy="0 0 0"/>
      <geometry><box size="0.0064 0.0497 0.0435"/></geometry>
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
      <origin xyz="0 0.0397 0.0067" rpy="0 0 0"/>
      <geometry><box size="0.0978 0.0108 0.0136"/></geometry>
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
      <origin xyz="0 0.00285 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.1132 0.0653 0.008"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0362 -0.00005 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0326 0.0699 0.0198"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0.0002 0.0591 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0606 0.008 0.0145"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.0023 0 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0552 0.0762 0.0711"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.00005 -0.04775 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0521 0.0049 0.0554"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.0001 -0.03925 0.1207" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0087 0.0632"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="0.0445 0.00025 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.0937 0.0145"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.04165 -0.00005 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.0991 0.0145"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0503 -0.00005 0.22515" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0783 0.0091"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0581 -0.0002 0.22285" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0534 0.0137"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="0.00375 -0.0028 0.0067" rpy="0 0 0"/>
      <geometry><box size="0.1125 0.0746 0.0136"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0 -0.052 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0658 0.0044 0.0122"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.0506 0 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.007 0.083 0.0145"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.0027 0.0002 0.08675" rpy="0 0 0"/>
      <geometry><box size="0.0756 0.0808 0.0049"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0001 0.05135 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0648 0.0107 0.008"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.0002 -0.0478 0.12365" rpy="0 0 0"/>
      <geometry><box size="0.058 0.0088 0.0573"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0555 -0.00035 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0639 0.0145"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0 -0.0553 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0342 0.0106 0.0554"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.0018 -0.0037 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.074 0.1178 0.0145"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0.03295 -0.00005 0.099" rpy="0 0 0"/>
      <geometry><box size="0.0261 0.0699 0.0198"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.0437 0 0.08675" rpy="0 0 0"/>
      <geometry><box size="0.0176 0.0522 0.0049"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.06115 0.0001 0.22465" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0424 0.0101"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="0.0385 -0.00015 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.007 0.1043 0.0145"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="0.0001 -0.03435 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0956 0.0095 0.008"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="0.042 -0.0024 0.13055" rpy="0 0 0"/>
      <geometry><box size="0.0082 0.0652 0.0435"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="0.04135 0.00025 0.1798" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0711 0.0554"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.05165 0.00025 0.21795" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0675 0.0055"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.03035 -0.0002 0.04895" rpy="0 0 0"/>
      <geometry><box size="0.0105 0.0564 0.0711"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0001 0.04075 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0874 0.0107 0.008"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0562 -0.00005 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0076 0.0575 0.0122"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0469 -0.0002 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0884 0.0145"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="0.0557 -0.00005 0.22245" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0645 0.0145"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0527 0.00005 0.22515" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0725 0.0091"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0 -0.0425 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0888 0.005 0.0122"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="0.0001 -0.0433 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0814 0.0088 0.008"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="0 -0.05695 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0504 0.0057 0.0122"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="0.0001 -0.0519 0.2113" rpy="0 0 0"/>
      <geometry><box size="0.0604 0.0088 0.008"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="0 -0.04605 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0794 0.0023 0.0122"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="0.0046 -0.04845 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0646 0.0029 0.0122"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.03045 -0.04845 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0059 0.0029 0.0122"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0351 -0.0483 0.00075" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0017"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0351 -0.0483 0.00315" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0035"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="0 0.0488 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0784 0.0076 0.0122"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0 0.05625 0.006" rpy="0 0 0"/>
      <geometry><box size="0.0568 0.0077 0.0122"/></geometry>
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
      <origin xyz="0.0615 0 0.242" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0476 0.025"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.0054 -0.1352 0.5316" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.1042 0.0144"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0954 0.0924 0.35705" rpy="0 0 0"/>
      <geometry><box size="0.041 0.0108 0.0013"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.059 0.05595 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0161 0.0129"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.0772 0 0.5148" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.1816 0.0434"/></geometry>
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
      <origin xyz="0.06865 0 0.26385" rpy="0 0 0"/>
      <geometry><box size="0.0083 0.0788 0.0037"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="0.0054 0 0.54635" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.2134 0.0153"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="0.0054 0.1352 0.5316" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.1042 0.0144"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="0.0711 0.0924 0.4244" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0074 0.045"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="0.0776 0.05885 0.42345" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0021 0.0469"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.1196 0.0526 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0024 0.0032"/></geometry>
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
      <origin xyz="-0.125 0 0.29275" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.1124 0.0117"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="0.05785 0.10105 0.42675" rpy="0 0 0"/>
      <geometry><box size="0.0259 0.0101 0.0403"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.06985 0 0.3271" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.04 0.0338"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.14885 0 0.52235" rpy="0 0 0"/>
      <geometry><box size="0.0645 0.2112 0.0585"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="0.0054 0.16205 0.5088" rpy="0 0 0"/>
      <geometry><box size="0.0788 0.1213 0.0314"/></geometry>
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
      <origin xyz="-0.10595 0 0.36105" rpy="0 0 0"/>
      <geometry><box size="0.0621 0.2066 0.0013"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.10245 0 0.35905" rpy="0 0 0"/>
      <geometry><box size="0.0551 0.2048 0.0029"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.13105 0.0547 0.3343" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0074 0.0214"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.02335 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.1911 0.2334 0.0465"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.00395 0 0.242" rpy="0 0 0"/>
      <geometry><box size="0.1197 0.1276 0.025"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.1149 -0.0122 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1712 0.0129"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.05785 0 0.25825" rpy="0 0 0"/>
      <geometry><box size="0.0137 0.0768 0.0079"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.0593 0 0.5199" rpy="0 0 0"/>
      <geometry><box size="0.0292 0.2276 0.0536"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.11555 0.05825 0.2643" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0033 0.0022"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.1177 0 0.3361" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.1564 0.0178"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.1174 0 0.3029" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.1402 0.0088"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0.06025 0 0.3184" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.1212 0.0532"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.1199 0 0.29345" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1298 0.0103"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.09505 0 0.33345" rpy="0 0 0"/>
      <geometry><box size="0.0403 0.1696 0.0231"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.14635 0 0.35905" rpy="0 0 0"/>
      <geometry><box size="0.0331 0.1762 0.0029"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.1198 0.0393 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0076 0.0002"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.09125 0 0.3029" rpy="0 0 0"/>
      <geometry><box size="0.0327 0.156 0.0088"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.01085 0.1029 0.41365" rpy="0 0 0"/>
      <geometry><box size="0.1117 0.0138 0.0665"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="0.0738 -0.01175 0.37715" rpy="0 0 0"/>
      <geometry><box size="0.007 0.1017 0.0057"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.1111 0.0616 0.2642" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0022"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="0.07375 0 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.1972 0.0465"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.10145 0.08015 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.0531 0.0139 0.0129"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.1193 0.06055 0.28285" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0017 0.0049"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.112 0.06215 0.26975" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0035 0.0037"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.11305 0 0.2934" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.141 0.0104"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="0.0826 0 0.48805" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0844 0.0069"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.1318 0 0.3058" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0914 0.0146"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0.0709 0 0.30465" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0248 0.0113"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.10505 0 0.27485" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.1378 0.0069"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="0.00715 -0.03025 0.43035" rpy="0 0 0"/>
      <geometry><box size="0.1477 0.1591 0.0331"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0874 0 0.26965" rpy="0 0 0"/>
      <geometry><box size="0.025 0.141 0.0039"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.1198 0.03405 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0033 0.0002"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.1177 0 0.31195" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.1444 0.0095"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="0.0568 0.0896 0.4047" rpy="0 0 0"/>
      <geometry><box size="0.0248 0.013 0.0428"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="0.0736 0.086 0.4304" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0058 0.033"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="0.0771 0.07095 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0329 0.0465"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="0.07835 -0.01635 0.46995" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.1421 0.0465"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.0894 0 0.29185" rpy="0 0 0"/>
      <geometry><box size="0.029 0.1526 0.0135"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.1246 0.0392 0.26975" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0054 0.0037"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="0.0728 0.07465 0.3983" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0073 0.0112"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.12555 0 0.27655" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0988 0.0103"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.1172 0 0.2788" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1266 0.0058"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="0.0695 0 0.30465" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.041 0.0113"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.09505 0 0.31195" rpy="0 0 0"/>
      <geometry><box size="0.0403 0.1596 0.0095"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.1087 0.06405 0.26935" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0029 0.0045"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.0894 0 0.2762" rpy="0 0 0"/>
      <geometry><box size="0.029 0.1438 0.0042"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.08695 0 0.26335" rpy="0 0 0"/>
      <geometry><box size="0.0259 0.1382 0.0019"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.1087 0.0628 0.2642" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0024 0.0022"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="-0.0894 0 0.28015" rpy="0 0 0"/>
      <geometry><box size="0.029 0.1454 0.0039"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.1247 0.0351 0.2689" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0032 0.0054"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.11305 0 0.28375" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.1348 0.0043"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.11915 0.0549 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0026 0.0032"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="0.0697 0.08565 0.3975" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0051 0.0068"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.12825 0 0.27655" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0638 0.0103"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="-0.12605 0 0.2843" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.1044 0.0054"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="0.07315 0.06545 0.3945" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0115 0.0244"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.10245 0.0664 0.2653" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0008 0.003"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="0.07745 0.066 0.42795" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0018 0.0379"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="0.0764 0.0443 0.39035" rpy="0 0 0"/>
      <geometry><box size="0.004 0.01 0.0127"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="0.06705 0 0.33735" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0528 0.0153"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.1223 0 0.3343" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.1488 0.0214"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.1226 0 0.29345" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1236 0.0103"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="-0.0866 0 0.26485" rpy="0 0 0"/>
      <geometry><box size="0.0234 0.1388 0.0015"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="0.07295 0.0771 0.42535" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.0122 0.0431"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.1057 0.06515 0.2652" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0009 0.0032"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="-0.0894 0 0.2836" rpy="0 0 0"/>
      <geometry><box size="0.029 0.1468 0.0032"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="-0.1172 0 0.29575" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1352 0.0057"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.1219 0.04895 0.2647" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0025 0.0026"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="0.07675 0 0.38345" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.086 0.0015"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="0.0698 0.0771 0.3941" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0122 0.0196"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="-0.1172 0.06345 0.28785" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0041 0.0041"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="0.07655 -0.0111 0.3927" rpy="0 0 0"/>
      <geometry><box size="0.0055 0.1012 0.008"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="0.07275 0.0545 0.38515" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0108 0.0105"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="-0.112 0.0601 0.2642" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0018 0.0022"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="0.0829 0 0.4829" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.087 0.0036"/></geometry>
    </collision>
    <collision name="fine/part100">
      <origin xyz="-0.1253 0 0.3156" rpy="0 0 0"/>
      <geometry><box size="0.002 0.1264 0.011"/></geometry>
    </collision>
    <collision name="fine/part101">
      <origin xyz="-0.1195 0.0554 0.26945" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.002 0.0043"/></geometry>
    </collision>
    <collision name="fine/part102">
      <origin xyz="0.07515 0.062 0.39215" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0046 0.0075"/></geometry>
    </collision>
    <collision name="fine/part103">
      <origin xyz="-0.1321 0 0.29305" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0548 0.0111"/></geometry>
    </collision>
    <collision name="fine/part104">
      <origin xyz="-0.13515 -0.00365 0.329" rpy="0 0 0"/>
      <geometry><box size="0.0115 0.1095 0.032"/></geometry>
    </collision>
    <collision name="fine/part105">
      <origin xyz="0.07615 0.07375 0.4164" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0055 0.0114"/></geometry>
    </collision>
    <collision name="fine/part106">
      <origin xyz="-0.11625 0.0592 0.27035" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0018 0.0025"/></geometry>
    </collision>
    <collision name="fine/part107">
      <origin xyz="-0.112 0.06125 0.26605" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0029 0.0017"/></geometry>
    </collision>
    <collision name="fine/part108">
      <origin xyz="-0.1227 0.04095 0.2647" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0061 0.0026"/></geometry>
    </collision>
    <collision name="fine/part109">
      <origin xyz="-0.1294 0 0.2843" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0648 0.0054"/></geometry>
    </collision>
    <collision name="fine/part110">
      <origin xyz="-0.1007 0 0.26855" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.1374 0.0061"/></geometry>
    </collision>
    <collision name="fine/part111">
      <origin xyz="-0.0894 0 0.2721" rpy="0 0 0"/>
      <geometry><box size="0.029 0.1416 0.0014"/></geometry>
    </collision>
    <collision name="fine/part112">
      <origin xyz="-0.10065 0 0.2636" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.1336 0.0014"/></geometry>
    </collision>
    <collision name="fine/part113">
      <origin xyz="0.0673 0.02765 0.28795" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0227 0.0447"/></geometry>
    </collision>
    <collision name="fine/part114">
      <origin xyz="-0.1072 0 0.29185" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.147 0.0135"/></geometry>
    </collision>
    <collision name="fine/part115">
      <origin xyz="-0.11515 0.06075 0.26985" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0015 0.0035"/></geometry>
    </collision>
    <collision name="fine/part116">
      <origin xyz="0.08225 0 0.4671" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0804 0.0052"/></geometry>
    </collision>
    <collision name="fine/part117">
      <origin xyz="0.07545 0.0545 0.3909" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0108 0.0122"/></geometry>
    </collision>
    <collision name="fine/part118">
      <origin xyz="-0.1229 -0.0426 0.26875" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0196 0.0057"/></geometry>
    </collision>
    <collision name="fine/part119">
      <origin xyz="-0.1173 0.057 0.2646" rpy="0 0 0"/>
      <geometry><box size="0.0004 0.0006 0.0016"/></geometry>
    </collision>
    <collision name="fine/part120">
      <origin xyz="0.0633 0 0.35975" rpy="0 0 0"/>
      <geometry><box size="0.0088 0.1304 0.0043"/></geometry>
    </collision>
    <collision name="fine/part121">
      <origin xyz="-0.11605 -0.05865 0.26845" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0057 0.0063"/></geometry>
    </collision>
    <collision name="fine/part122">
      <origin xyz="-0.1226 0 0.28685" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1186 0.0033"/></geometry>
    </collision>
    <collision name="fine/part123">
      <origin xyz="0.0756 0.0633 0.4038" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0072 0.0162"/></geometry>
    </collision>
    <collision name="fine/part124">
      <origin xyz="-0.12845 0 0.2949" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.1028 0.0074"/></geometry>
    </collision>
    <collision name="fine/part125">
      <origin xyz="-0.1258 -0.0075 0.2675" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0688 0.0082"/></geometry>
    </collision>
    <collision name="fine/part126">
      <origin xyz="-0.12495 0.03015 0.2685" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0069 0.0062"/></geometry>
    </collision>
    <collision name="fine/part127">
      <origin xyz="-0.1223 0 0.3202" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.1392 0.0072"/></geometry>
    </collision>
    <collision name="fine/part128">
      <origin xyz="0.06505 0 0.3652" rpy="0 0 0"/>
      <geometry><box size="0.0109 0.1016 0.007"/></geometry>
    </collision>
    <collision name="fine/part129">
      <origin xyz="-0.11765 0.0579 0.27" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0024 0.0032"/></geometry>
    </collision>
    <collision name="fine/part130">
      <origin xyz="0.0652 -0.02445 0.33935" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0079 0.0113"/></geometry>
    </collision>
    <collision name="fine/part131">
      <origin xyz="-0.10925 0 0.27485" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.1336 0.0069"/></geometry>
    </collision>
    <collision name="fine/part132">
      <origin xyz="-0.1072 0 0.28015" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.1396 0.0039"/></geometry>
    </collision>
    <collision name="fine/part133">
      <origin xyz="-0.0874 0 0.2667" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1396 0.0024"/></geometry>
    </collision>
    <collision name="fine/part134">
      <origin xyz="0.07135 0.00955 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0271 0.0335"/></geometry>
    </collision>
    <collision name="fine/part135">
      <origin xyz="0.07695 0.0528 0.38955" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0074 0.0039"/></geometry>
    </collision>
    <collision name="fine/part136">
      <origin xyz="-0.122 0 0.3029" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.1318 0.0088"/></geometry>
    </collision>
    <collision name="fine/part137">
      <origin xyz="0.077 0.03625 0.38645" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0065 0.0049"/></geometry>
    </collision>
    <collision name="fine/part138">
      <origin xyz="0.0783 0.0535 0.4243" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0088 0.0452"/></geometry>
    </collision>
    <collision name="fine/part139">
      <origin xyz="-0.1198 -0.05265 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0071 0.0032"/></geometry>
    </collision>
    <collision name="fine/part140">
      <origin xyz="0.07755 0.0611 0.42345" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0028 0.0469"/></geometry>
    </collision>
    <collision name="fine/part141">
      <origin xyz="-0.1229 0.04715 0.26875" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0023 0.0057"/></geometry>
    </collision>
    <collision name="fine/part142">
      <origin xyz="-0.1187 0.05705 0.27025" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0015 0.0027"/></geometry>
    </collision>
    <collision name="fine/part143">
      <origin xyz="0.00645 -0.0293 0.3998" rpy="0 0 0"/>
      <geometry><box size="0.1463 0.1572 0.0064"/></geometry>
    </collision>
    <collision name="fine/part144">
      <origin xyz="-0.1198 -0.05405 0.26895" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0075 0.0053"/></geometry>
    </collision>
    <collision name="fine/part145">
      <origin xyz="-0.1223 0 0.31195" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.1356 0.0095"/></geometry>
    </collision>
    <collision name="fine/part146">
      <origin xyz="0.0777 0.0535 0.40085" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0088 0.0021"/></geometry>
    </collision>
    <collision name="fine/part147">
      <origin xyz="0.066 0 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0562 0.0129"/></geometry>
    </collision>
    <collision name="fine/part148">
      <origin xyz="-0.124 0.03715 0.2686" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0087 0.0054"/></geometry>
    </collision>
    <collision name="fine/part149">
      <origin xyz="-0.1177 0 0.32195" rpy="0 0 0"/>
      <geometry><box size="0.0054 0.1494 0.0107"/></geometry>
    </collision>
    <collision name="fine/part150">
      <origin xyz="0.075 0.06875 0.403" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0039 0.006"/></geometry>
    </collision>
    <collision name="fine/part151">
      <origin xyz="0.06135 -0.008 0.35125" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.112 0.0129"/></geometry>
    </collision>
    <collision name="fine/part152">
      <origin xyz="-0.1172 0 0.27455" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1236 0.0029"/></geometry>
    </collision>
    <collision name="fine/part153">
      <origin xyz="0.05935 0 0.3652" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.134 0.007"/></geometry>
    </collision>
    <collision name="fine/part154">
      <origin xyz="-0.12225 0.0503 0.26875" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0042 0.0057"/></geometry>
    </collision>
    <collision name="fine/part155">
      <origin xyz="-0.1172 0 0.29235" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1324 0.0015"/></geometry>
    </collision>
    <collision name="fine/part156">
      <origin xyz="-0.1061 -0.03275 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0657 0.0038"/></geometry>
    </collision>
    <collision name="fine/part157">
      <origin xyz="-0.1172 0 0.28545" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1288 0.0009"/></geometry>
    </collision>
    <collision name="fine/part158">
      <origin xyz="-0.10315 -0.0459 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0418 0.0038"/></geometry>
    </collision>
    <collision name="fine/part159">
      <origin xyz="-0.09985 0 0.26485" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.1356 0.0015"/></geometry>
    </collision>
    <collision name="fine/part160">
      <origin xyz="-0.11555 -0.04485 0.2643" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0301 0.0022"/></geometry>
    </collision>
    <collision name="fine/part161">
      <origin xyz="-0.1199 0 0.28685" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1244 0.0033"/></geometry>
    </collision>
    <collision name="fine/part162">
      <origin xyz="0.07075 0.086 0.41915" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0058 0.0369"/></geometry>
    </collision>
    <collision name="fine/part163">
      <origin xyz="-0.112 -0.062 0.2692" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0038 0.0048"/></geometry>
    </collision>
    <collision name="fine/part164">
      <origin xyz="-0.10445 -0.0661 0.26915" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.0038 0.0049"/></geometry>
    </collision>
    <collision name="fine/part165">
      <origin xyz="0.07225 0 0.37075" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.07 0.0073"/></geometry>
    </collision>
    <collision name="fine/part166">
      <origin xyz="-0.11135 0 0.3029" rpy="0 0 0"/>
      <geometry><box size="0.0077 0.148 0.0088"/></geometry>
    </collision>
    <collision name="fine/part167">
      <origin xyz="-0.09505 0 0.3193" rpy="0 0 0"/>
      <geometry><box size="0.0403 0.1614 0.0054"/></geometry>
    </collision>
    <collision name="fine/part168">
      <origin xyz="0.07695 0.069 0.4302" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0044 0.0334"/></geometry>
    </collision>
    <collision name="fine/part169">
      <origin xyz="0.06365 0.03345 0.3053" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0259 0.0794"/></geometry>
    </collision>
    <collision name="fine/part170">
      <origin xyz="0.06365 -0.03845 0.2904" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0159 0.0496"/></geometry>
    </collision>
    <collision name="fine/part171">
      <origin xyz="0.0037 -0.0843 0.38645" rpy="0 0 0"/>
      <geometry><box size="0.1408 0.046 0.0049"/></geometry>
    </collision>
    <collision name="fine/part172">
      <origin xyz="0.08275 0 0.47155" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0848 0.0039"/></geometry>
    </collision>
    <collision name="fine/part173">
      <origin xyz="-0.1229 -0.00605 0.2647" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0883 0.0026"/></geometry>
    </collision>
    <collision name="fine/part174">
      <origin xyz="0.00325 -0.0826 0.38205" rpy="0 0 0"/>
      <geometry><box size="0.1399 0.049 0.0043"/></geometry>
    </collision>
    <collision name="fine/part175">
      <origin xyz="-0.12785 0 0.3156" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.1174 0.011"/></geometry>
    </collision>
    <collision name="fine/part176">
      <origin xyz="-0.1061 0.0307 0.2631" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0616 0.0002"/></geometry>
    </collision>
    <collision name="fine/part177">
      <origin xyz="-0.10595 0.0657 0.26975" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0024 0.0037"/></geometry>
    </collision>
    <collision name="fine/part178">
      <origin xyz="-0.10315 0.018 0.2631" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0862 0.0002"/></geometry>
    </collision>
    <collision name="fine/part179">
      <origin xyz="0.07055 0.06545 0.3868" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0115 0.0138"/></geometry>
    </collision>
    <collision name="fine/part180">
      <origin xyz="-0.11555 0.00655 0.2633" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0731 0.0002"/></geometry>
    </collision>
    <collision name="fine/part181">
      <origin xyz="-0.11305 0 0.28705" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.136 0.0025"/></geometry>
    </collision>
    <collision name="fine/part182">
      <origin xyz="-0.112 0.06155 0.26745" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0029 0.0013"/></geometry>
    </collision>
    <collision name="fine/part183">
      <origin xyz="0.0764 0.05885 0.3953" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0021 0.0034"/></geometry>
    </collision>
    <collision name="fine/part184">
      <origin xyz="-0.12765 0 0.28915" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0946 0.0045"/></geometry>
    </collision>
    <collision name="fine/part185">
      <origin xyz="-0.11765 -0.00025 0.26335" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.1007 0.0001"/></geometry>
    </collision>
    <collision name="fine/part186">
      <origin xyz="0.0631 -0.0337 0.33005" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0178 0.0299"/></geometry>
    </collision>
    <collision name="fine/part187">
      <origin xyz="-0.10315 0.0651 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.002 0.0038"/></geometry>
    </collision>
    <collision name="fine/part188">
      <origin xyz="0.07665 0.00445 0.3814" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0595 0.003"/></geometry>
    </collision>
    <collision name="fine/part189">
      <origin xyz="-0.1061 0.06305 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0035 0.0038"/></geometry>
    </collision>
    <collision name="fine/part190">
      <origin xyz="0.06705 0 0.32" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0632 0.0196"/></geometry>
    </collision>
    <collision name="fine/part191">
      <origin xyz="0.0759 0.0799 0.43765" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0042 0.0185"/></geometry>
    </collision>
    <collision name="fine/part192">
      <origin xyz="0.0652 -0.0275 0.32585" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0048 0.0159"/></geometry>
    </collision>
    <collision name="fine/part193">
      <origin xyz="-0.1071 0 0.27485" rpy="0 0 0"/>
      <geometry><box size="0.002 0.1358 0.0069"/></geometry>
    </collision>
    <collision name="fine/part194">
      <origin xyz="-0.1172 0.059 0.2723" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.004 0.0018"/></geometry>
    </collision>
    <collision name="fine/part195">
      <origin xyz="-0.11555 0.0498 0.26345" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0138 0.0005"/></geometry>
    </collision>
    <collision name="fine/part196">
      <origin xyz="0.07575 0.069 0.4097" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0044 0.0078"/></geometry>
    </collision>
    <collision name="fine/part197">
      <origin xyz="-0.1226 0 0.28325" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.117 0.0041"/></geometry>
    </collision>
    <collision name="fine/part198">
      <origin xyz="0.06745 -0.0269 0.30605" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0032 0.0085"/></geometry>
    </collision>
    <collision name="fine/part199">
      <origin xyz="-0.12515 0 0.30435" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.119 0.0117"/></geometry>
    </collision>
    <collision name="fine/part200">
      <origin xyz="0.07555 -0.01415 0.38645" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.0947 0.0049"/></geometry>
    </collision>
    <collision name="fine/part201">
      <origin xyz="0.06835 -0.02085 0.29825" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0091 0.0241"/></geometry>
    </collision>
    <collision name="fine/part202">
      <origin xyz="0.06715 -0.03405 0.28795" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0099 0.0447"/></geometry>
    </collision>
    <collision name="fine/part203">
      <origin xyz="-0.1144 0.0603 0.26715" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0006 0.0021"/></geometry>
    </collision>
    <collision name="fine/part204">
      <origin xyz="-0.112 -0.06125 0.26605" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0029 0.0017"/></geometry>
    </collision>
    <collision name="fine/part205">
      <origin xyz="-0.11555 0.0586 0.2673" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.003 0.004"/></geometry>
    </collision>
    <collision name="fine/part206">
      <origin xyz="0.0731 -0.0045 0.38205" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.1076 0.0043"/></geometry>
    </collision>
    <collision name="fine/part207">
      <origin xyz="-0.112 -0.05445 0.2642" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0157 0.0022"/></geometry>
    </collision>
    <collision name="fine/part208">
      <origin xyz="-0.1087 -0.06385 0.2684" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0033 0.0064"/></geometry>
    </collision>
    <collision name="fine/part209">
      <origin xyz="0.0695 0 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0558 0.0335"/></geometry>
    </collision>
    <collision name="fine/part210">
      <origin xyz="-0.1172 0 0.29075" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1318 0.0019"/></geometry>
    </collision>
    <collision name="fine/part211">
      <origin xyz="-0.10595 0.0651 0.26735" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0018 0.0013"/></geometry>
    </collision>
    <collision name="fine/part212">
      <origin xyz="-0.1121 0.0647 0.27975" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.003 0.0039"/></geometry>
    </collision>
    <collision name="fine/part213">
      <origin xyz="-0.11765 0.057 0.2669" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0024 0.0032"/></geometry>
    </collision>
    <collision name="fine/part214">
      <origin xyz="-0.1087 -0.05595 0.2642" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0161 0.0022"/></geometry>
    </collision>
    <collision name="fine/part215">
      <origin xyz="0.0709 0.0574 0.3789" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0104 0.0022"/></geometry>
    </collision>
    <collision name="fine/part216">
      <origin xyz="0.0647 0 0.37" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.1354 0.003"/></geometry>
    </collision>
    <collision name="fine/part217">
      <origin xyz="-0.11975 0.05755 0.27445" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0027 0.0061"/></geometry>
    </collision>
    <collision name="fine/part218">
      <origin xyz="-0.1072 0 0.2836" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.141 0.0032"/></geometry>
    </collision>
    <collision name="fine/part219">
      <origin xyz="0.0775 0.06385 0.42565" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0029 0.0425"/></geometry>
    </collision>
    <collision name="fine/part220">
      <origin xyz="-0.112 0.00435 0.2632" rpy="0 0 0"/>
      <geometry><box size="0.004 0.1023 0.0002"/></geometry>
    </collision>
    <collision name="fine/part221">
      <origin xyz="-0.1087 0.06335 0.26625" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0023 0.0021"/></geometry>
    </collision>
    <collision name="fine/part222">
      <origin xyz="-0.12315 0 0.27485" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.1068 0.0069"/></geometry>
    </collision>
    <collision name="fine/part223">
      <origin xyz="0.0767 0.05885 0.39855" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0021 0.0033"/></geometry>
    </collision>
    <collision name="fine/part224">
      <origin xyz="0.0575 0 0.242" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0618 0.025"/></geometry>
    </collision>
    <collision name="fine/part225">
      <origin xyz="0.0722 0.04565 0.37755" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0133 0.0049"/></geometry>
    </collision>
    <collision name="fine/part226">
      <origin xyz="0.0677 -0.0288 0.28795" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.001 0.0447"/></geometry>
    </collision>
    <collision name="fine/part227">
      <origin xyz="-0.12045 0.0524 0.26895" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0042 0.0053"/></geometry>
    </collision>
    <collision name="fine/part228">
      <origin xyz="-0.1172 -0.059 0.2723" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.004 0.0018"/></geometry>
    </collision>
    <collision name="fine/part229">
      <origin xyz="0.07115 -0.0144 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0174 0.0335"/></geometry>
    </collision>
    <collision name="fine/part230">
      <origin xyz="-0.12365 0.04375 0.26875" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0049 0.0057"/></geometry>
    </collision>
    <collision name="fine/part231">
      <origin xyz="0.0831 0 0.4792" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0878 0.004"/></geometry>
    </collision>
    <collision name="fine/part232">
      <origin xyz="-0.1087 0.0045 0.2632" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.105 0.0002"/></geometry>
    </collision>
    <collision name="fine/part233">
      <origin xyz="-0.1121 0 0.27275" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.1284 0.0027"/></geometry>
    </collision>
    <collision name="fine/part234">
      <origin xyz="-0.11465 0.06325 0.27975" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0023 0.0039"/></geometry>
    </collision>
    <collision name="fine/part235">
      <origin xyz="-0.15095 0 0.36105" rpy="0 0 0"/>
      <geometry><box size="0.0283 0.1848 0.0013"/></geometry>
    </collision>
    <collision name="fine/part236">
      <origin xyz="0.0766 0.07445 0.43445" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0069 0.0249"/></geometry>
    </collision>
    <collision name="fine/part237">
      <origin xyz="-0.10315 0.0626 0.2631" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0032 0.0002"/></geometry>
    </collision>
    <collision name="fine/part238">
      <origin xyz="-0.1302 0 0.28915" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.057 0.0045"/></geometry>
    </collision>
    <collision name="fine/part239">
      <origin xyz="-0.1184 0.05665 0.26795" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0007 0.0021"/></geometry>
    </collision>
    <collision name="fine/part240">
      <origin xyz="-0.12455 0.02935 0.2645" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0053 0.0022"/></geometry>
    </collision>
    <collision name="fine/part241">
      <origin xyz="0.07685 0.0573 0.39585" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0012 0.0081"/></geometry>
    </collision>
    <collision name="fine/part242">
      <origin xyz="0.0044 -0.0846 0.3927" rpy="0 0 0"/>
      <geometry><box size="0.1422 0.046 0.008"/></geometry>
    </collision>
    <collision name="fine/part243">
      <origin xyz="0.0647 0 0.3725" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.1366 0.0022"/></geometry>
    </collision>
    <collision name="fine/part244">
      <origin xyz="-0.12245 0.04585 0.2647" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0041 0.0026"/></geometry>
    </collision>
    <collision name="fine/part245">
      <origin xyz="-0.1087 0.0593 0.2632" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0002"/></geometry>
    </collision>
    <collision name="fine/part246">
      <origin xyz="-0.0894 0 0.27345" rpy="0 0 0"/>
      <geometry><box size="0.029 0.142 0.0015"/></geometry>
    </collision>
    <collision name="fine/part247">
      <origin xyz="0.0066 -0.02955 0.4084" rpy="0 0 0"/>
      <geometry><box size="0.1466 0.1577 0.0112"/></geometry>
    </collision>
    <collision name="fine/part248">
      <origin xyz="-0.13515 0 0.3078" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.05 0.0106"/></geometry>
    </collision>
    <collision name="fine/part249">
      <origin xyz="-0.1121 -0.0642 0.27785" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.004 0.0077"/></geometry>
    </collision>
    <collision name="fine/part250">
      <origin xyz="-0.1121 0.0637 0.27595" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.003 0.0039"/></geometry>
    </collision>
    <collision name="fine/part251">
      <origin xyz="0.069 0 0.37735" rpy="0 0 0"/>
      <geometry><box size="0.003 0.14 0.0053"/></geometry>
    </collision>
    <collision name="fine/part252">
      <origin xyz="-0.1172 0.06215 0.28335" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0041 0.0035"/></geometry>
    </collision>
    <collision name="fine/part253">
      <origin xyz="0.0652 -0.0317 0.32195" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0038 0.0137"/></geometry>
    </collision>
    <collision name="fine/part254">
      <origin xyz="-0.1269 0 0.3367" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.1402 0.0166"/></geometry>
    </collision>
    <collision name="fine/part255">
      <origin xyz="-0.1198 -0.03475 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0289 0.0002"/></geometry>
    </collision>
    <collision name="fine/part256">
      <origin xyz="-0.1269 0 0.3247" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.131 0.0076"/></geometry>
    </collision>
    <collision name="fine/part257">
      <origin xyz="-0.1172 -0.06215 0.28335" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0041 0.0035"/></geometry>
    </collision>
    <collision name="fine/part258">
      <origin xyz="0.06815 -0.0269 0.28375" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0032 0.0363"/></geometry>
    </collision>
    <collision name="fine/part259">
      <origin xyz="-0.11895 0.0554 0.26685" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.002 0.0011"/></geometry>
    </collision>
    <collision name="fine/part260">
      <origin xyz="-0.1198 -0.00055 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0397 0.0002"/></geometry>
    </collision>
    <collision name="fine/part261">
      <origin xyz="0.0647 0 0.37415" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.1372 0.0013"/></geometry>
    </collision>
    <collision name="fine/part262">
      <origin xyz="-0.1172 -0.06345 0.28785" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0041 0.0041"/></geometry>
    </collision>
    <collision name="fine/part263">
      <origin xyz="-0.10295 0.06695 0.2699" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0021 0.0034"/></geometry>
    </collision>
    <collision name="fine/part264">
      <origin xyz="-0.10295 0.0664 0.2675" rpy="0 0 0"/>
      <geometry><box size="0.0031 0.0016 0.0016"/></geometry>
    </collision>
    <collision name="fine/part265">
      <origin xyz="-0.1198 0.0218 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0052 0.0002"/></geometry>
    </collision>
    <collision name="fine/part266">
      <origin xyz="-0.1198 0.04535 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0049 0.0002"/></geometry>
    </collision>
    <collision name="fine/part267">
      <origin xyz="-0.11465 -0.06275 0.27785" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0033 0.0077"/></geometry>
    </collision>
    <collision name="fine/part268">
      <origin xyz="-0.11465 0 0.27275" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.1246 0.0027"/></geometry>
    </collision>
    <collision name="fine/part269">
      <origin xyz="-0.1198 0.02645 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0043 0.0002"/></geometry>
    </collision>
    <collision name="fine/part270">
      <origin xyz="-0.11465 0.06225 0.27595" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0023 0.0039"/></geometry>
    </collision>
    <collision name="fine/part271">
      <origin xyz="-0.112 0.05735 0.2632" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0039 0.0002"/></geometry>
    </collision>
    <collision name="fine/part272">
      <origin xyz="-0.1198 0.03055 0.2634" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0041 0.0002"/></geometry>
    </collision>
    <collision name="fine/part273">
      <origin xyz="-0.1277 0 0.30435" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.1098 0.0117"/></geometry>
    </collision>
    <collision name="fine/part274">
      <origin xyz="0.07705 0.05295 0.3956" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0077 0.0086"/></geometry>
    </collision>
    <collision name="fine/part275">
      <origin xyz="-0.1226 0 0.2798" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1144 0.0032"/></geometry>
    </collision>
    <collision name="fine/part276">
      <origin xyz="-0.1199 0 0.2785" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1186 0.0006"/></geometry>
    </collision>
    <collision name="fine/part277">
      <origin xyz="-0.1199 0 0.2789" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1188 0.0006"/></geometry>
    </collision>
    <collision name="fine/part278">
      <origin xyz="-0.1199 0 0.2793" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1192 0.0006"/></geometry>
    </collision>
    <collision name="fine/part279">
      <origin xyz="-0.11765 0.0534 0.26435" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0068 0.0021"/></geometry>
    </collision>
    <collision name="fine/part280">
      <origin xyz="-0.1199 -0.05895 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0049 0.0059"/></geometry>
    </collision>
    <collision name="fine/part281">
      <origin xyz="-0.1204 0 0.27785" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.1184 0.0009"/></geometry>
    </collision>
    <collision name="fine/part282">
      <origin xyz="-0.1204 -0.0547 0.27445" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0084 0.0061"/></geometry>
    </collision>
    <collision name="fine/part283">
      <origin xyz="-0.1199 0.0582 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0034 0.0059"/></geometry>
    </collision>
    <collision name="fine/part284">
      <origin xyz="-0.12075 0.0534 0.27445" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0058 0.0061"/></geometry>
    </collision>
    <collision name="fine/part285">
      <origin xyz="0.07575 0.0365 0.382" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.005 0.0018"/></geometry>
    </collision>
    <collision name="fine/part286">
      <origin xyz="0.0765 -0.0321 0.3814" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0138 0.003"/></geometry>
    </collision>
    <collision name="fine/part287">
      <origin xyz="0.08295 0 0.4753" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0868 0.004"/></geometry>
    </collision>
    <collision name="fine/part288">
      <origin xyz="-0.11765 -0.05385 0.26435" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0069 0.0021"/></geometry>
    </collision>
    <collision name="fine/part289">
      <origin xyz="0.07165 -0.00485 0.28235" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0019 0.0335"/></geometry>
    </collision>
    <collision name="fine/part290">
      <origin xyz="-0.1198 0.04955 0.2649" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0039 0.0032"/></geometry>
    </collision>
    <collision name="fine/part291">
      <origin xyz="-0.12315 0 0.36335" rpy="0 0 0"/>
      <geometry><box size="0.0965 0.2082 0.0035"/></geometry>
    </collision>
    <collision name="fine/part292">
      <origin xyz="-0.12725 0 0.3725" rpy="0 0 0"/>
      <geometry><box size="0.1047 0.2082 0.015"/></geometry>
    </collision>
    <collision name="fine/part293">
      <origin xyz="-0.016 -0.10352 0.3679" rpy="0.2618 0 0"/>
      <geometry><box size="0.1182 0.0077 0.0263"/></geometry>
    </collision>
    <collision name="fine/part294">
      <origin xyz="-0.02045 -0.07911 0.31025" rpy="0.2618 0 0"/>
      <geometry><box size="0.1093 0.0098 0.1011"/></geometry>
    </collision>
    <collision name="fine/part295">
      <origin xyz="0.00005 -0.06055 0.25544" rpy="0.2618 0 0"/>
      <geometry><box size="0.0683 0.0159 0.0146"/></geometry>
    </collision>
    <collision name="fine/part296">
      <origin xyz="-0.0267 -0.09708 0.29617" rpy="0.2618 0 0"/>
      <geometry><box size="0.0546 0.0112 0.0682"/></geometry>
    </collision>
    <collision name="fine/part297">
      <origin xyz="-0.0044 -0.0866 0.29898" rpy="0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="fine/part298">
      <origin xyz="0.03255 -0.10084 0.31018" rpy="0.2618 0 0"/>
      <geometry><box size="0.0401 0.0112 0.0392"/></geometry>
    </collision>
    <collision name="fine/part299">
      <origin xyz="0.0471 -0.07646 0.31619" rpy="0.2618 0 0"/>
      <geometry><box size="0.026 0.018 0.1402"/></geometry>
    </collision>
    <collision name="fine/part300">
      <origin xyz="0.0476 -0.04452 0.25823" rpy="0.2618 0 0"/>
      <geometry><box size="0.021 0.0141 0.0117"/></geometry>
    </collision>
    <collision name="fine/part301">
      <origin xyz="-0.02765 -0.10935 0.29289" rpy="0.2618 0 0"/>
      <geometry><box size="0.0255 0.0144 0.0682"/></geometry>
    </collision>
    <collision name="fine/part302">
      <origin xyz="-0.05455 -0.05069 0.25808" rpy="0.2618 0 0"/>
      <geometry><box size="0.0411 0.0261 0.0146"/></geometry>
    </collision>
    <collision name="fine/part303">
      <origin xyz="0.0349 -0.1131 0.30689" rpy="0.2618 0 0"/>
      <geometry><box size="0.0146 0.0144 0.0392"/></geometry>
    </collision>
    <collision name="fine/part304">
      <origin xyz="0.06205 -0.05467 0.2961" rpy="0.2618 0 0"/>
      <geometry><box size="0.0083 0.0141 0.0745"/></geometry>
    </collision>
    <collision name="fine/part305">
      <origin xyz="0.06475 -0.07179 0.35999" rpy="0.2618 0 0"/>
      <geometry><box size="0.0117 0.0141 0.058"/></geometry>
    </collision>
    <collision name="fine/part306">
      <origin xyz="-0.02045 0.07993 0.3133" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0098 0.0948"/></geometry>
    </collision>
    <collision name="fine/part307">
      <origin xyz="-0.01665 0.10559 0.36636" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1169 0.0029 0.0192"/></geometry>
    </collision>
    <collision name="fine/part308">
      <origin xyz="0.00005 0.06055 0.25544" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0683 0.0159 0.0146"/></geometry>
    </collision>
    <collision name="fine/part309">
      <origin xyz="-0.02765 0.10935 0.29289" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0255 0.0144 0.0682"/></geometry>
    </collision>
    <collision name="fine/part310">
      <origin xyz="-0.0044 0.0866 0.29898" rpy="-0.2618 0 0"/>
      <geometry><box size="0.114 0.0107 0.0682"/></geometry>
    </collision>
    <collision name="fine/part311">
      <origin xyz="0.05035 0.07772 0.32088" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0195 0.018 0.1305"/></geometry>
    </collision>
    <collision name="fine/part312">
      <origin xyz="0.03985 0.10938 0.30789" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0047 0.0067 0.0392"/></geometry>
    </collision>
    <collision name="fine/part313">
      <origin xyz="0.0476 0.04452 0.25823" rpy="-0.2618 0 0"/>
      <geometry><box size="0.021 0.0141 0.0117"/></geometry>
    </collision>
    <collision name="fine/part314">
      <origin xyz="-0.0267 0.09708 0.29617" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0546 0.0112 0.0682"/></geometry>
    </collision>
    <collision name="fine/part315">
      <origin xyz="-0.05455 0.05069 0.25808" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0411 0.0261 0.0146"/></geometry>
    </collision>
    <collision name="fine/part316">
      <origin xyz="0.03255 0.10084 0.31018" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0401 0.0112 0.0392"/></geometry>
    </collision>
    <collision name="fine/part317">
      <origin xyz="0.0326 0.1131 0.30689" rpy="-0.2618 0 0"/>
      <geometry><box size="0.01 0.0144 0.0392"/></geometry>
    </collision>
    <collision name="fine/part318">
      <origin xyz="0.0374 0.0731 0.30363" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0066 0.018 0.1142"/></geometry>
    </collision>
    <collision name="fine/part319">
      <origin xyz="0.06205 0.05895 0.31208" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0083 0.0141 0.1076"/></geometry>
    </collision>
    <collision name="fine/part320">
      <origin xyz="-0.02045 0.06696 0.26449" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1093 0.0086 0.0064"/></geometry>
    </collision>
    <collision name="fine/part321">
      <origin xyz="-0.016 0.10216 0.36826" rpy="-0.2618 0 0"/>
      <geometry><box size="0.1182 0.0049 0.0263"/></geometry>
    </collision>
    <collision name="fine/part322">
      <origin xyz="0.05935 0.07606 0.37593" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0009 0.0141 0.025"/></geometry>
    </collision>
    <collision name="fine/part323">
      <origin xyz="0.0646 0.07268 0.37663" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0098 0.0072 0.0072"/></geometry>
    </collision>
    <collision name="fine/part324">
      <origin xyz="0.06515 0.07757 0.3837" rpy="-0.2618 0 0"/>
      <geometry><box size="0.0109 0.013 0.0092"/></geometry>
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
      <origin xyz="0.0647 0 0.12335" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.1442 0.0047"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.0544 0.0794 0.11125" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.052 0.0281"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="0.0612 0.1004 0.08785" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0008 0.0031"/></geometry>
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
      <origin xyz="0.0326 0.10305 0.0641" rpy="0 0 0"/>
      <geometry><box size="0.0242 0.0067 0.0088"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.04025 0 0.0871" rpy="0 0 0"/>
      <geometry><box size="0.0227 0.2058 0.065"/></geometry>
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
      <origin xyz="0.05105 0 0.1226" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.1706 0.0076"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="0.04845 0 0.1096" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.2144 0.0338"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="0.0518 0 0.05795" rpy="0 0 0"/>
      <geometry><box size="0.0146 0.203 0.0093"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="0.0572 0.07565 0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0535 0.0199"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="0.0326 0 0.07025" rpy="0 0 0"/>
      <geometry><box size="0.0242 0.2144 0.0039"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="0.0647 0 0.0548" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.1772 0.0044"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="0.0318 0 0.123" rpy="0 0 0"/>
      <geometry><box size="0.0226 0.184 0.01"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0.0572 0.1035 0.0993" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0024 0.01"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.0647 0.06685 0.089" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0463 0.0642"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.0464 0 0.1098" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.2154 0.034"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="0.0326 0 0.05725" rpy="0 0 0"/>
      <geometry><box size="0.0242 0.208 0.0053"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="0.0647 -0.0733 0.089" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0592 0.0642"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="0.0544 0.07725 0.07445" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0533 0.0239"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0.04385 0 0.1233" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.1718 0.0072"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="0.0544 -0.07725 0.07445" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0533 0.0239"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0.05255 0.0784 0.07645" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0538 0.0279"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="0.0318 0 0.07385" rpy="0 0 0"/>
      <geometry><box size="0.0226 0.2156 0.0037"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="0.0572 -0.07565 0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0535 0.0199"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="0.0662 0.0984 0.0974" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0026 0.0284"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="0.05255 -0.0784 0.07645" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0538 0.0279"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="0.05105 0.1016 0.0765" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0084 0.028"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="0.0464 0.1034 0.0766" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.008 0.0282"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="0.0326 -0.10305 0.0641" rpy="0 0 0"/>
      <geometry><box size="0.0242 0.0067 0.0088"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.0647 0.09355 0.08685" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0073 0.0571"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="0.05105 -0.1016 0.0765" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0084 0.028"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="0.04985 0.1022 0.0765" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0082 0.028"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="0.0318 0.09945 0.09685" rpy="0 0 0"/>
      <geometry><box size="0.0226 0.0193 0.0427"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="0.0544 0.0812 0.0944" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0478 0.0022"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="0.0572 0 0.0837" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.2056 0.0028"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0.05255 0.08055 0.0915" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0499 0.0024"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="0.0318 -0.09945 0.09685" rpy="0 0 0"/>
      <geometry><box size="0.0226 0.0193 0.0427"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="0.04985 -0.1022 0.0765" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0082 0.028"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="0.049 0.10265 0.07655" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0079 0.0281"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="0.0544 0 0.0876" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.2086 0.0026"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="0.04385 0.1058 0.08065" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0034 0.0173"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.0042 -0.0744 0.0952" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0678 0.0632"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="0.0572 0.0792 0.0933" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0498 0.0022"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0042 -0.0727 0.0592" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0644 0.0092"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="0.04385 -0.1058 0.08065" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0034 0.0173"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0.049 -0.10265 0.07655" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0079 0.0281"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="0.06085 0.10175 0.0967" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0023 0.0294"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="0.05105 0.1058 0.0937" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0008 0.0022"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="0.04845 0.10295 0.07655" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0077 0.0281"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="0.04985 0.10625 0.09375" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0007 0.0023"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="0.05255 0 0.1124" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.212 0.0278"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="0.0544 0.10425 0.09225" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0013 0.0023"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="0.06315 0.09965 0.08965" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0023 0.0017"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="0.04845 -0.10295 0.07655" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0077 0.0281"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="0.04985 0 0.1116" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.2136 0.0298"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="0.0464 -0.1034 0.0766" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.008 0.0282"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="0.04985 0.1064 0.0958" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0006 0.0022"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="0.06315 0.09865 0.1103" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0031 0.0036"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="0.049 0 0.11065" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.214 0.0317"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="0.06315 0.0997 0.10235" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0022 0.0127"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="0.06035 0.09895 0.10885" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0037 0.0077"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="0.0921 0.05955 0.1056" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0081 0.013"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="0.05105 0.1056 0.09155" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.001 0.0023"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="0.0572 0.0783 0.0911" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0512 0.0024"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="0.05105 0.10595 0.09575" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0007 0.0021"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="0.0544 0.083 0.09635" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0446 0.0021"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="0.0572 0 0.11505" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.2088 0.0219"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="0.0572 -0.081 0.0993" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0474 0.01"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="0.0544 -0.0812 0.0944" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0478 0.0022"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="0.0464 0 0.0918" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.2148 0.0024"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="0.04845 0 0.0916" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.2138 0.0024"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="0.049 0 0.0916" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.2134 0.0024"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="0.0572 0.07665 0.08635" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0531 0.0027"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="0.0572 0.07725 0.0888" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0527 0.0026"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="0.05255 0.0832 0.0957" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0452 0.0022"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="0.0544 -0.0461 0.11165" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.1186 0.0289"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="0.05105 0 0.10785" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.213 0.0223"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="0.04385 0 0.10455" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.2156 0.0307"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="0.06275 0.0979 0.0783" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0016 0.0046"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="0.0544 0.03335 0.1255" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0405 0.0008"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="0.0954 -0.00395 0.10345" rpy="0 0 0"/>
      <geometry><box size="0.0092 0.1193 0.0227"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="0.06315 0.0995 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0024 0.001"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="0.0572 0.07155 0.0964" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0285 0.0042"/></geometry>
    </collision>
    <collision name="fine/part100">
      <origin xyz="0.06305 0.09815 0.08155" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0021 0.0021"/></geometry>
    </collision>
    <collision name="fine/part101">
      <origin xyz="0.06315 0.09835 0.0834" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0025 0.002"/></geometry>
    </collision>
    <collision name="fine/part102">
      <origin xyz="0.0544 -0.083 0.09635" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0446 0.0021"/></geometry>
    </collision>
    <collision name="fine/part103">
      <origin xyz="0.05105 -0.10595 0.09575" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0007 0.0021"/></geometry>
    </collision>
    <collision name="fine/part104">
      <origin xyz="0.05255 0.08145 0.09365" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0485 0.0023"/></geometry>
    </collision>
    <collision name="fine/part105">
      <origin xyz="0.05255 -0.08145 0.09365" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0485 0.0023"/></geometry>
    </collision>
    <collision name="fine/part106">
      <origin xyz="0.05255 0.08485 0.0976" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0421 0.002"/></geometry>
    </collision>
    <collision name="fine/part107">
      <origin xyz="0.0572 -0.0792 0.0933" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0498 0.0022"/></geometry>
    </collision>
    <collision name="fine/part108">
      <origin xyz="0.05105 -0.1056 0.09155" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.001 0.0023"/></geometry>
    </collision>
    <collision name="fine/part109">
      <origin xyz="0.0633 0.09975 0.09325" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0021 0.0059"/></geometry>
    </collision>
    <collision name="fine/part110">
      <origin xyz="0.0544 -0.08005 0.09225" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0497 0.0023"/></geometry>
    </collision>
    <collision name="fine/part111">
      <origin xyz="0.0572 -0.0783 0.0911" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0512 0.0024"/></geometry>
    </collision>
    <collision name="fine/part112">
      <origin xyz="0.05255 -0.0832 0.0957" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0452 0.0022"/></geometry>
    </collision>
    <collision name="fine/part113">
      <origin xyz="0.05255 -0.08485 0.0976" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0421 0.002"/></geometry>
    </collision>
    <collision name="fine/part114">
      <origin xyz="0.0544 0.07905 0.09" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0511 0.0024"/></geometry>
    </collision>
    <collision name="fine/part115">
      <origin xyz="0.05105 -0.1058 0.0937" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0008 0.0022"/></geometry>
    </collision>
    <collision name="fine/part116">
      <origin xyz="0.0572 -0.07725 0.0888" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0527 0.0026"/></geometry>
    </collision>
    <collision name="fine/part117">
      <origin xyz="0.04985 -0.1064 0.0958" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0006 0.0022"/></geometry>
    </collision>
    <collision name="fine/part118">
      <origin xyz="0.0544 0.07225 0.09225" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0341 0.0023"/></geometry>
    </collision>
    <collision name="fine/part119">
      <origin xyz="0.0544 -0.07905 0.09" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0511 0.0024"/></geometry>
    </collision>
    <collision name="fine/part120">
      <origin xyz="0.06315 0.09895 0.0862" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0031 0.0038"/></geometry>
    </collision>
    <collision name="fine/part121">
      <origin xyz="0.06035 0.09895 0.07685" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0037 0.0115"/></geometry>
    </collision>
    <collision name="fine/part122">
      <origin xyz="0.0572 -0.07665 0.08635" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0531 0.0027"/></geometry>
    </collision>
    <collision name="fine/part123">
      <origin xyz="0.04985 -0.10625 0.09375" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0007 0.0023"/></geometry>
    </collision>
    <collision name="fine/part124">
      <origin xyz="0.05255 -0.08055 0.0915" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0499 0.0024"/></geometry>
    </collision>
    <collision name="fine/part125">
      <origin xyz="0.06045 0.09995 0.08445" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0017 0.0039"/></geometry>
    </collision>
    <collision name="fine/part126">
      <origin xyz="0.049 0 0.0938" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.2136 0.0022"/></geometry>
    </collision>
    <collision name="fine/part127">
      <origin xyz="0.04985 -0.1061 0.0916" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0008 0.0024"/></geometry>
    </collision>
    <collision name="fine/part128">
      <origin xyz="0.04985 0.1061 0.0916" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0008 0.0024"/></geometry>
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
      <origin xyz="-0.0612 0.1199 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0934 0.0096"/></geometry>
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
      <origin xyz="-0.00225 0.1056 -0.01945" rpy="0 0 0"/>
      <geometry><box size="0.0771 0.103 0.0391"/></geometry>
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
      <origin xyz="0.00675 0.1 -0.1414" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0416 0.0336"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.01555 0.12375 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.0959 0.1317 0.0125"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.03735 0.05585 -0.1788" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0105 0.0008"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0093 0.10325 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0832 0.0603 0.0242"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03285 0.14805 -0.1033" rpy="0 0 0"/>
      <geometry><box size="0.0463 0.0203 0.043"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0134 0.06745 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0045 0.0396"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.05585 0.1228 -0.24815" rpy="0 0 0"/>
      <geometry><box size="0.0123 0.1022 0.0229"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.0089 0.10025 -0.15005" rpy="0 0 0"/>
      <geometry><box size="0.0216 0.0613 0.0509"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.04335 0.09455 -0.0278" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0359 0.0224"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0.01175 0.06685 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0103 0.0047 0.0189"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.00035 0.12375 -0.2817" rpy="0 0 0"/>
      <geometry><box size="0.0409 0.1317 0.0068"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.011 0.1012 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0768 0.0642 0.0189"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.0018 0.06725 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0041 0.0216"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.01935 0.10085 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0309 0.0553 0.0396"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0703 0.11965 -0.2291" rpy="0 0 0"/>
      <geometry><box size="0.0138 0.0975 0.0094"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.05995 0.12475 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0423 0.0075 0.0396"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.06845 0.09535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0253 0.0517 0.0396"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.0128 0.07145 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0104 0.0039 0.0396"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.00415 0.0648 -0.1309" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0018 0.0126"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.05775 0.12495 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0067 0.0975 0.0255"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.04245 0.05585 -0.18555" rpy="0 0 0"/>
      <geometry><box size="0.0273 0.0105 0.0019"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0094 0.0636 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0492 0.0022 0.0242"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.00845 0.06125 -0.0893" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0007 0.015"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0.00085 0.04365 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.0711 0.0075 0.0242"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.00675 0.06685 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0111 0.0047 0.0215"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.00505 0.07445 -0.13665" rpy="0 0 0"/>
      <geometry><box size="0.0065 0.0097 0.0241"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0631 0.09475 -0.1298" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0133 0.0076"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="0.00155 0.12375 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0447 0.1317 0.0097"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0494 0.11975 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0574 0.1397 0.0097"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0.00415 0.06305 -0.0695" rpy="0 0 0"/>
      <geometry><box size="0.0145 0.0033 0.013"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.00375 0.061 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.001 0.0189"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0.0001 0.04365 -0.02945" rpy="0 0 0"/>
      <geometry><box size="0.0504 0.0075 0.0111"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.06775 0.12535 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0083 0.0943 0.0255"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0099 0.0613 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0432 0.0028 0.0242"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.01095 0.0647 -0.156" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.002 0.012"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.02115 0.06415 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0477 0.0023 0.0216"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.05 0.1173 -0.131" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.1018 0.0128"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0221 0.07465 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0696 0.0051 0.0216"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.05185 0.0949 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0356 0.0189"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.00335 0.0676 -0.13575" rpy="0 0 0"/>
      <geometry><box size="0.0105 0.0042 0.0223"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0533 0.1147 -0.12785" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.09 0.0065"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0395 0.06535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0458 0.0087 0.0396"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0092 0.0689 -0.051" rpy="0 0 0"/>
      <geometry><box size="0.0688 0.0088 0.0242"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0392 0.1531 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.0514 0.0255"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="0.0008 0.0507 -0.01745" rpy="0 0 0"/>
      <geometry><box size="0.071 0.007 0.0351"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.01785 0.105 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0815 0.0558 0.0215"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.0175 0.07315 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0712 0.0081 0.0215"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0551 0.07135 -0.13455" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0017 0.0105"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0098 0.0676 -0.16115" rpy="0 0 0"/>
      <geometry><box size="0.013 0.0042 0.0287"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.02215 0.0707 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0635 0.0032 0.0216"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0032 0.06255 -0.10795" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0011 0.0095"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.0425 0.0555 -0.1919" rpy="0 0 0"/>
      <geometry><box size="0.034 0.0112 0.0032"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0161 0.064 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0072 0.0034 0.0255"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.00585 0.06135 -0.08785" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.0005 0.0121"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0487 0.1552 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0628 0.0096"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.03065 0.0555 -0.1837" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0112 0.0022"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.042 0.06685 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0094 0.0047 0.0215"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.0462 0.1487 -0.14105" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.049 0.0043"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="0.0025 0.0631 -0.08585" rpy="0 0 0"/>
      <geometry><box size="0.002 0.002 0.0081"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.0127 0.06345 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.014 0.0045 0.0255"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="-0.04615 0.06725 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0089 0.0041 0.0216"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.03845 0.06685 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0093 0.0047 0.0189"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.02245 0.0788 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0733 0.0036 0.0216"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.05115 0.15 -0.1437" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0576 0.0128"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.0321 0.0555 -0.183" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0112 0.0036"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.0206 0.12275 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.002 0.1213 0.0255"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="-0.01415 0.0607 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0008 0.0215"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.0533 0.1181 -0.1352" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0984 0.0084"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.00565 0.06245 -0.1127" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0013 0.019"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.0424 0.0555 -0.2041" rpy="0 0 0"/>
      <geometry><box size="0.04 0.0112 0.0216"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.046 0.15325 -0.15165" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0563 0.0033"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.0261 0.0613 -0.0773" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0004 0.0092"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="0.00295 0.0638 -0.0949" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0018 0.0102"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="-0.0424 0.05825 -0.1884" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0057 0.004"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.03035 0.06305 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0033 0.0189"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="-0.03625 0.0555 -0.17995" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0112 0.0019"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.05885 0.075 -0.14375" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0026 0.0127"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="-0.0341 0.06305 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0138 0.0033 0.0215"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.0332 0.06175 -0.167" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0003 0.0032"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.0076 0.06235 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0015 0.0216"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="0.00025 0.0637 -0.10155" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.002 0.0035"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.0333 0.05585 -0.18125" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0105 0.0011"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.04235 0.05415 -0.1884" rpy="0 0 0"/>
      <geometry><box size="0.0301 0.0029 0.004"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="-0.04395 0.1173 -0.13845" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.1086 0.0055"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="-0.04365 0.1582 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.062 0.0255"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.04395 0.1152 -0.13025" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.1038 0.0113"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="-0.02955 0.0614 -0.09705" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0004 0.0125"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="-0.0542 0.0555 -0.18375" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0112 0.0021"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="-0.0316 0.05035 -0.18555" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.0009 0.0019"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="-0.03565 0.1202 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.1172 0.0255"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="-0.01645 0.0607 -0.07245" rpy="0 0 0"/>
      <geometry><box size="0.0177 0.0016 0.0189"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="0.00175 0.06305 -0.0789" rpy="0 0 0"/>
      <geometry><box size="0.0129 0.0033 0.006"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="-0.039 0.15835 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0082 0.0617 0.0255"/></geometry>
    </collision>
    <collision name="fine/part100">
      <origin xyz="0.00505 0.06385 -0.08585" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0017 0.0081"/></geometry>
    </collision>
    <collision name="fine/part101">
      <origin xyz="-0.046 0.1539 -0.15395" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0572 0.0015"/></geometry>
    </collision>
    <collision name="fine/part102">
      <origin xyz="-0.03785 0.06215 -0.12625" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0005 0.0033"/></geometry>
    </collision>
    <collision name="fine/part103">
      <origin xyz="-0.04505 0.05035 -0.18555" rpy="0 0 0"/>
      <geometry><box size="0.0221 0.0009 0.0019"/></geometry>
    </collision>
    <collision name="fine/part104">
      <origin xyz="-0.02665 0.1199 -0.14685" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.1178 0.0065"/></geometry>
    </collision>
    <collision name="fine/part105">
      <origin xyz="-0.03755 0.06235 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0089 0.0015 0.0216"/></geometry>
    </collision>
    <collision name="fine/part106">
      <origin xyz="-0.01035 0.0619 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0014 0.0216"/></geometry>
    </collision>
    <collision name="fine/part107">
      <origin xyz="-0.0506 0.0555 -0.1803" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0112 0.0012"/></geometry>
    </collision>
    <collision name="fine/part108">
      <origin xyz="-0.0426 0.1528 -0.1413" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.052 0.0176"/></geometry>
    </collision>
    <collision name="fine/part109">
      <origin xyz="-0.02815 0.0613 -0.09325" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0006 0.0201"/></geometry>
    </collision>
    <collision name="fine/part110">
      <origin xyz="-0.0426 0.11355 -0.12865" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.1019 0.0081"/></geometry>
    </collision>
    <collision name="fine/part111">
      <origin xyz="-0.05625 0.0746 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0034 0.0255"/></geometry>
    </collision>
    <collision name="fine/part112">
      <origin xyz="-0.0462 0.14955 -0.14395" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0501 0.0019"/></geometry>
    </collision>
    <collision name="fine/part113">
      <origin xyz="-0.05115 0.0682 -0.14175" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.002 0.0089"/></geometry>
    </collision>
    <collision name="fine/part114">
      <origin xyz="-0.056 0.07255 -0.138" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0009 0.0242"/></geometry>
    </collision>
    <collision name="fine/part115">
      <origin xyz="-0.0333 0.05035 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0009 0.0041"/></geometry>
    </collision>
    <collision name="fine/part116">
      <origin xyz="-0.0528 0.0555 -0.183" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0112 0.0036"/></geometry>
    </collision>
    <collision name="fine/part117">
      <origin xyz="-0.0577 0.1223 -0.15155" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.1024 0.0031"/></geometry>
    </collision>
    <collision name="fine/part118">
      <origin xyz="-0.0536 0.05135 -0.1884" rpy="0 0 0"/>
      <geometry><box size="0.0076 0.0029 0.004"/></geometry>
    </collision>
    <collision name="fine/part119">
      <origin xyz="-0.05525 0.1505 -0.154" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.064 0.008"/></geometry>
    </collision>
    <collision name="fine/part120">
      <origin xyz="-0.022 0.1231 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.001 0.1222 0.0255"/></geometry>
    </collision>
    <collision name="fine/part121">
      <origin xyz="-0.04885 0.0555 -0.1799" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0112 0.002"/></geometry>
    </collision>
    <collision name="fine/part122">
      <origin xyz="-0.05545 0.0711 -0.14235" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0022 0.0053"/></geometry>
    </collision>
    <collision name="fine/part123">
      <origin xyz="-0.03995 0.05585 -0.1781" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0105 0.0006"/></geometry>
    </collision>
    <collision name="fine/part124">
      <origin xyz="-0.04125 0.06275 -0.12625" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0005 0.0033"/></geometry>
    </collision>
    <collision name="fine/part125">
      <origin xyz="-0.05175 0.12685 -0.1675" rpy="0 0 0"/>
      <geometry><box size="0.0045 0.1251 0.016"/></geometry>
    </collision>
    <collision name="fine/part126">
      <origin xyz="-0.02375 0.1211 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.1188 0.0096"/></geometry>
    </collision>
    <collision name="fine/part127">
      <origin xyz="-0.0249 0.1142 -0.1306" rpy="0 0 0"/>
      <geometry><box size="0.0106 0.1074 0.012"/></geometry>
    </collision>
    <collision name="fine/part128">
      <origin xyz="-0.0327 0.11745 -0.1342" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.1125 0.0192"/></geometry>
    </collision>
    <collision name="fine/part129">
      <origin xyz="-0.02245 0.10965 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0797 0.0457 0.0216"/></geometry>
    </collision>
    <collision name="fine/part130">
      <origin xyz="-0.0304 0.062 -0.17045" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0008 0.0101"/></geometry>
    </collision>
    <collision name="fine/part131">
      <origin xyz="-0.0271 0.06125 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0007 0.0215"/></geometry>
    </collision>
    <collision name="fine/part132">
      <origin xyz="-0.0426 0.06305 -0.1386" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0011 0.0122"/></geometry>
    </collision>
    <collision name="fine/part133">
      <origin xyz="-0.0308 0.0615 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.001 0.0216"/></geometry>
    </collision>
    <collision name="fine/part134">
      <origin xyz="-0.0477 0.05585 -0.1789" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0105 0.0008"/></geometry>
    </collision>
    <collision name="fine/part135">
      <origin xyz="-0.0462 0.1517 -0.14745" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0542 0.0053"/></geometry>
    </collision>
    <collision name="fine/part136">
      <origin xyz="-0.00285 0.06235 -0.0908" rpy="0 0 0"/>
      <geometry><box size="0.0083 0.0019 0.002"/></geometry>
    </collision>
    <collision name="fine/part137">
      <origin xyz="-0.04125 0.0625 -0.1462" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0002 0.0036"/></geometry>
    </collision>
    <collision name="fine/part138">
      <origin xyz="-0.02555 0.12535 -0.1675" rpy="0 0 0"/>
      <geometry><box size="0.0065 0.1273 0.016"/></geometry>
    </collision>
    <collision name="fine/part139">
      <origin xyz="-0.0116 0.0609 -0.0892" rpy="0 0 0"/>
      <geometry><box size="0.0044 0.001 0.0148"/></geometry>
    </collision>
    <collision name="fine/part140">
      <origin xyz="-0.0348 0.15915 -0.164" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0593 0.009"/></geometry>
    </collision>
    <collision name="fine/part141">
      <origin xyz="-0.0643 0.11545 -0.1418" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0703 0.0166"/></geometry>
    </collision>
    <collision name="fine/part142">
      <origin xyz="-0.0305 0.1174 -0.1342" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.1126 0.0192"/></geometry>
    </collision>
    <collision name="fine/part143">
      <origin xyz="-0.0116 0.0612 -0.0999" rpy="0 0 0"/>
      <geometry><box size="0.0044 0.0008 0.0068"/></geometry>
    </collision>
    <collision name="fine/part144">
      <origin xyz="0.0003 0.06325 -0.09585" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0021 0.0083"/></geometry>
    </collision>
    <collision name="fine/part145">
      <origin xyz="-0.04125 0.06255 -0.1362" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0003 0.0168"/></geometry>
    </collision>
    <collision name="fine/part146">
      <origin xyz="-0.0389 0.05035 -0.1796" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0009 0.0026"/></geometry>
    </collision>
    <collision name="fine/part147">
      <origin xyz="-0.051 0.05035 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0009 0.0041"/></geometry>
    </collision>
    <collision name="fine/part148">
      <origin xyz="-0.0348 0.0619 -0.1619" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0048"/></geometry>
    </collision>
    <collision name="fine/part149">
      <origin xyz="-0.0295 0.0618 -0.16255" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0006 0.0061"/></geometry>
    </collision>
    <collision name="fine/part150">
      <origin xyz="-0.0399 0.06245 -0.1342" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0005 0.0192"/></geometry>
    </collision>
    <collision name="fine/part151">
      <origin xyz="-0.0137 0.0615 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0014 0.0216"/></geometry>
    </collision>
    <collision name="fine/part152">
      <origin xyz="-0.02625 0.06115 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0007 0.0215"/></geometry>
    </collision>
    <collision name="fine/part153">
      <origin xyz="-0.0377 0.05035 -0.17965" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0009 0.0025"/></geometry>
    </collision>
    <collision name="fine/part154">
      <origin xyz="-0.0517 0.05585 -0.18105" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0105 0.0007"/></geometry>
    </collision>
    <collision name="fine/part155">
      <origin xyz="-0.0531 0.15305 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0645 0.0096"/></geometry>
    </collision>
    <collision name="fine/part156">
      <origin xyz="-0.0487 0.1264 -0.1675" rpy="0 0 0"/>
      <geometry><box size="0.002 0.126 0.016"/></geometry>
    </collision>
    <collision name="fine/part157">
      <origin xyz="-0.0531 0.0687 -0.15185" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0014 0.0037"/></geometry>
    </collision>
    <collision name="fine/part158">
      <origin xyz="-0.01645 0.0612 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0012 0.0216"/></geometry>
    </collision>
    <collision name="fine/part159">
      <origin xyz="-0.0227 0.0822 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0034 0.0216"/></geometry>
    </collision>
    <collision name="fine/part160">
      <origin xyz="-0.015 0.06065 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0009 0.0215"/></geometry>
    </collision>
    <collision name="fine/part161">
      <origin xyz="-0.0017 0.0626 -0.09585" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0083"/></geometry>
    </collision>
    <collision name="fine/part162">
      <origin xyz="-0.0399 0.06235 -0.14685" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0003 0.0065"/></geometry>
    </collision>
    <collision name="fine/part163">
      <origin xyz="-0.04395 0.0633 -0.1431" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.001 0.004"/></geometry>
    </collision>
    <collision name="fine/part164">
      <origin xyz="-0.0462 0.06465 -0.14535" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0025 0.0011"/></geometry>
    </collision>
    <collision name="fine/part165">
      <origin xyz="-0.0487 0.06595 -0.1519" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0015 0.0038"/></geometry>
    </collision>
    <collision name="fine/part166">
      <origin xyz="-0.038 0.0621 -0.17225" rpy="0 0 0"/>
      <geometry><box size="0.0062 0.0008 0.0065"/></geometry>
    </collision>
    <collision name="fine/part167">
      <origin xyz="-0.0509 0.0675 -0.1511" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.002 0.0022"/></geometry>
    </collision>
    <collision name="fine/part168">
      <origin xyz="-0.03865 0.05585 -0.1784" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0105 0.0008"/></geometry>
    </collision>
    <collision name="fine/part169">
      <origin xyz="-0.03165 0.1589 -0.16255" rpy="0 0 0"/>
      <geometry><box size="0.0061 0.0596 0.0061"/></geometry>
    </collision>
    <collision name="fine/part170">
      <origin xyz="-0.0509 0.1543 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0646 0.0096"/></geometry>
    </collision>
    <collision name="fine/part171">
      <origin xyz="-0.039 0.0623 -0.15305" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0061"/></geometry>
    </collision>
    <collision name="fine/part172">
      <origin xyz="-0.0462 0.06455 -0.14675" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0025 0.0019"/></geometry>
    </collision>
    <collision name="fine/part173">
      <origin xyz="-0.02475 0.06085 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0009 0.0215"/></geometry>
    </collision>
    <collision name="fine/part174">
      <origin xyz="-0.04925 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part175">
      <origin xyz="-0.046 0.1232 -0.15525" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.1208 0.0015"/></geometry>
    </collision>
    <collision name="fine/part176">
      <origin xyz="-0.00585 0.0619 -0.09585" rpy="0 0 0"/>
      <geometry><box size="0.0063 0.001 0.0083"/></geometry>
    </collision>
    <collision name="fine/part177">
      <origin xyz="-0.0281 0.06105 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0005 0.0216"/></geometry>
    </collision>
    <collision name="fine/part178">
      <origin xyz="-0.0468 0.05035 -0.1796" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0009 0.0026"/></geometry>
    </collision>
    <collision name="fine/part179">
      <origin xyz="-0.05525 0.07025 -0.15215" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0023 0.0013"/></geometry>
    </collision>
    <collision name="fine/part180">
      <origin xyz="-0.03145 0.1588 -0.17045" rpy="0 0 0"/>
      <geometry><box size="0.0057 0.0606 0.0101"/></geometry>
    </collision>
    <collision name="fine/part181">
      <origin xyz="-0.05525 0.07045 -0.1508" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0025 0.0016"/></geometry>
    </collision>
    <collision name="fine/part182">
      <origin xyz="-0.0477 0.05035 -0.1797" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0009 0.0024"/></geometry>
    </collision>
    <collision name="fine/part183">
      <origin xyz="-0.04365 0.0629 -0.15205" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0006 0.0041"/></geometry>
    </collision>
    <collision name="fine/part184">
      <origin xyz="-0.04395 0.1528 -0.1456" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.052 0.009"/></geometry>
    </collision>
    <collision name="fine/part185">
      <origin xyz="-0.0293 0.12315 -0.1539" rpy="0 0 0"/>
      <geometry><box size="0.0084 0.1239 0.0078"/></geometry>
    </collision>
    <collision name="fine/part186">
      <origin xyz="-0.0491 0.0669 -0.14175" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0024 0.0089"/></geometry>
    </collision>
    <collision name="fine/part187">
      <origin xyz="-0.0363 0.06205 -0.1633" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0003 0.0028"/></geometry>
    </collision>
    <collision name="fine/part188">
      <origin xyz="-0.0531 0.06835 -0.15715" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0015 0.0049"/></geometry>
    </collision>
    <collision name="fine/part189">
      <origin xyz="-0.0462 0.06445 -0.14885" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0025 0.0025"/></geometry>
    </collision>
    <collision name="fine/part190">
      <origin xyz="-0.0468 0.05585 -0.17855" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0105 0.0007"/></geometry>
    </collision>
    <collision name="fine/part191">
      <origin xyz="-0.0027 0.06265 -0.10155" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0013 0.0035"/></geometry>
    </collision>
    <collision name="fine/part192">
      <origin xyz="-0.0487 0.06565 -0.15775" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0015 0.0037"/></geometry>
    </collision>
    <collision name="fine/part193">
      <origin xyz="-0.02315 0.06065 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0007 0.0215"/></geometry>
    </collision>
    <collision name="fine/part194">
      <origin xyz="-0.0483 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part195">
      <origin xyz="-0.0226 0.0608 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0014 0.0216"/></geometry>
    </collision>
    <collision name="fine/part196">
      <origin xyz="-0.04205 0.06255 -0.15935" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0003 0.0069"/></geometry>
    </collision>
    <collision name="fine/part197">
      <origin xyz="-0.04205 0.06245 -0.17465" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0005 0.0017"/></geometry>
    </collision>
    <collision name="fine/part198">
      <origin xyz="-0.03425 0.1241 -0.1548" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.125 0.0096"/></geometry>
    </collision>
    <collision name="fine/part199">
      <origin xyz="-0.019 0.06045 -0.09055" rpy="0 0 0"/>
      <geometry><box size="0.0072 0.0009 0.0175"/></geometry>
    </collision>
    <collision name="fine/part200">
      <origin xyz="-0.0363 0.06205 -0.1546" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0005 0.0092"/></geometry>
    </collision>
    <collision name="fine/part201">
      <origin xyz="-0.046 0.0642 -0.15165" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0033"/></geometry>
    </collision>
    <collision name="fine/part202">
      <origin xyz="-0.0491 0.15065 -0.1437" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0563 0.0128"/></geometry>
    </collision>
    <collision name="fine/part203">
      <origin xyz="-0.0491 0.0664 -0.14805" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0018 0.0041"/></geometry>
    </collision>
    <collision name="fine/part204">
      <origin xyz="-0.05525 0.06995 -0.15535" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0025 0.0053"/></geometry>
    </collision>
    <collision name="fine/part205">
      <origin xyz="-0.0358 0.05135 -0.1884" rpy="0 0 0"/>
      <geometry><box size="0.017 0.0029 0.004"/></geometry>
    </collision>
    <collision name="fine/part206">
      <origin xyz="-0.0452 0.05585 -0.1781" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0105 0.0006"/></geometry>
    </collision>
    <collision name="fine/part207">
      <origin xyz="-0.0509 0.06735 -0.1532" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0019 0.0022"/></geometry>
    </collision>
    <collision name="fine/part208">
      <origin xyz="-0.0487 0.0658 -0.1549" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0014 0.0024"/></geometry>
    </collision>
    <collision name="fine/part209">
      <origin xyz="-0.03785 0.06215 -0.1341" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0005 0.0126"/></geometry>
    </collision>
    <collision name="fine/part210">
      <origin xyz="-0.0474 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part211">
      <origin xyz="-0.0346 0.05725 -0.1801" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0077 0.0016"/></geometry>
    </collision>
    <collision name="fine/part212">
      <origin xyz="-0.0462 0.11395 -0.12825" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0995 0.0073"/></geometry>
    </collision>
    <collision name="fine/part213">
      <origin xyz="-0.03475 0.0517 -0.18005" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0036 0.0017"/></geometry>
    </collision>
    <collision name="fine/part214">
      <origin xyz="-0.03785 0.06215 -0.1452" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0005 0.0098"/></geometry>
    </collision>
    <collision name="fine/part215">
      <origin xyz="-0.019 0.0605 -0.10125" rpy="0 0 0"/>
      <geometry><box size="0.0072 0.0008 0.0041"/></geometry>
    </collision>
    <collision name="fine/part216">
      <origin xyz="-0.046 0.1574 -0.16565" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0638 0.0197"/></geometry>
    </collision>
    <collision name="fine/part217">
      <origin xyz="-0.0339 0.06185 -0.16105" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0003 0.0031"/></geometry>
    </collision>
    <collision name="fine/part218">
      <origin xyz="-0.04245 0.05585 -0.17795" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0105 0.0005"/></geometry>
    </collision>
    <collision name="fine/part219">
      <origin xyz="-0.04655 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part220">
      <origin xyz="-0.0363 0.06205 -0.1608" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0003 0.0024"/></geometry>
    </collision>
    <collision name="fine/part221">
      <origin xyz="-0.05555 0.07105 -0.14585" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0023 0.0021"/></geometry>
    </collision>
    <collision name="fine/part222">
      <origin xyz="-0.02265 0.0853 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0765 0.0032 0.0216"/></geometry>
    </collision>
    <collision name="fine/part223">
      <origin xyz="-0.04065 0.06245 -0.1542" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0003 0.0084"/></geometry>
    </collision>
    <collision name="fine/part224">
      <origin xyz="-0.0363 0.062 -0.16655" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0041"/></geometry>
    </collision>
    <collision name="fine/part225">
      <origin xyz="-0.0462 0.0651 -0.13935" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0009"/></geometry>
    </collision>
    <collision name="fine/part226">
      <origin xyz="-0.03635 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part227">
      <origin xyz="-0.0088 0.06145 -0.09925" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0003 0.0051"/></geometry>
    </collision>
    <collision name="fine/part228">
      <origin xyz="-0.0612 0.1218 -0.1675" rpy="0 0 0"/>
      <geometry><box size="0.005 0.1016 0.016"/></geometry>
    </collision>
    <collision name="fine/part229">
      <origin xyz="-0.04575 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part230">
      <origin xyz="-0.045 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part231">
      <origin xyz="-0.0462 0.065 -0.14145" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0028 0.0035"/></geometry>
    </collision>
    <collision name="fine/part232">
      <origin xyz="-0.05115 0.06775 -0.14805" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0015 0.0041"/></geometry>
    </collision>
    <collision name="fine/part233">
      <origin xyz="-0.05785 0.12645 -0.1667" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.1141 0.0176"/></geometry>
    </collision>
    <collision name="fine/part234">
      <origin xyz="-0.0443 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part235">
      <origin xyz="-0.0509 0.0672 -0.15505" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0018 0.0019"/></geometry>
    </collision>
    <collision name="fine/part236">
      <origin xyz="-0.0348 0.1254 -0.17195" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.1274 0.0071"/></geometry>
    </collision>
    <collision name="fine/part237">
      <origin xyz="-0.046 0.06405 -0.15395" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0025 0.0015"/></geometry>
    </collision>
    <collision name="fine/part238">
      <origin xyz="-0.00245 0.0623 -0.08585" rpy="0 0 0"/>
      <geometry><box size="0.0081 0.0018 0.0081"/></geometry>
    </collision>
    <collision name="fine/part239">
      <origin xyz="-0.0462 0.11675 -0.1354" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.1059 0.0072"/></geometry>
    </collision>
    <collision name="fine/part240">
      <origin xyz="-0.04365 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part241">
      <origin xyz="-0.04395 0.0631 -0.14755" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.001 0.0051"/></geometry>
    </collision>
    <collision name="fine/part242">
      <origin xyz="-0.04125 0.0625 -0.149" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0002 0.0022"/></geometry>
    </collision>
    <collision name="fine/part243">
      <origin xyz="-0.0462 0.0648 -0.14395" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0026 0.0019"/></geometry>
    </collision>
    <collision name="fine/part244">
      <origin xyz="-0.0341 0.1202 -0.14685" rpy="0 0 0"/>
      <geometry><box size="0.001 0.1172 0.0065"/></geometry>
    </collision>
    <collision name="fine/part245">
      <origin xyz="-0.047 0.05 -0.1884" rpy="0 0 0"/>
      <geometry><box size="0.0058 0.0002 0.004"/></geometry>
    </collision>
    <collision name="fine/part246">
      <origin xyz="-0.03445 0.1254 -0.17045" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.1274 0.0101"/></geometry>
    </collision>
    <collision name="fine/part247">
      <origin xyz="-0.04305 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part248">
      <origin xyz="-0.0533 0.1483 -0.1447" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0574 0.0108"/></geometry>
    </collision>
    <collision name="fine/part249">
      <origin xyz="-0.0249 0.11725 -0.14015" rpy="0 0 0"/>
      <geometry><box size="0.0106 0.1129 0.0073"/></geometry>
    </collision>
    <collision name="fine/part250">
      <origin xyz="-0.0426 0.0627 -0.1458" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0004 0.0026"/></geometry>
    </collision>
    <collision name="fine/part251">
      <origin xyz="-0.0577 0.1466 -0.1549" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0616 0.0038"/></geometry>
    </collision>
    <collision name="fine/part252">
      <origin xyz="-0.0533 0.0694 -0.1447" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0024 0.0108"/></geometry>
    </collision>
    <collision name="fine/part253">
      <origin xyz="-0.0348 0.0619 -0.16815" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0007"/></geometry>
    </collision>
    <collision name="fine/part254">
      <origin xyz="-0.03175 0.06165 -0.16255" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0005 0.0061"/></geometry>
    </collision>
    <collision name="fine/part255">
      <origin xyz="-0.04245 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part256">
      <origin xyz="-0.0426 0.06265 -0.1485" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0003 0.0032"/></geometry>
    </collision>
    <collision name="fine/part257">
      <origin xyz="-0.0293 0.124 -0.15865" rpy="0 0 0"/>
      <geometry><box size="0.0084 0.1252 0.0019"/></geometry>
    </collision>
    <collision name="fine/part258">
      <origin xyz="-0.04205 0.0626 -0.15305" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0004 0.0061"/></geometry>
    </collision>
    <collision name="fine/part259">
      <origin xyz="-0.0554 0.1273 -0.16015" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1178 0.0045"/></geometry>
    </collision>
    <collision name="fine/part260">
      <origin xyz="-0.0531 0.0686 -0.1542" rpy="0 0 0"/>
      <geometry><box size="0.0018 0.0012 0.0014"/></geometry>
    </collision>
    <collision name="fine/part261">
      <origin xyz="-0.0348 0.0619 -0.1661" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0038"/></geometry>
    </collision>
    <collision name="fine/part262">
      <origin xyz="-0.04195 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part263">
      <origin xyz="-0.0414 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part264">
      <origin xyz="-0.0363 0.06205 -0.1594" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0003 0.0008"/></geometry>
    </collision>
    <collision name="fine/part265">
      <origin xyz="-0.00685 0.06185 -0.10155" rpy="0 0 0"/>
      <geometry><box size="0.0063 0.0009 0.0035"/></geometry>
    </collision>
    <collision name="fine/part266">
      <origin xyz="-0.0509 0.067 -0.1577" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.002 0.0038"/></geometry>
    </collision>
    <collision name="fine/part267">
      <origin xyz="-0.0363 0.062 -0.16875" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0007"/></geometry>
    </collision>
    <collision name="fine/part268">
      <origin xyz="-0.04365 0.0627 -0.1667" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0002 0.0176"/></geometry>
    </collision>
    <collision name="fine/part269">
      <origin xyz="-0.0577 0.12475 -0.15735" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.1087 0.0013"/></geometry>
    </collision>
    <collision name="fine/part270">
      <origin xyz="-0.0339 0.06185 -0.16405" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0003 0.0031"/></geometry>
    </collision>
    <collision name="fine/part271">
      <origin xyz="-0.041 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part272">
      <origin xyz="-0.0577 0.0725 -0.1549" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.004 0.0038"/></geometry>
    </collision>
    <collision name="fine/part273">
      <origin xyz="-0.05575 0.07095 -0.14845" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0025 0.0033"/></geometry>
    </collision>
    <collision name="fine/part274">
      <origin xyz="-0.0405 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part275">
      <origin xyz="-0.046 0.06395 -0.15775" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0025 0.0039"/></geometry>
    </collision>
    <collision name="fine/part276">
      <origin xyz="-0.04155 0.05035 -0.1793" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0009 0.0032"/></geometry>
    </collision>
    <collision name="fine/part277">
      <origin xyz="-0.0401 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part278">
      <origin xyz="-0.04365 0.0628 -0.15595" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0004 0.0041"/></geometry>
    </collision>
    <collision name="fine/part279">
      <origin xyz="-0.04065 0.0624 -0.1637" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0108"/></geometry>
    </collision>
    <collision name="fine/part280">
      <origin xyz="-0.0397 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part281">
      <origin xyz="-0.039 0.0623 -0.15885" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0059"/></geometry>
    </collision>
    <collision name="fine/part282">
      <origin xyz="-0.039 0.0623 -0.16535" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0075"/></geometry>
    </collision>
    <collision name="fine/part283">
      <origin xyz="-0.046 0.0634 -0.17235" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0014 0.0063"/></geometry>
    </collision>
    <collision name="fine/part284">
      <origin xyz="-0.0554 0.12695 -0.1689" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.1189 0.0132"/></geometry>
    </collision>
    <collision name="fine/part285">
      <origin xyz="-0.03935 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part286">
      <origin xyz="-0.046 0.06375 -0.16595" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0021 0.0069"/></geometry>
    </collision>
    <collision name="fine/part287">
      <origin xyz="-0.039 0.05 -0.18275" rpy="0 0 0"/>
      <geometry><box size="0.0004 0.0002 0.0041"/></geometry>
    </collision>
    <collision name="fine/part288">
      <origin xyz="-0.046 0.06385 -0.16115" rpy="0 0 0"/>
      <geometry><box size="0.0036 0.0023 0.0031"/></geometry>
    </collision>
    <collision name="fine/part289">
      <origin xyz="-0.04205 0.06255 -0.16825" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0003 0.0113"/></geometry>
    </collision>
    <collision name="fine/part290">
      <origin xyz="-0.0458 0.05035 -0.17955" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0009 0.0027"/></geometry>
    </collision>
    <collision name="fine/part291">
      <origin xyz="-0.04495 0.05035 -0.1795" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0009 0.0028"/></geometry>
    </collision>
    <collision name="fine/part292">
      <origin xyz="-0.0332 0.06185 -0.1748" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0003 0.0014"/></geometry>
    </collision>
    <collision name="fine/part293">
      <origin xyz="-0.04445 0.05035 -0.17945" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0009 0.0029"/></geometry>
    </collision>
    <collision name="fine/part294">
      <origin xyz="-0.0441 0.05035 -0.17945" rpy="0 0 0"/>
      <geometry><box size="0.0004 0.0009 0.0029"/></geometry>
    </collision>
    <collision name="fine/part295">
      <origin xyz="-0.0332 0.06175 -0.17255" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0003 0.0033"/></geometry>
    </collision>
    <collision name="fine/part296">
      <origin xyz="-0.0332 0.06175 -0.16975" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0003 0.0025"/></geometry>
    </collision>
    <collision name="fine/part297">
      <origin xyz="-0.06175 0.11605 -0.1413" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0759 0.0176"/></geometry>
    </collision>
    <collision name="fine/part298">
      <origin xyz="-0.06175 0.09505 -0.12865" rpy="0 0 0"/>
      <geometry><box size="0.0017 0.0267 0.0081"/></geometry>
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
      <origin xyz="-0.03 0.0581 -0.0518" rpy="0 0 0"/>
      <geometry><box size="0.0694 0.0028 0.0102"/></geometry>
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
      <origin xyz="-0.0062 -0.0385 -0.0007" rpy="0 0 0"/>
      <geometry><box size="0.0824 0.0052 0.0182"/></geometry>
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
      <origin xyz="-0.0635 0.0244 -0.0752" rpy="0 0 0"/>
      <geometry><box size="0.0098 0.0022 0.0346"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="0.00585 0.0581 -0.07875" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0028 0.0439"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.00015 -0.039 0.02225" rpy="0 0 0"/>
      <geometry><box size="0.0577 0.0042 0.0053"/></geometry>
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
      <origin xyz="-0.06705 0.0589 -0.12085" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.002 0.0405"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.03 0.0656 -0.06695" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0046 0.0547"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="0.00635 0.0096 -0.10515" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0004 0.0945"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.061 0.02875 -0.0722" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0023 0.0286"/></geometry>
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
      <origin xyz="-0.0609 0.0331 -0.0693" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0024 0.0228"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.03 0.05485 -0.0506" rpy="0 0 0"/>
      <geometry><box size="0.0696 0.0039 0.0034"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.03 0.0543 -0.0537" rpy="0 0 0"/>
      <geometry><box size="0.0698 0.005 0.0032"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.03 -0.02815 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0332 0.0019 0.0807"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.03015 0.008 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0685 0.003 0.0005"/></geometry>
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
      <origin xyz="0.00515 0.05175 -0.12845" rpy="0 0 0"/>
      <geometry><box size="0.0045 0.0033 0.0335"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="0.0076 0.04235 -0.1173" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0031 0.0522"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.0062 0.0153 -0.1047" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0022 0.0936"/></geometry>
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
      <origin xyz="0.00625 0.0227 -0.104" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0014 0.0922"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0.00615 0.02655 -0.1037" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0023 0.0916"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.03 0.03895 -0.06915" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0039 0.0225"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="0.00785 0.03565 -0.09655" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0069"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.03015 0.01765 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0679 0.0027 0.0005"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.03 0.04535 -0.07845" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0091"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="0.00645 0.0117 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.002 0.0942"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.03 0.04535 -0.08495" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0041"/></geometry>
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
      <origin xyz="0.0073 0.05175 -0.1062" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0112"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.03 0.03895 -0.08455" rpy="0 0 0"/>
      <geometry><box size="0.0758 0.0039 0.0085"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0287 -0.0257 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0032 0.0807"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0.0074 0.04855 -0.1111" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0035 0.0612"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.03015 0.0153 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0681 0.0022 0.0005"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="0.0062 0.0244 -0.1039" rpy="0 0 0"/>
      <geometry><box size="0.0044 0.0022 0.092"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.03 0.051 -0.05455" rpy="0 0 0"/>
      <geometry><box size="0.0698 0.0018 0.0031"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.03005 0.04235 -0.07915" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0091"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="0.00775 0.03895 -0.0924" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0074"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.0248 0.0331 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.058 0.0024 0.0005"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="0.0061 0.0331 -0.10315" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0024 0.0905"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0248 0.0331 -0.14815" rpy="0 0 0"/>
      <geometry><box size="0.058 0.0024 0.0005"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.03005 0.04235 -0.08565" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0041"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0.00605 0.051 -0.07835" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0018 0.0447"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="0.00775 0.03895 -0.0977" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0034"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.06635 0.0153 -0.1047" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.0022 0.0936"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.0651 0.04855 -0.1131" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0035 0.0652"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="0.00785 0.03565 -0.12405" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0423"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="0.0075 0.04535 -0.11475" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0557"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="0.0062 0.02875 -0.10355" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0023 0.0913"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.0273 0.0227 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.063 0.0014 0.0005"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.03015 0.01765 -0.15085" rpy="0 0 0"/>
      <geometry><box size="0.0679 0.0027 0.0005"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.06785 0.03565 -0.09655" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0069"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.0125 0.0609 -0.10465" rpy="0 0 0"/>
      <geometry><box size="0.0392 0.0024 0.0081"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="0.0061 0.03085 -0.10335" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0023 0.0909"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.0609 0.03085 -0.07215" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0023 0.0285"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="0.00775 0.03895 -0.12185" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0453"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="0.0063 0.01025 -0.1051" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0011 0.0944"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.0273 0.0227 -0.14995" rpy="0 0 0"/>
      <geometry><box size="0.063 0.0014 0.0003"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.03 0.04535 -0.14435" rpy="0 0 0"/>
      <geometry><box size="0.0752 0.0033 0.0039"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="-0.06555 0.03565 -0.12545" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0029 0.0451"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="-0.03005 0.04235 -0.08945" rpy="0 0 0"/>
      <geometry><box size="0.0755 0.0031 0.0039"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.06605 0.051 -0.07835" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0018 0.0447"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="0.00785 0.03565 -0.10145" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0031"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.0284 -0.0305 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0228 0.0032 0.0807"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="-0.03 0.0608 -0.04975" rpy="0 0 0"/>
      <geometry><box size="0.0692 0.0028 0.0107"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.03015 0.0153 -0.15125" rpy="0 0 0"/>
      <geometry><box size="0.0681 0.0022 0.0005"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.0277 0.04855 -0.1436" rpy="0 0 0"/>
      <geometry><box size="0.0704 0.0035 0.0042"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="-0.0673 0.05175 -0.1062" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0112"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.06785 0.03565 -0.10145" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0031"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.03015 0.01025 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.0011 0.0005"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="-0.0248 0.03085 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0582 0.0023 0.0005"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="-0.0672 0.05495 -0.1241" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0362"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.0248 0.02875 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0582 0.0023 0.0005"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="-0.0273 0.0244 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.063 0.0022 0.0005"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="-0.0675 0.04535 -0.11475" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0557"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="-0.0276 0.03565 -0.1465" rpy="0 0 0"/>
      <geometry><box size="0.0712 0.0029 0.003"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="-0.065 0.05175 -0.12845" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0033 0.0335"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="-0.06775 0.03895 -0.0924" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0074"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="-0.0273 0.02655 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0628 0.0023 0.0005"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="-0.06775 0.03895 -0.12185" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0453"/></geometry>
    </collision>
    <collision name="fine/part100">
      <origin xyz="0.006 0.0543 -0.0779" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0456"/></geometry>
    </collision>
    <collision name="fine/part101">
      <origin xyz="0.0072 0.05495 -0.1034" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0056"/></geometry>
    </collision>
    <collision name="fine/part102">
      <origin xyz="-0.0672 0.05495 -0.1034" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0056"/></geometry>
    </collision>
    <collision name="fine/part103">
      <origin xyz="-0.066 0.0543 -0.0779" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0456"/></geometry>
    </collision>
    <collision name="fine/part104">
      <origin xyz="-0.02985 0.01345 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0681 0.0019 0.0005"/></geometry>
    </collision>
    <collision name="fine/part105">
      <origin xyz="-0.0273 0.02655 -0.14925" rpy="0 0 0"/>
      <geometry><box size="0.0628 0.0023 0.0005"/></geometry>
    </collision>
    <collision name="fine/part106">
      <origin xyz="-0.0273 0.0244 -0.14965" rpy="0 0 0"/>
      <geometry><box size="0.063 0.0022 0.0005"/></geometry>
    </collision>
    <collision name="fine/part107">
      <origin xyz="-0.0248 0.02875 -0.1489" rpy="0 0 0"/>
      <geometry><box size="0.0582 0.0023 0.0006"/></geometry>
    </collision>
    <collision name="fine/part108">
      <origin xyz="-0.04165 0.05495 -0.14335" rpy="0 0 0"/>
      <geometry><box size="0.0513 0.0033 0.0025"/></geometry>
    </collision>
    <collision name="fine/part109">
      <origin xyz="-0.0248 0.03085 -0.14855" rpy="0 0 0"/>
      <geometry><box size="0.0582 0.0023 0.0005"/></geometry>
    </collision>
    <collision name="fine/part110">
      <origin xyz="-0.06765 0.04235 -0.1173" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0031 0.0522"/></geometry>
    </collision>
    <collision name="fine/part111">
      <origin xyz="0.0064 0.01345 -0.10485" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0019 0.0939"/></geometry>
    </collision>
    <collision name="fine/part112">
      <origin xyz="-0.06775 0.03895 -0.0977" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0039 0.0034"/></geometry>
    </collision>
    <collision name="fine/part113">
      <origin xyz="-0.0299 0.05175 -0.14485" rpy="0 0 0"/>
      <geometry><box size="0.0658 0.0033 0.0007"/></geometry>
    </collision>
    <collision name="fine/part114">
      <origin xyz="-0.06625 0.01345 -0.10485" rpy="0 0 0"/>
      <geometry><box size="0.0049 0.0019 0.0939"/></geometry>
    </collision>
    <collision name="fine/part115">
      <origin xyz="-0.068 0.03085 -0.1156" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0023 0.0586"/></geometry>
    </collision>
    <collision name="fine/part116">
      <origin xyz="-0.06065 0.04235 -0.145" rpy="0 0 0"/>
      <geometry><box size="0.0143 0.0031 0.0036"/></geometry>
    </collision>
    <collision name="fine/part117">
      <origin xyz="-0.06075 0.03895 -0.1459" rpy="0 0 0"/>
      <geometry><box size="0.0143 0.0039 0.0032"/></geometry>
    </collision>
    <collision name="fine/part118">
      <origin xyz="-0.0663 0.0117 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.005 0.002 0.0942"/></geometry>
    </collision>
    <collision name="fine/part119">
      <origin xyz="-0.0229 0.03895 -0.1459" rpy="0 0 0"/>
      <geometry><box size="0.0616 0.0039 0.0032"/></geometry>
    </collision>
    <collision name="fine/part120">
      <origin xyz="0.0051 0.0573 -0.1223" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.0016 0.0434"/></geometry>
    </collision>
    <collision name="fine/part121">
      <origin xyz="-0.02295 0.04235 -0.145" rpy="0 0 0"/>
      <geometry><box size="0.0613 0.0031 0.0036"/></geometry>
    </collision>
    <collision name="fine/part122">
      <origin xyz="-0.0625 0.0573 -0.1223" rpy="0 0 0"/>
      <geometry><box size="0.0094 0.0016 0.0434"/></geometry>
    </collision>
    <collision name="fine/part123">
      <origin xyz="-0.0274 0.0573 -0.1438" rpy="0 0 0"/>
      <geometry><box size="0.061 0.0016 0.0004"/></geometry>
    </collision>
    <collision name="fine/part124">
      <origin xyz="-0.0609 0.03085 -0.14675" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0023 0.0041"/></geometry>
    </collision>
    <collision name="fine/part125">
      <origin xyz="-0.02985 0.01345 -0.1516" rpy="0 0 0"/>
      <geometry><box size="0.0681 0.0019 0.0004"/></geometry>
    </collision>
    <collision name="fine/part126">
      <origin xyz="-0.02985 0.0117 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.002 0.0005"/></geometry>
    </collision>
    <collision name="fine/part127">
      <origin xyz="-0.06795 0.0331 -0.11235" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0024 0.0637"/></geometry>
    </collision>
    <collision name="fine/part128">
      <origin xyz="0.00535 0.0589 -0.1222" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.002 0.0432"/></geometry>
    </collision>
    <collision name="fine/part129">
      <origin xyz="0.0072 0.05495 -0.1241" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0033 0.0362"/></geometry>
    </collision>
    <collision name="fine/part130">
      <origin xyz="-0.02245 0.0589 -0.14355" rpy="0 0 0"/>
      <geometry><box size="0.0523 0.002 0.0005"/></geometry>
    </collision>
    <collision name="fine/part131">
      <origin xyz="-0.0609 0.0331 -0.1462" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0024 0.0044"/></geometry>
    </collision>
    <collision name="fine/part132">
      <origin xyz="-0.02985 0.0117 -0.1519" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.002 0.0004"/></geometry>
    </collision>
    <collision name="fine/part133">
      <origin xyz="-0.03015 0.0096 -0.05785" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.0004 0.0005"/></geometry>
    </collision>
    <collision name="fine/part134">
      <origin xyz="-0.0681 0.02875 -0.1158" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0023 0.0588"/></geometry>
    </collision>
    <collision name="fine/part135">
      <origin xyz="-0.02185 -0.0371 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0499 0.0016 0.0225"/></geometry>
    </collision>
    <collision name="fine/part136">
      <origin xyz="-0.0242 -0.03455 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0546 0.0037 0.0225"/></geometry>
    </collision>
    <collision name="fine/part137">
      <origin xyz="-0.06825 0.0244 -0.11935" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0022 0.0539"/></geometry>
    </collision>
    <collision name="fine/part138">
      <origin xyz="-0.061 0.02875 -0.14715" rpy="0 0 0"/>
      <geometry><box size="0.0144 0.0023 0.0041"/></geometry>
    </collision>
    <collision name="fine/part139">
      <origin xyz="-0.0665 0.01025 -0.1051" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0011 0.0944"/></geometry>
    </collision>
    <collision name="fine/part140">
      <origin xyz="-0.03 0.00595 -0.10535" rpy="0 0 0"/>
      <geometry><box size="0.078 0.0015 0.0955"/></geometry>
    </collision>
    <collision name="fine/part141">
      <origin xyz="-0.01375 -0.0394 -0.04125" rpy="0 0 0"/>
      <geometry><box size="0.0337 0.0034 0.0113"/></geometry>
    </collision>
    <collision name="fine/part142">
      <origin xyz="-0.0647 0.0609 -0.12205" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.0024 0.0429"/></geometry>
    </collision>
    <collision name="fine/part143">
      <origin xyz="-0.0683 0.0227 -0.1195" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0014 0.054"/></geometry>
    </collision>
    <collision name="fine/part144">
      <origin xyz="-0.0665 0.0096 -0.10515" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0004 0.0945"/></geometry>
    </collision>
    <collision name="fine/part145">
      <origin xyz="-0.0406 -0.0389 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.006 0.0024 0.0225"/></geometry>
    </collision>
    <collision name="fine/part146">
      <origin xyz="-0.03015 0.01025 -0.15215" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.0011 0.0003"/></geometry>
    </collision>
    <collision name="fine/part147">
      <origin xyz="0.0064 0.008 -0.1054" rpy="0 0 0"/>
      <geometry><box size="0.005 0.003 0.095"/></geometry>
    </collision>
    <collision name="fine/part148">
      <origin xyz="-0.0666 0.008 -0.1054" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.003 0.095"/></geometry>
    </collision>
    <collision name="fine/part149">
      <origin xyz="-0.03015 0.0096 -0.1523" rpy="0 0 0"/>
      <geometry><box size="0.0683 0.0004 0.0002"/></geometry>
    </collision>
    <collision name="fine/part150">
      <origin xyz="-0.03645 -0.03905 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0027 0.0225"/></geometry>
    </collision>
    <collision name="fine/part151">
      <origin xyz="-0.0017 -0.0385 0.014" rpy="0 0 0"/>
      <geometry><box size="0.0712 0.0052 0.0114"/></geometry>
    </collision>
    <collision name="fine/part152">
      <origin xyz="-0.03 0.06275 -0.07055" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0013 0.0543"/></geometry>
    </collision>
    <collision name="fine/part153">
      <origin xyz="-0.03 -0.00685 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.064 0.0197 0.0807"/></geometry>
    </collision>
    <collision name="fine/part154">
      <origin xyz="-0.03015 0.008 -0.15255" rpy="0 0 0"/>
      <geometry><box size="0.0685 0.003 0.0007"/></geometry>
    </collision>
    <collision name="fine/part155">
      <origin xyz="-0.03395 -0.0392 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.003 0.0225"/></geometry>
    </collision>
    <collision name="fine/part156">
      <origin xyz="-0.00705 -0.0385 -0.0123" rpy="0 0 0"/>
      <geometry><box size="0.0807 0.0052 0.0028"/></geometry>
    </collision>
    <collision name="fine/part157">
      <origin xyz="-0.03 -0.01885 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0546 0.0047 0.0807"/></geometry>
    </collision>
    <collision name="fine/part158">
      <origin xyz="0 -0.039 0.03195" rpy="0 0 0"/>
      <geometry><box size="0.0382 0.0042 0.0057"/></geometry>
    </collision>
    <collision name="fine/part159">
      <origin xyz="0 -0.039 0.02695" rpy="0 0 0"/>
      <geometry><box size="0.0488 0.0042 0.0045"/></geometry>
    </collision>
    <collision name="fine/part160">
      <origin xyz="-0.06585 0.0581 -0.07875" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0028 0.0439"/></geometry>
    </collision>
    <collision name="fine/part161">
      <origin xyz="-0.03165 -0.03935 -0.04685" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0033 0.0225"/></geometry>
    </collision>
    <collision name="fine/part162">
      <origin xyz="-0.01375 -0.0394 -0.05245" rpy="0 0 0"/>
      <geometry><box size="0.0337 0.0034 0.0113"/></geometry>
    </collision>
    <collision name="fine/part163">
      <origin xyz="-0.04725 0.062 -0.10465" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0002 0.0081"/></geometry>
    </collision>
    <collision name="fine/part164">
      <origin xyz="-0.0044 0.05495 -0.14335" rpy="0 0 0"/>
      <geometry><box size="0.0234 0.0033 0.0025"/></geometry>
    </collision>
    <collision name="fine/part165">
      <origin xyz="-0.05785 0.0589 -0.1424" rpy="0 0 0"/>
      <geometry><box size="0.0187 0.002 0.0028"/></geometry>
    </collision>
    <collision name="fine/part166">
      <origin xyz="0.00785 0.03565 -0.0868" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0128"/></geometry>
    </collision>
    <collision name="fine/part167">
      <origin xyz="-0.06785 0.03565 -0.0868" rpy="0 0 0"/>
      <geometry><box size="0.0003 0.0029 0.0128"/></geometry>
    </collision>
    <collision name="fine/part168">
      <origin xyz="-0.0413 -0.02965 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0015 0.0807"/></geometry>
    </collision>
    <collision name="fine/part169">
      <origin xyz="-0.03 -0.0226 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0476 0.0032 0.0807"/></geometry>
    </collision>
    <collision name="fine/part170">
      <origin xyz="-0.03 0.0608 -0.0779" rpy="0 0 0"/>
      <geometry><box size="0.0742 0.0028 0.0402"/></geometry>
    </collision>
    <collision name="fine/part171">
      <origin xyz="-0.0635 0.0244 -0.14805" rpy="0 0 0"/>
      <geometry><box size="0.0098 0.0022 0.0037"/></geometry>
    </collision>
    <collision name="fine/part172">
      <origin xyz="-0.0682 0.02655 -0.11605" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0023 0.0591"/></geometry>
    </collision>
    <collision name="fine/part173">
      <origin xyz="-0.06345 0.02655 -0.0723" rpy="0 0 0"/>
      <geometry><box size="0.0097 0.0023 0.0288"/></geometry>
    </collision>
    <collision name="fine/part174">
      <origin xyz="-0.06345 0.02655 -0.1475" rpy="0 0 0"/>
      <geometry><box size="0.0097 0.0023 0.004"/></geometry>
    </collision>
    <collision name="fine/part175">
      <origin xyz="-0.03 0.0608 -0.0564" rpy="0 0 0"/>
      <geometry><box size="0.0692 0.0028 0.003"/></geometry>
    </collision>
    <collision name="fine/part176">
      <origin xyz="-0.03 0.06075 -0.0993" rpy="0 0 0"/>
      <geometry><box size="0.0742 0.0027 0.0028"/></geometry>
    </collision>
    <collision name="fine/part177">
      <origin xyz="-0.04945 -0.0251 -0.10275" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.002 0.0807"/></geometry>
    </collision>
    <collision name="fine/part178">
      <origin xyz="-0.06355 0.0227 -0.07525" rpy="0 0 0"/>
      <geometry><box size="0.0097 0.0014 0.0347"/></geometry>
    </collision>
    <collision name="fine/part179">
      <origin xyz="-0.06355 0.0227 -0.14825" rpy="0 0 0"/>
      <geometry><box size="0.0097 0.0014 0.0037"/></geometry>
    </collision>
    <collision name="fine/part180">
      <origin xyz="-0.06025 0.0609 -0.12605" rpy="0 0 0"/>
      <geometry><box size="0.0045 0.0024 0.0349"/></geometry>
    </collision>
    <collision name="fine/part181">
      <origin xyz="-0.0069 -0.0385 -0.01035" rpy="0 0 0"/>
      <geometry><box size="0.081 0.0052 0.0013"/></geometry>
    </collision>
    <collision name="fine/part182">
      <origin xyz="-0.0255 0.0609 -0.10975" rpy="0 0 0"/>
      <geometry><box size="0.0652 0.0024 0.0023"/></geometry>
    </collision>
    <collision name="fine/part183">
      <origin xyz="-0.0255 0.0609 -0.1424" rpy="0 0 0"/>
      <geometry><box size="0.0652 0.0024 0.0022"/></geometry>
    </collision>
    <collision name="fine/part184">
      <origin xyz="-0.04585 0.062 -0.12605" rpy="0 0 0"/>
      <geometry><box size="0.0245 0.0002 0.0307"/></geometry>
    </collision>
    <collision name="fine/part185">
      <origin xyz="-0.0133 0.0609 -0.12605" rpy="0 0 0"/>
      <geometry><box size="0.0408 0.0024 0.0307"/></geometry>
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
      <origin xyz="-0.0344 0.0068 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0026 0.0047"/></geometry>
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
      <origin xyz="0.0338 -0.0001 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0044 0.0334 0.0047"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.03245 -0.00005 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0341 0.0047"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.03415 0.01035 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0049 0.0047"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.0345 -0.0087 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0078 0.0047"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="0 -0.02335 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.057 0.0031 0.0047"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="0.0001 0.00035 -0.1423" rpy="0 0 0"/>
      <geometry><box size="0.0634 0.0445 0.0048"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0001 0.06095 -0.20285" rpy="0 0 0"/>
      <geometry><box size="0.0104 0.0043 0.0175"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0 0.0569 -0.1962" rpy="0 0 0"/>
      <geometry><box size="0.0116 0.0042 0.031"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0345 0.00495 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0015 0.0047"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.0346 -0.0037 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0024 0.0047"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.03465 -0.0019 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0014 0.0047"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.03455 0.00395 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0009 0.0047"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0347 -0.001 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0008 0.0047"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.03475 0.0012 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0038 0.0047"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.0346 0.00335 -0.14225" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0007 0.0047"/></geometry>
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
      <origin xyz="-0.03405 0.02415 -0.0772" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0171 0.0056"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.02 -0.00445 -0.11075" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0065 0.0013"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="0 0.04655 -0.0731" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0119 0.0044"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="0.02595 -0.00935 -0.0874" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0037 0.0486"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="0.0164 -0.00935 -0.06345" rpy="0 0 0"/>
      <geometry><box size="0.004 0.0037 0.0079"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.02595 0.0213 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.004 0.0648"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="0.0165 0.0394 -0.0353" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0028 0.014"/></geometry>
    </collision>
    <collision name="fine/part7">
      <origin xyz="0 0.06045 -0.03765" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0161 0.0039"/></geometry>
    </collision>
    <collision name="fine/part8">
      <origin xyz="-0.0001 0.0287 -0.06355" rpy="0 0 0"/>
      <geometry><box size="0.037 0.0188 0.0705"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="0.0155 -0.00605 -0.0597" rpy="0 0 0"/>
      <geometry><box size="0.0058 0.0033 0.007"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.01675 0.0169 -0.0778" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.005 0.0092"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="0.0244 -0.0221 -0.08995" rpy="0 0 0"/>
      <geometry><box size="0.0184 0.0024 0.0191"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="0 0.0339 0.0129" rpy="0 0 0"/>
      <geometry><box size="0.0384 0.0224 0.0054"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.02 -0.00935 -0.0891" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0037 0.0406"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="0 0.034 -0.018" rpy="0 0 0"/>
      <geometry><box size="0.0378 0.0222 0.011"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.00315 0.00675 -0.0445" rpy="0 0 0"/>
      <geometry><box size="0.0479 0.0017 0.0018"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="0.02435 -0.0159 -0.08945" rpy="0 0 0"/>
      <geometry><box size="0.0185 0.0042 0.0381"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0011 -0.01945 -0.0899" rpy="0 0 0"/>
      <geometry><box size="0.0328 0.0033 0.0392"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.02 0.01295 -0.10685" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0031 0.0021"/></geometry>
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
      <origin xyz="0 0.034 0.0206" rpy="0 0 0"/>
      <geometry><box size="0.0206 0.0222 0.003"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="0 0.0339 0.00095" rpy="0 0 0"/>
      <geometry><box size="0.0442 0.0224 0.0187"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.03405 0.02185 -0.03915" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0219 0.0049"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="0 -0.02495 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.0302 0.0033 0.024"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.0218 0.0177 -0.0966" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0066 0.0172"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.03405 0.02105 -0.0559" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0283 0.029"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.025 -0.00325 -0.0904" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0041 0.0398"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="0.0002 0.0018 -0.0496" rpy="0 0 0"/>
      <geometry><box size="0.0546 0.0028 0.0028"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="0.0001 0.06475 -0.02185" rpy="0 0 0"/>
      <geometry><box size="0.0384 0.0131 0.0069"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="0 0.0309 -0.10465" rpy="0 0 0"/>
      <geometry><box size="0.0236 0.0134 0.0027"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0228 0.0311 -0.0402" rpy="0 0 0"/>
      <geometry><box size="0.0086 0.0036 0.0028"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.03405 0.0361 -0.0537" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.002 0.0178"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0162 -0.0166 -0.10255" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0028 0.0037"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.01965 0.0095 -0.1099" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.004 0.0052"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.025 0.00535 -0.0895" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0045 0.0374"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.03405 -0.00655 -0.06085" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0091 0.0155"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="0 0.04265 -0.09225" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0041 0.0087"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="0 0.04845 -0.0646" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0157 0.0044"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="0 0.022 0" rpy="0 0 0"/>
      <geometry><box size="0.0232 0.0016 0.0232"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="0 0.05065 -0.05525" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0201 0.0049"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="0.02595 0.03055 -0.0595" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0043 0.0398"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="0 0.0211 -0.10555" rpy="0 0 0"/>
      <geometry><box size="0.0302 0.0036 0.0045"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0228 0.0349 -0.05765" rpy="0 0 0"/>
      <geometry><box size="0.0086 0.0044 0.0323"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0228 0.02365 -0.08065" rpy="0 0 0"/>
      <geometry><box size="0.0086 0.0185 0.0149"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="0.00325 0.0095 -0.0561" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.004 0.0332"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.00015 -0.0222 -0.0899" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0026 0.032"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="0.02595 -0.00445 -0.0843" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0065 0.0574"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0002 0.06475 0.02265" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0131 0.0037"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="0.02435 -0.01945 -0.08985" rpy="0 0 0"/>
      <geometry><box size="0.0185 0.0033 0.0295"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="0.02435 -0.01255 -0.0887" rpy="0 0 0"/>
      <geometry><box size="0.0185 0.0029 0.0432"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="0 0.034 0.0173" rpy="0 0 0"/>
      <geometry><box size="0.0306 0.0222 0.0038"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0 0.0336 -0.02585" rpy="0 0 0"/>
      <geometry><box size="0.0356 0.023 0.0051"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="0 0.0568 -0.04565" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0166 0.0049"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0001 0.0181 -0.03485" rpy="0 0 0"/>
      <geometry><box size="0.037 0.0026 0.0073"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0003 0.06345 -0.03045" rpy="0 0 0"/>
      <geometry><box size="0.0338 0.0157 0.0043"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="0.00165 -0.00445 -0.1138" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0065 0.005"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.00435 -0.00285 -0.0545" rpy="0 0 0"/>
      <geometry><box size="0.0455 0.0033 0.004"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.00015 0.06475 0.01865" rpy="0 0 0"/>
      <geometry><box size="0.0361 0.0131 0.0047"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.021 -0.00445 -0.06925" rpy="0 0 0"/>
      <geometry><box size="0.0122 0.0065 0.0027"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.02 -0.00645 -0.0904" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0025 0.0398"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.03405 0.02555 -0.0835" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0121 0.0072"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0 0.0331 -0.10715" rpy="0 0 0"/>
      <geometry><box size="0.0172 0.0068 0.0027"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="0.00005 0.06475 -0.01515" rpy="0 0 0"/>
      <geometry><box size="0.0431 0.0131 0.0067"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.00715 -0.00605 -0.05745" rpy="0 0 0"/>
      <geometry><box size="0.0399 0.0033 0.0043"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="0 0.0141 0.00965" rpy="0 0 0"/>
      <geometry><box size="0.017 0.0144 0.0039"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="0 0.04285 -0.04805" rpy="0 0 0"/>
      <geometry><box size="0.0314 0.0045 0.0097"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="0 0.0546 -0.05045" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0166 0.0049"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.02125 -0.0159 -0.0899" rpy="0 0 0"/>
      <geometry><box size="0.0077 0.0042 0.0314"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="0.01435 -0.0159 -0.0707" rpy="0 0 0"/>
      <geometry><box size="0.0019 0.0042 0.0092"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.0154 -0.0159 -0.07265" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.0042 0.0131"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="0.00005 -0.0159 -0.06825" rpy="0 0 0"/>
      <geometry><box size="0.0269 0.0042 0.0043"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.0011 -0.0159 -0.1083" rpy="0 0 0"/>
      <geometry><box size="0.0328 0.0042 0.008"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="-0.0001 0.06475 0.01375" rpy="0 0 0"/>
      <geometry><box size="0.0434 0.0131 0.0055"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.0001 0.06205 -0.03415" rpy="0 0 0"/>
      <geometry><box size="0.0328 0.0159 0.0035"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.02125 -0.0194 -0.08995" rpy="0 0 0"/>
      <geometry><box size="0.0077 0.0032 0.0217"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.025 0.0009 -0.09005" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0046 0.0411"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="0 0.05875 -0.04135" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0161 0.0039"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="0.01665 -0.00315 -0.0579" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0027 0.0032"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="0.02595 0.03575 -0.05385" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0023 0.0161"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="0 0.0394 -0.07225" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0028 0.0603"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.0165 0.0394 -0.0353" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0028 0.014"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="-0.0228 0.0219 -0.03785" rpy="0 0 0"/>
      <geometry><box size="0.0086 0.015 0.0023"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.03405 0.00505 -0.0571" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0041 0.0242"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="0.00015 0.06475 -0.0004" rpy="0 0 0"/>
      <geometry><box size="0.0489 0.0131 0.0232"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="0 0.0009 -0.11475" rpy="0 0 0"/>
      <geometry><box size="0.0302 0.0046 0.0031"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="0.0335 0.0009 -0.09005" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0046 0.0411"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="0.02425 0.0009 -0.11195" rpy="0 0 0"/>
      <geometry><box size="0.0187 0.0046 0.0029"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.02 0.0009 -0.11195" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0046 0.0029"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="0 0.00535 -0.1148" rpy="0 0 0"/>
      <geometry><box size="0.0302 0.0045 0.003"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="0.0335 0.00535 -0.0908" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0045 0.04"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="0.02425 0.00535 -0.1121" rpy="0 0 0"/>
      <geometry><box size="0.0187 0.0045 0.0028"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.02 0.00535 -0.11075" rpy="0 0 0"/>
      <geometry><box size="0.0102 0.0045 0.0055"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="0.02595 0.0169 -0.0729" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.005 0.0702"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="0 0.0141 -0.0101" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0144 0.003"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="-0.0004 0.0644 -0.0268" rpy="0 0 0"/>
      <geometry><box size="0.0348 0.0138 0.0032"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="0 0.04955 -0.06005" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0179 0.0049"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="0.02595 0.0271 -0.06255" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0028 0.0483"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="0 0.0339 -0.01045" rpy="0 0 0"/>
      <geometry><box size="0.0406 0.0224 0.0045"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="0 0.0141 -0.00045" rpy="0 0 0"/>
      <geometry><box size="0.0232 0.0144 0.0165"/></geometry>
    </collision>
    <collision name="fine/part100">
      <origin xyz="0.0001 -0.01255 -0.06705" rpy="0 0 0"/>
      <geometry><box size="0.0304 0.0029 0.0077"/></geometry>
    </collision>
    <collision name="fine/part101">
      <origin xyz="-0.00335 -0.00935 -0.11225" rpy="0 0 0"/>
      <geometry><box size="0.0435 0.0037 0.0059"/></geometry>
    </collision>
    <collision name="fine/part102">
      <origin xyz="0.00325 0.0009 -0.06025" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0046 0.0187"/></geometry>
    </collision>
    <collision name="fine/part103">
      <origin xyz="0.00325 0.00535 -0.0581" rpy="0 0 0"/>
      <geometry><box size="0.0607 0.0045 0.0256"/></geometry>
    </collision>
    <collision name="fine/part104">
      <origin xyz="-0.03405 0.0005 -0.0584" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0052 0.0196"/></geometry>
    </collision>
    <collision name="fine/part105">
      <origin xyz="-0.02125 -0.01255 -0.09005" rpy="0 0 0"/>
      <geometry><box size="0.0077 0.0029 0.0355"/></geometry>
    </collision>
    <collision name="fine/part106">
      <origin xyz="-0.0011 -0.01255 -0.10975" rpy="0 0 0"/>
      <geometry><box size="0.0328 0.0029 0.0087"/></geometry>
    </collision>
    <collision name="fine/part107">
      <origin xyz="-0.0162 -0.01255 -0.0726" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0029 0.0036"/></geometry>
    </collision>
    <collision name="fine/part108">
      <origin xyz="-0.01995 -0.00935 -0.0635" rpy="0 0 0"/>
      <geometry><box size="0.0143 0.0037 0.0108"/></geometry>
    </collision>
    <collision name="fine/part109">
      <origin xyz="0.0008 -0.00935 -0.0614" rpy="0 0 0"/>
      <geometry><box size="0.0274 0.0037 0.0038"/></geometry>
    </collision>
    <collision name="fine/part110">
      <origin xyz="0.02595 0.01295 -0.0746" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0031 0.0706"/></geometry>
    </collision>
    <collision name="fine/part111">
      <origin xyz="-0.00435 0.01295 -0.0388" rpy="0 0 0"/>
      <geometry><box size="0.0455 0.0031 0.005"/></geometry>
    </collision>
    <collision name="fine/part112">
      <origin xyz="-0.021 0.01295 -0.0885" rpy="0 0 0"/>
      <geometry><box size="0.0122 0.0031 0.0348"/></geometry>
    </collision>
    <collision name="fine/part113">
      <origin xyz="0.00165 0.01295 -0.11085" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0031 0.0061"/></geometry>
    </collision>
    <collision name="fine/part114">
      <origin xyz="-0.0001 0.0157 -0.03655" rpy="0 0 0"/>
      <geometry><box size="0.037 0.0026 0.0057"/></geometry>
    </collision>
    <collision name="fine/part115">
      <origin xyz="0.00165 0.0287 -0.10105" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0188 0.0049"/></geometry>
    </collision>
    <collision name="fine/part116">
      <origin xyz="-0.01675 0.01815 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0025 0.0046"/></geometry>
    </collision>
    <collision name="fine/part117">
      <origin xyz="0.02595 0.0245 -0.06595" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0028 0.0561"/></geometry>
    </collision>
    <collision name="fine/part118">
      <origin xyz="0 0.0095 -0.1138" rpy="0 0 0"/>
      <geometry><box size="0.0302 0.004 0.0028"/></geometry>
    </collision>
    <collision name="fine/part119">
      <origin xyz="0.0335 0.0095 -0.0901" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.004 0.035"/></geometry>
    </collision>
    <collision name="fine/part120">
      <origin xyz="0.02425 0.0095 -0.10995" rpy="0 0 0"/>
      <geometry><box size="0.0187 0.004 0.0051"/></geometry>
    </collision>
    <collision name="fine/part121">
      <origin xyz="-0.0247 0.0095 -0.09105" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.004 0.0369"/></geometry>
    </collision>
    <collision name="fine/part122">
      <origin xyz="0.02595 0.0337 -0.05535" rpy="0 0 0"/>
      <geometry><box size="0.0153 0.0022 0.0249"/></geometry>
    </collision>
    <collision name="fine/part123">
      <origin xyz="-0.03405 0.02185 -0.0724" rpy="0 0 0"/>
      <geometry><box size="0.0141 0.0235 0.0042"/></geometry>
    </collision>
    <collision name="fine/part124">
      <origin xyz="0 0.0475 -0.0688" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0138 0.0044"/></geometry>
    </collision>
    <collision name="fine/part125">
      <origin xyz="0 0.04555 -0.0773" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.0099 0.0044"/></geometry>
    </collision>
    <collision name="fine/part126">
      <origin xyz="0 0.0436 -0.0859" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.006 0.0044"/></geometry>
    </collision>
    <collision name="fine/part127">
      <origin xyz="0 0.0446 -0.0816" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.008 0.0044"/></geometry>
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
      <origin xyz="0.02535 0.00815 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0039 0.015"/></geometry>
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
      <origin xyz="-0.02605 -0.0001 -0.01465" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0666 0.0039"/></geometry>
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
      <origin xyz="0.01625 0.0143 0" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0022 0.0206"/></geometry>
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
      <origin xyz="0.01625 0 0.01535" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0212 0.0045"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="0.01625 0.0164 0" rpy="0 0 0"/>
      <geometry><box size="0.0027 0.0024 0.0108"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="0.0165 -0.00215 -0.0022" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0309 0.0308"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.0365 -0.0348 0" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0162 0.0252"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.00595 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.00605 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.00385 -0.0423 0" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0012 0.0252"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.03055 -0.0423 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0012 0.0252"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0303 -0.04135 0" rpy="0 0 0"/>
      <geometry><box size="0.008 0.0011 0.0252"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.0303 -0.0338 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.008 0.0142 0.0259"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.02275 -0.0338 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0142 0.0252"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.0029 -0.04135 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0002 0.0011 0.0206"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.0036 -0.04135 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0011 0.0033"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.0154 -0.04135 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0222 0.0011 0.0002"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.01465 -0.04135 -0.01185" rpy="0 0 0"/>
      <geometry><box size="0.0237 0.0011 0.0015"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0159 -0.0423 -0.01185" rpy="0 0 0"/>
      <geometry><box size="0.0222 0.0012 0.0015"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.01855 -0.0338 0" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0142 0.0252"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0262 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.0223 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.0262 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0016 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.00335 -0.0338 0" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0142 0.0252"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.01095 -0.0338 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0143 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.0186 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.02485 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0236 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0014 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0176 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0053 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.00905 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.02245 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.01675 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.01595 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0167 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0213 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0203 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0012 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.01515 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.00675 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0132 -0.0423 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0042 0.0012 0.0033"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.01935 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0145 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.0138 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.0184 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.0176 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.0132 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.0126 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="-0.01675 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.01605 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.01205 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.01155 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.01535 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.0147 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="-0.0111 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.0106 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.01405 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.01355 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.0102 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.0098 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="-0.01295 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="-0.01245 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.00945 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="-0.00905 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.012 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="-0.0115 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.0111 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.00875 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="-0.00845 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.00815 -0.0338 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0142 0.0002"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.01075 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="0.02535 -0.0019 0" rpy="0 0 0"/>
      <geometry><box size="0.0075 0.0164 0.0202"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="-0.01035 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.01005 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0002 0.0206"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="-0.00735 -0.0428 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0051 0.0002 0.0206"/></geometry>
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
      <origin xyz="-0.01275 -0.09645 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0713 0.0729 0.0215"/></geometry>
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
      <origin xyz="-0.0653 -0.1617 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0046 0.0146 0.0097"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.00675 -0.0952 -0.1362" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0512 0.0232"/></geometry>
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
      <origin xyz="-0.0209 -0.12315 -0.1671" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.1215 0.0168"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.025 -0.0561 -0.2024" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.0124 0.025"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.023 -0.12395 -0.16815" rpy="0 0 0"/>
      <geometry><box size="0.002 0.1233 0.0147"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.03285 -0.14805 -0.1033" rpy="0 0 0"/>
      <geometry><box size="0.0463 0.0203 0.043"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0221 -0.0692 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.071 0.0182 0.0216"/></geometry>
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
      <origin xyz="-0.0015 -0.07025 -0.1338" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.0117 0.0184"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.00035 -0.12375 -0.2817" rpy="0 0 0"/>
      <geometry><box size="0.0409 0.1317 0.0068"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.06845 -0.09535 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0253 0.0517 0.0396"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0134 -0.06745 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0045 0.0396"/></geometry>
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
      <origin xyz="-0.03555 -0.12365 -0.15755" rpy="0 0 0"/>
      <geometry><box size="0.0319 0.1247 0.0025"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.01025 -0.09535 -0.16765" rpy="0 0 0"/>
      <geometry><box size="0.0189 0.0645 0.0029"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="0.01055 -0.09 -0.12125" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0236 0.0043"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0653 -0.1218 -0.16275" rpy="0 0 0"/>
      <geometry><box size="0.0132 0.1016 0.0255"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0251 -0.08995 -0.124" rpy="0 0 0"/>
      <geometry><box size="0.0744 0.0235 0.0016"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0098 -0.09545 -0.165" rpy="0 0 0"/>
      <geometry><box size="0.0198 0.0651 0.0028"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0094 -0.09555 -0.1625" rpy="0 0 0"/>
      <geometry><box size="0.0206 0.0655 0.0026"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.01225 -0.12735 -0.1304" rpy="0 0 0"/>
      <geometry><box size="0.0149 0.0071 0.0116"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.01265 -0.09845 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0023 0.0013"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.03445 -0.1249 -0.1613" rpy="0 0 0"/>
      <geometry><box size="0.0211 0.127 0.001"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.01225 -0.06665 -0.14295" rpy="0 0 0"/>
      <geometry><box size="0.0149 0.0109 0.0367"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.02395 -0.0895 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0749 0.0158 0.0013"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="0.00505 -0.11325 -0.124" rpy="0 0 0"/>
      <geometry><box size="0.0107 0.0195 0.0016"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.023 -0.07995 -0.11455" rpy="0 0 0"/>
      <geometry><box size="0.0714 0.0035 0.0093"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0251 -0.1026 -0.124" rpy="0 0 0"/>
      <geometry><box size="0.0718 0.002 0.0016"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.0124 -0.11975 -0.2235" rpy="0 0 0"/>
      <geometry><box size="0.0726 0.1397 0.002"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="0.0074 -0.1107 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0106 0.0224 0.0013"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="0.01295 -0.09795 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0053 0.0327 0.0082"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="0.00045 -0.11705 -0.13715" rpy="0 0 0"/>
      <geometry><box size="0.0029 0.0041 0.0117"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="0.0058 -0.1121 -0.12295" rpy="0 0 0"/>
      <geometry><box size="0.0104 0.0208 0.0009"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0219 -0.1275 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0512 0.0096 0.0082"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.05375 -0.1022 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0149 0.0412 0.0082"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="0.0063 -0.11215 -0.12085" rpy="0 0 0"/>
      <geometry><box size="0.0112 0.0209 0.0035"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.024 -0.12735 -0.124" rpy="0 0 0"/>
      <geometry><box size="0.0484 0.0089 0.0016"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0371 -0.1158 -0.1326" rpy="0 0 0"/>
      <geometry><box size="0.035 0.1106 0.016"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.02345 -0.12725 -0.12085" rpy="0 0 0"/>
      <geometry><box size="0.0501 0.0095 0.0035"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0239 -0.1271 -0.12295" rpy="0 0 0"/>
      <geometry><box size="0.0496 0.0096 0.0009"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0232 -0.12695 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0514 0.0103 0.0013"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="0.00595 -0.1165 -0.114" rpy="0 0 0"/>
      <geometry><box size="0.0089 0.0126 0.0082"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.05425 -0.11325 -0.124" rpy="0 0 0"/>
      <geometry><box size="0.0129 0.0195 0.0016"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0066 -0.12375 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.078 0.1317 0.0125"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.05345 -0.0954 -0.09255" rpy="0 0 0"/>
      <geometry><box size="0.0103 0.0502 0.0215"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0449 -0.05575 -0.1963" rpy="0 0 0"/>
      <geometry><box size="0.035 0.0117 0.0372"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0543 -0.11215 -0.12085" rpy="0 0 0"/>
      <geometry><box size="0.0128 0.0209 0.0035"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.05465 -0.1121 -0.12295" rpy="0 0 0"/>
      <geometry><box size="0.0123 0.0208 0.0009"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.05455 -0.1107 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0119 0.0224 0.0013"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0593 -0.09 -0.12125" rpy="0 0 0"/>
      <geometry><box size="0.0056 0.0236 0.0043"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0015 -0.0949 -0.1521" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.056 0.0184"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.02435 -0.12265 -0.1598" rpy="0 0 0"/>
      <geometry><box size="0.0047 0.1215 0.0022"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.00735 -0.09495 -0.17225" rpy="0 0 0"/>
      <geometry><box size="0.0113 0.0571 0.0065"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.0368 -0.1226 -0.15325" rpy="0 0 0"/>
      <geometry><box size="0.0344 0.1228 0.0065"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.0563 -0.125 -0.15325" rpy="0 0 0"/>
      <geometry><box size="0.005 0.1124 0.0065"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.01565 -0.11975 -0.21755" rpy="0 0 0"/>
      <geometry><box size="0.0675 0.1397 0.0055"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="-0.0553 -0.12715 -0.16815" rpy="0 0 0"/>
      <geometry><box size="0.007 0.1223 0.0147"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.01225 -0.12415 -0.14865" rpy="0 0 0"/>
      <geometry><box size="0.0149 0.0119 0.0253"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.0511 -0.11905 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.0114 0.1099 0.0125"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.0162 -0.11975 -0.22145" rpy="0 0 0"/>
      <geometry><box size="0.0756 0.1397 0.0025"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.06005 -0.17265 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0023 0.0023 0.0097"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.03415 -0.1819 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0451 0.0154 0.0396"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="0.0107 -0.10025 -0.1066" rpy="0 0 0"/>
      <geometry><box size="0.0134 0.0441 0.0068"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.02065 -0.12735 -0.1066" rpy="0 0 0"/>
      <geometry><box size="0.0529 0.0103 0.0068"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.0603 -0.1152 -0.13735" rpy="0 0 0"/>
      <geometry><box size="0.0118 0.091 0.0255"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="0.0034 -0.0954 -0.1529" rpy="0 0 0"/>
      <geometry><box size="0.0032 0.0334 0.0106"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.0528 -0.10025 -0.1066" rpy="0 0 0"/>
      <geometry><box size="0.014 0.0441 0.0068"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.04665 -0.12585 -0.1686" rpy="0 0 0"/>
      <geometry><box size="0.0107 0.1271 0.0138"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="-0.0305 -0.1253 -0.1686" rpy="0 0 0"/>
      <geometry><box size="0.0132 0.1276 0.0138"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="-0.0564 -0.12095 -0.22145" rpy="0 0 0"/>
      <geometry><box size="0.0052 0.1059 0.0025"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.03925 -0.1255 -0.1686" rpy="0 0 0"/>
      <geometry><box size="0.0045 0.1274 0.0138"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="-0.05375 -0.1195 -0.2235" rpy="0 0 0"/>
      <geometry><box size="0.0105 0.109 0.002"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.0541 -0.11195 -0.21755" rpy="0 0 0"/>
      <geometry><box size="0.0098 0.1241 0.0055"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="-0.0427 -0.12455 -0.1598" rpy="0 0 0"/>
      <geometry><box size="0.0322 0.1263 0.0022"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.0015 -0.12225 -0.1338" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.0067 0.0184"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.06055 -0.09845 -0.11855" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0023 0.0013"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="-0.0395 -0.06595 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0458 0.0075 0.0396"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.0484 -0.12565 -0.1613" rpy="0 0 0"/>
      <geometry><box size="0.0072 0.1255 0.001"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.0561 -0.16715 -0.1429" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0131 0.0144"/></geometry>
    </collision>
    <collision name="fine/part90">
      <origin xyz="-0.0449 -0.06185 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.035 0.0009 0.0396"/></geometry>
    </collision>
    <collision name="fine/part91">
      <origin xyz="-0.0685 -0.11275 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0192 0.0837 0.0097"/></geometry>
    </collision>
    <collision name="fine/part92">
      <origin xyz="-0.03995 -0.15135 -0.1951" rpy="0 0 0"/>
      <geometry><box size="0.0567 0.0459 0.0396"/></geometry>
    </collision>
    <collision name="fine/part93">
      <origin xyz="-0.07015 -0.14975 -0.193" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0427 0.0354"/></geometry>
    </collision>
    <collision name="fine/part94">
      <origin xyz="-0.0634 -0.1713 -0.21965" rpy="0 0 0"/>
      <geometry><box size="0.0048 0.005 0.0097"/></geometry>
    </collision>
    <collision name="fine/part95">
      <origin xyz="-0.0551 -0.1263 -0.15755" rpy="0 0 0"/>
      <geometry><box size="0.0074 0.1182 0.0025"/></geometry>
    </collision>
    <collision name="fine/part96">
      <origin xyz="-0.0163 -0.0952 -0.17225" rpy="0 0 0"/>
      <geometry><box size="0.0068 0.064 0.0065"/></geometry>
    </collision>
    <collision name="fine/part97">
      <origin xyz="-0.06005 -0.12235 -0.23065" rpy="0 0 0"/>
      <geometry><box size="0.0069 0.1029 0.0125"/></geometry>
    </collision>
    <collision name="fine/part98">
      <origin xyz="-0.05125 -0.12215 -0.1453" rpy="0 0 0"/>
      <geometry><box size="0.0067 0.1133 0.0096"/></geometry>
    </collision>
    <collision name="fine/part99">
      <origin xyz="-0.0338 -0.11985 -0.1453" rpy="0 0 0"/>
      <geometry><box size="0.0284 0.1179 0.0096"/></geometry>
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
      <origin xyz="-0.02745 0.00515 0" rpy="0 0 0"/>
      <geometry><box size="0.0163 0.0119 0.0252"/></geometry>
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
      <origin xyz="-0.0167 0.0006 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0056 0.021 0.0279"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0504 0.00455 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0131 0.0158"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.04045 0.0071 0" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.008 0.0252"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.02745 -0.00525 0.0086" rpy="0 0 0"/>
      <geometry><box size="0.0163 0.0093 0.008"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.04905 0.00385 0" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0145 0.0252"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.047 0.0006 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.021 0.0158"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.02745 -0.00525 -0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0163 0.0093 0.0174"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.047 0.0019 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0184 0.0095"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.04505 -0.0072 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0054 0.0252"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.04975 -0.0085 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0028 0.0252"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0504 -0.0085 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0028 0.0252"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.04975 0.0036 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.015 0.0158"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.0436 -0.0072 0" rpy="0 0 0"/>
      <geometry><box size="0.0024 0.0054 0.0252"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.04905 -0.00655 0" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.04975 -0.0055 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0036 0.0252"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.0504 -0.0061 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0024 0.0252"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.0504 -0.00345 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0031 0.0252"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.04975 0.0036 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.015 0.0095"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.047 -0.0085 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0028 0.0095"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0422 -0.0072 0" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.0054 0.0252"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.04045 -0.0007 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.008 0.0279"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0504 0.00455 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0131 0.0095"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.0416 -0.0072 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.0054 0.0252"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="-0.03625 -0.00525 0" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0015 0.0252"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="-0.0388 -0.0057 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0024 0.0252"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.04095 -0.0072 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0054 0.0252"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.03625 -0.00785 0.00315" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0041 0.0189"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.03625 -0.00785 -0.0094" rpy="0 0 0"/>
      <geometry><box size="0.0015 0.0041 0.0064"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.0388 -0.00835 -0.0086" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0031 0.008"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0388 -0.00835 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0031 0.0174"/></geometry>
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
      <origin xyz="-0.026 0.0113 0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.004 0.0021"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.01375 -0.00085 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0011 0.0012"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0166 0.00025 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part3">
      <origin xyz="-0.0175 0.01585 0.01315" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0045 0.0019"/></geometry>
    </collision>
    <collision name="fine/part4">
      <origin xyz="-0.0103 0.00195 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0133 0.0012"/></geometry>
    </collision>
    <collision name="fine/part5">
      <origin xyz="0.01075 0.0065 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0042 0.0012"/></geometry>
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
      <origin xyz="-0.0233 0.0163 0.01315" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0036 0.0019"/></geometry>
    </collision>
    <collision name="fine/part9">
      <origin xyz="-0.0138 0.0156 0.0044" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0194"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0287 0.0165 0.0057" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0132"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.00005 0.00185 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0135 0.0012"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.0207 0.0083 0.01445" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.01 0.0029"/></geometry>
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
      <origin xyz="-0.0287 0.0119 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0318"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.0166 0.00025 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0207 0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0012 0.0282"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0175 0.01275 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0007 0.0318"/></geometry>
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
      <origin xyz="-0.01095 0.0097 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0012"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.01095 0.0119 0.003" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0258"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.026 0.00725 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0013 0.0318"/></geometry>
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
      <origin xyz="-0.0233 0.0083 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0072 0.0012"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.026 0.00835 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0011 0.0318"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0287 0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0318"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.0287 0.0165 0.01315" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0019"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.026 0.0156 -0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.005 0.0089"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0175 0.0037 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0028 0.0012"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0233 0.0083 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0072 0.0012"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.0138 0.0076 -0.01495" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.011 0.0019"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.0287 0.014 0.01225" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.002 0.0037"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0207 0.0083 -0.0109" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.01 0.01"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.026 0.009 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0318"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0233 0.0127 -0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0018 0.0021"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0175 0.0097 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0058 0.0318"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0233 0.0136 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0282"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.0233 0.01415 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0009 0.0282"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.01095 0.0119 -0.01285" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0061"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0207 0.0155 0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0002"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0175 0.018 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0002 0.0247"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.0207 0.012 0.0036" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0002 0.0192"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0138 0.0156 -0.00965" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0089"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.026 0.0093 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0004 0.0318"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0233 0.0127 0.01395" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0018 0.0039"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0233 0.012 -0.00085" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0002 0.0261"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0175 0.01585 -0.0132" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0045 0.0018"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.0207 0.0155 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0002"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.0175 0.00595 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0021 0.0318"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.0287 0.014 -0.00175" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.002 0.0247"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.0175 0.0037 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0028 0.0012"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.01095 0.0097 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0012"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="-0.01375 -0.00085 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0011 0.0012"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="0.00265 0.0024 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0124 0.0012"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.0233 0.0163 -0.0009" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0036 0.0264"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.026 0.0113 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.004 0.0298"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="0.00675 0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="0.00675 0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="0.00265 0.0024 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0124 0.0012"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.0042 -0.0067 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0056 0.0022 0.0012"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.0287 0.0165 -0.00745" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0032 0.0133"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.00405 0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0093 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.0046 0.0014 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0082 0.0144 0.0012"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="0.00975 0.0065 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0042 0.0012"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="0.01175 0.0075 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0022 0.0012"/></geometry>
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
      <origin xyz="-0.04045 -0.00025 0.01315" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0073 0.0015"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.047 -0.0006 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.021 0.0158"/></geometry>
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
      <origin xyz="-0.0339 0.0046 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0106 0.0174"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.0504 0.00335 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0131 0.0158"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0323 0.0098 -0.00515" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0002 0.0011"/></geometry>
    </collision>
    <collision name="fine/part12">
      <origin xyz="-0.04905 0.0089 0" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.002 0.0252"/></geometry>
    </collision>
    <collision name="fine/part13">
      <origin xyz="-0.00095 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.0174 0.0012"/></geometry>
    </collision>
    <collision name="fine/part14">
      <origin xyz="-0.0504 -0.0097 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0028 0.0252"/></geometry>
    </collision>
    <collision name="fine/part15">
      <origin xyz="-0.04975 -0.0097 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0028 0.0252"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.04975 0.0024 0.0047" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.015 0.0158"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.04975 -0.0067 0" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.0036 0.0252"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.04975 0.0024 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0007 0.015 0.0095"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.04905 -0.00775 0" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part20">
      <origin xyz="-0.0504 -0.0073 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0024 0.0252"/></geometry>
    </collision>
    <collision name="fine/part21">
      <origin xyz="-0.047 -0.0006 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.021 0.0095"/></geometry>
    </collision>
    <collision name="fine/part22">
      <origin xyz="-0.0432 0.00655 0" rpy="0 0 0"/>
      <geometry><box size="0.0044 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part23">
      <origin xyz="-0.04085 0.00655 0" rpy="0 0 0"/>
      <geometry><box size="0.0005 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part24">
      <origin xyz="-0.04905 0.00175 0" rpy="0 0 0"/>
      <geometry><box size="0.0009 0.0127 0.0252"/></geometry>
    </collision>
    <collision name="fine/part25">
      <origin xyz="-0.0504 -0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0031 0.0252"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.04045 -0.00745 0" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0073 0.0252"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.0307 0.0046 -0.0091" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0106 0.007"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0174 -0.0006 -0.00005" rpy="0 0 0"/>
      <geometry><box size="0.007 0.021 0.0279"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0404 0.00655 0" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0504 0.00335 -0.00785" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0131 0.0095"/></geometry>
    </collision>
    <collision name="fine/part31">
      <origin xyz="-0.04045 -0.00025 -0.0132" rpy="0 0 0"/>
      <geometry><box size="0.0099 0.0073 0.0016"/></geometry>
    </collision>
    <collision name="fine/part32">
      <origin xyz="0.0008 0.0005 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0162 0.0012"/></geometry>
    </collision>
    <collision name="fine/part33">
      <origin xyz="0.0008 -0.008 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0026 0.0012 0.0012"/></geometry>
    </collision>
    <collision name="fine/part34">
      <origin xyz="-0.00465 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0067 0.0186 0.0012"/></geometry>
    </collision>
    <collision name="fine/part35">
      <origin xyz="-0.03835 0.0082 0" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0034 0.0252"/></geometry>
    </collision>
    <collision name="fine/part36">
      <origin xyz="-0.03615 0.00655 0" rpy="0 0 0"/>
      <geometry><box size="0.0013 0.0067 0.0252"/></geometry>
    </collision>
    <collision name="fine/part37">
      <origin xyz="-0.03835 0.0049 0" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.0034 0.0252"/></geometry>
    </collision>
    <collision name="fine/part38">
      <origin xyz="-0.0339 -0.0058 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0106 0.0174"/></geometry>
    </collision>
    <collision name="fine/part39">
      <origin xyz="-0.0276 0.0098 -0.00025" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0193"/></geometry>
    </collision>
    <collision name="fine/part40">
      <origin xyz="-0.0307 0.0046 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0106 0.0174"/></geometry>
    </collision>
    <collision name="fine/part41">
      <origin xyz="-0.0258 -0.0097 0.00235" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0028 0.0205"/></geometry>
    </collision>
    <collision name="fine/part42">
      <origin xyz="-0.0307 -0.0058 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0106 0.0174"/></geometry>
    </collision>
    <collision name="fine/part43">
      <origin xyz="-0.0339 -0.0006 -0.0091" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.021 0.007"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0307 -0.00545 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0099 0.0002"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.0323 -0.011 -0.00515" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.0002 0.0011"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.0276 0.0007 0.01095" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0184 0.0033"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0276 -0.0016 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0138 0.0002"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.02355 -0.0032 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0054 0.0002"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.0276 -0.0097 -0.01175" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0028 0.0017"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.02355 0.0085 0.01185" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0015"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.02125 -0.0006 0" rpy="0 0 0"/>
      <geometry><box size="0.0011 0.021 0.0252"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.0258 -0.001 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.015 0.0002"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.0307 -0.0107 -0.0091" rpy="0 0 0"/>
      <geometry><box size="0.0034 0.0008 0.007"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.0276 0.00755 -0.01185" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0047 0.0015"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0276 -0.0097 0.0052" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0028 0.0148"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="-0.02355 0.002 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0054 0.0002"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="-0.0258 -0.001 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.015 0.0002"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.02355 0.0059 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0002"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="-0.0258 0.0081 0.0118" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0036 0.0016"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.0276 0.0098 -0.0105" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0014"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="-0.0258 0.0081 -0.01175" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0036 0.0017"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="-0.0258 0.0098 0.00005" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0002 0.0221"/></geometry>
    </collision>
    <collision name="fine/part63">
      <origin xyz="-0.02355 0.002 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0054 0.0002"/></geometry>
    </collision>
    <collision name="fine/part64">
      <origin xyz="-0.0276 -0.011 -0.01065" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0007"/></geometry>
    </collision>
    <collision name="fine/part65">
      <origin xyz="-0.02355 -0.0032 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0054 0.0002"/></geometry>
    </collision>
    <collision name="fine/part66">
      <origin xyz="-0.0258 -0.0097 -0.01015" rpy="0 0 0"/>
      <geometry><box size="0.0008 0.0028 0.0049"/></geometry>
    </collision>
    <collision name="fine/part67">
      <origin xyz="-0.02355 -0.0097 0.0016" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.022"/></geometry>
    </collision>
    <collision name="fine/part68">
      <origin xyz="-0.02355 0.0085 -0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0033"/></geometry>
    </collision>
    <collision name="fine/part69">
      <origin xyz="-0.02355 0.0059 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0002"/></geometry>
    </collision>
    <collision name="fine/part70">
      <origin xyz="-0.0276 -0.011 -0.00535" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0065"/></geometry>
    </collision>
    <collision name="fine/part71">
      <origin xyz="-0.0276 -0.011 -0.01015" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0007"/></geometry>
    </collision>
    <collision name="fine/part72">
      <origin xyz="-0.0276 -0.011 -0.0096" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0006"/></geometry>
    </collision>
    <collision name="fine/part73">
      <origin xyz="-0.02355 -0.0097 -0.01095" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0033"/></geometry>
    </collision>
    <collision name="fine/part74">
      <origin xyz="-0.02355 -0.0071 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0002"/></geometry>
    </collision>
    <collision name="fine/part75">
      <origin xyz="-0.02355 -0.0071 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0028 0.0002"/></geometry>
    </collision>
    <collision name="fine/part76">
      <origin xyz="-0.02355 0.0098 -0.0087" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0014"/></geometry>
    </collision>
    <collision name="fine/part77">
      <origin xyz="-0.0276 -0.011 -0.0092" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0006"/></geometry>
    </collision>
    <collision name="fine/part78">
      <origin xyz="-0.0276 -0.011 -0.0087" rpy="0 0 0"/>
      <geometry><box size="0.003 0.0002 0.0006"/></geometry>
    </collision>
    <collision name="fine/part79">
      <origin xyz="-0.02355 0.0098 -0.0075" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0014"/></geometry>
    </collision>
    <collision name="fine/part80">
      <origin xyz="-0.02355 0.0098 -0.00635" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0013"/></geometry>
    </collision>
    <collision name="fine/part81">
      <origin xyz="-0.02355 0.0098 -0.0052" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0012"/></geometry>
    </collision>
    <collision name="fine/part82">
      <origin xyz="-0.02355 0.0098 -0.0042" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0012"/></geometry>
    </collision>
    <collision name="fine/part83">
      <origin xyz="-0.02355 0.0098 -0.00325" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0011"/></geometry>
    </collision>
    <collision name="fine/part84">
      <origin xyz="-0.02355 0.0098 -0.0024" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.001"/></geometry>
    </collision>
    <collision name="fine/part85">
      <origin xyz="-0.02355 0.0098 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.001"/></geometry>
    </collision>
    <collision name="fine/part86">
      <origin xyz="-0.02355 0.0098 -0.00075" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0009"/></geometry>
    </collision>
    <collision name="fine/part87">
      <origin xyz="-0.02355 0.0098 0" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0008"/></geometry>
    </collision>
    <collision name="fine/part88">
      <origin xyz="-0.02355 0.0098 0.0007" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0008"/></geometry>
    </collision>
    <collision name="fine/part89">
      <origin xyz="-0.02355 0.0098 0.0061" rpy="0 0 0"/>
      <geometry><box size="0.0039 0.0002 0.0102"/></geometry>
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
      <origin xyz="-0.0042 0.0067 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0056 0.0022 0.0012"/></geometry>
    </collision>
    <collision name="fine/part1">
      <origin xyz="-0.01375 0.00085 0" rpy="0 0 0"/>
      <geometry><box size="0.0037 0.0011 0.0318"/></geometry>
    </collision>
    <collision name="fine/part2">
      <origin xyz="-0.0175 -0.0023 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0016 0.0012"/></geometry>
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
      <origin xyz="0.00265 -0.0024 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0043 0.0124 0.0012"/></geometry>
    </collision>
    <collision name="fine/part6">
      <origin xyz="-0.01725 -0.0012 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.001 0.0012"/></geometry>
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
      <origin xyz="-0.0207 -0.015 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0282"/></geometry>
    </collision>
    <collision name="fine/part10">
      <origin xyz="-0.00195 -0.0004 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0135 0.0164 0.0012"/></geometry>
    </collision>
    <collision name="fine/part11">
      <origin xyz="-0.0138 -0.0055 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.012 0.0012"/></geometry>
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
      <origin xyz="-0.0138 -0.0156 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.005 0.0282"/></geometry>
    </collision>
    <collision name="fine/part16">
      <origin xyz="-0.0166 -0.00025 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.002 0.0013 0.0012"/></geometry>
    </collision>
    <collision name="fine/part17">
      <origin xyz="-0.0175 -0.01585 0" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0045 0.0282"/></geometry>
    </collision>
    <collision name="fine/part18">
      <origin xyz="-0.0287 -0.01555 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0051 0.0282"/></geometry>
    </collision>
    <collision name="fine/part19">
      <origin xyz="-0.0287 -0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0318"/></geometry>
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
      <origin xyz="-0.023 -0.0042 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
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
      <origin xyz="-0.0207 -0.00515 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0039 0.0012"/></geometry>
    </collision>
    <collision name="fine/part26">
      <origin xyz="-0.02585 -0.0064 0" rpy="0 0 0"/>
      <geometry><box size="0.0025 0.0006 0.0318"/></geometry>
    </collision>
    <collision name="fine/part27">
      <origin xyz="-0.01095 -0.0097 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0012"/></geometry>
    </collision>
    <collision name="fine/part28">
      <origin xyz="-0.0207 -0.0099 0.001" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.006 0.0298"/></geometry>
    </collision>
    <collision name="fine/part29">
      <origin xyz="-0.0233 -0.01775 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0007 0.0282"/></geometry>
    </collision>
    <collision name="fine/part30">
      <origin xyz="-0.0175 -0.012 -0.0011" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0002 0.026"/></geometry>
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
      <origin xyz="-0.026 -0.0089 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0046 0.0318"/></geometry>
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
      <origin xyz="-0.0207 -0.017 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0022 0.0282"/></geometry>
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
      <origin xyz="-0.026 -0.01485 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0035 0.0282"/></geometry>
    </collision>
    <collision name="fine/part44">
      <origin xyz="-0.0287 -0.0119 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0026 0.0318"/></geometry>
    </collision>
    <collision name="fine/part45">
      <origin xyz="-0.026 -0.01725 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0017 0.0282"/></geometry>
    </collision>
    <collision name="fine/part46">
      <origin xyz="-0.0138 -0.0063 0.0152" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0136 0.0014"/></geometry>
    </collision>
    <collision name="fine/part47">
      <origin xyz="-0.0207 -0.01305 0" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0005 0.0318"/></geometry>
    </collision>
    <collision name="fine/part48">
      <origin xyz="-0.0207 -0.00515 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.0039 0.0012"/></geometry>
    </collision>
    <collision name="fine/part49">
      <origin xyz="-0.023 -0.0042 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0022 0.0014 0.0012"/></geometry>
    </collision>
    <collision name="fine/part50">
      <origin xyz="-0.0138 -0.01255 0.0053" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0013 0.0186"/></geometry>
    </collision>
    <collision name="fine/part51">
      <origin xyz="-0.0175 -0.00795 -0.01495" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0101 0.0019"/></geometry>
    </collision>
    <collision name="fine/part52">
      <origin xyz="-0.0207 -0.0099 -0.01485" rpy="0 0 0"/>
      <geometry><box size="0.0028 0.006 0.0021"/></geometry>
    </collision>
    <collision name="fine/part53">
      <origin xyz="-0.0175 -0.0023 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0016 0.0012"/></geometry>
    </collision>
    <collision name="fine/part54">
      <origin xyz="-0.01095 -0.0097 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0024 0.0012"/></geometry>
    </collision>
    <collision name="fine/part55">
      <origin xyz="-0.0138 -0.0123 -0.0099" rpy="0 0 0"/>
      <geometry><box size="0.0038 0.0018 0.012"/></geometry>
    </collision>
    <collision name="fine/part56">
      <origin xyz="0.01075 -0.0065 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0042 0.0012"/></geometry>
    </collision>
    <collision name="fine/part57">
      <origin xyz="0.00675 -0.0045 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part58">
      <origin xyz="-0.00405 -0.0014 0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0093 0.0144 0.0012"/></geometry>
    </collision>
    <collision name="fine/part59">
      <origin xyz="0.00675 -0.0045 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0041 0.0082 0.0012"/></geometry>
    </collision>
    <collision name="fine/part60">
      <origin xyz="-0.01725 -0.0012 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0033 0.001 0.0012"/></geometry>
    </collision>
    <collision name="fine/part61">
      <origin xyz="0.00975 -0.0065 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0042 0.0012"/></geometry>
    </collision>
    <collision name="fine/part62">
      <origin xyz="0.01175 -0.0075 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.0021 0.0022 0.0012"/></geometry>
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
