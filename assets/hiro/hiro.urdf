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
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0669" length="0.2358"/></geometry>
    </collision>
  </link>
  <link name="CHEST_JOINT0_Link">
    <collision name="neck">
      <origin xyz="0 0 0.2441" rpy="0 0 0"/>
      <geometry><box size="0.1326 0.3027 0.0351"/></geometry>
    </collision>
    <collision name="lower_torso">
      <origin xyz="-0.0291 0 0.2795" rpy="0 0 0"/>
      <geometry><box size="0.2098 0.3237 0.0448"/></geometry>
    </collision>
    <collision name="middle_torso">
      <origin xyz="-0.0348 0 0.3263" rpy="0 0 0"/>
      <geometry><box size="0.2181 0.3451 0.0533"/></geometry>
    </collision>
    <collision name="upper_torso">
      <origin xyz="-0.0521 0 0.4096" rpy="0 0 0"/>
      <geometry><box size="0.2756 0.2266 0.1251"/></geometry>
    </collision>
    <collision name="shoulders">
      <origin xyz="-0.0504 0 0.512" rpy="0 0 0"/>
      <geometry><box size="0.2768 0.4515 0.0902"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT0_Link">
    <collision>
      <origin xyz="-0.0125 0.007 -0.0023" rpy="0 0 0"/>
      <geometry><box size="0.0892 0.0782 0.0567"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT1_Link">
    <collision>
      <origin xyz="-0.0094 0 0.0912" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.1183" length="0.0381"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT0_Link">
    <collision>
      <origin xyz="-0.0014 0.0074 0.0166" rpy="0 0 0"/>
      <geometry><box size="0.093 0.1 0.1623"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT1_Link">
    <collision name="shoulder">
      <origin xyz="-0.0067 0.095 -0.0171" rpy="1.5707963267948966 0 0"/>
      <geometry><capsule radius="0.0615" length="0.0696"/></geometry>
    </collision>
    <collision name="upper_arm">
      <origin xyz="-0.0231 0.1197 -0.1781" rpy="0 0 0"/>
      <geometry><box size="0.1221 0.1458 0.2201"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT2_Link">
    <collision>
      <origin xyz="-0.017 0.0214 -0.0591" rpy="0 0 0"/>
      <geometry><box size="0.1101 0.1311 0.194"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT3_Link">
    <collision>
      <origin xyz="0 0.0133 -0.1991" rpy="0 0 0"/>
      <geometry><box size="0.0782 0.1058 0.1244"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT4_Link">
    <collision>
      <origin xyz="-0.0038 0.0224 -0.0459" rpy="0 0 0"/>
      <geometry><box size="0.0808 0.104 0.1469"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT5_Link">
    <collision>
      <origin xyz="-0.0048 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.074 0.0919 0.0809"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT0_Link">
    <collision>
      <origin xyz="-0.0014 -0.0074 0.0166" rpy="0 0 0"/>
      <geometry><box size="0.093 0.1 0.1623"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT1_Link">
    <collision name="shoulder">
      <origin xyz="-0.0067 -0.095 -0.0171" rpy="1.5707963267948966 0 0"/>
      <geometry><capsule radius="0.0615" length="0.0696"/></geometry>
    </collision>
    <collision name="upper_arm">
      <origin xyz="-0.0231 -0.1197 -0.1781" rpy="0 0 0"/>
      <geometry><box size="0.1221 0.1458 0.2201"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT2_Link">
    <collision>
      <origin xyz="-0.017 -0.0214 -0.0591" rpy="0 0 0"/>
      <geometry><box size="0.1101 0.1311 0.194"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT3_Link">
    <collision>
      <origin xyz="0 -0.0133 -0.1991" rpy="0 0 0"/>
      <geometry><box size="0.0782 0.1058 0.1244"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT4_Link">
    <collision>
      <origin xyz="-0.0038 -0.0224 -0.0459" rpy="0 0 0"/>
      <geometry><box size="0.0808 0.104 0.1469"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT5_Link">
    <collision>
      <origin xyz="-0.0048 0 -0.0153" rpy="0 0 0"/>
      <geometry><box size="0.074 0.0919 0.0809"/></geometry>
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
