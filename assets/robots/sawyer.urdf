<?xml version="1.0"?>
<!-- Sawyer-like 7-DoF arm with a Meta-World-style two-claw hand, written for lwm.
     Joint origins and limits: Rethink sawyer_description (sawyer_base.urdf.xacro;
     docs/robots.md, "Panda and Sawyer kinematics"), with the full Rethink range of right_j1
     (Meta-World narrows it to [-3.8, -0.5], which costs the far corners of its hand box; see
     docs/robots.md). The hand frame hangs 0.12 m below right_hand as in Meta-World, same axes: z is
     the approach direction. The claws slide along the hand's y axis, 0 = closed, 0.04 = open each,
     so the claw bodies are 0.1 m apart when open. "tcp" is the tool centre point between the pads.
     Collision shapes are primitives; a cylinder collision whose name starts with "capsule" is
     read by lwm as a capsule of that radius and straight length. Inertias are those of the
     collision shapes at uniform density. <contact><lateral_friction> sets pad friction
     (the PyBullet convention). -->
<robot name="sawyer">
  <link name="right_arm_base_link">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="3"/>
      <inertia ixx="9.7000e-03" ixy="0.0000e+00" ixz="0.0000e+00" iyy="9.7000e-03" iyz="0.0000e+00" izz="1.6200e-02"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><box size="0.18 0.18 0.08"/></geometry>
    </collision>
  </link>
  <link name="right_l0">
    <inertial>
      <origin xyz="0.0405 0.025 0.1185"/>
      <mass value="5.3"/>
      <inertia ixx="5.9379e-02" ixy="-3.1279e-03" ixz="-1.4826e-02" iyy="6.2515e-02" iyz="-9.1520e-03" izz="2.1065e-02"/>
    </inertial>
    <collision name="capsule_l0">
      <origin xyz="0.0405 0.025 0.1185" rpy="-0.20792 0.32272 -0.033964"/>
      <geometry><cylinder radius="0.075" length="0.2554"/></geometry>
    </collision>
  </link>
  <joint name="right_j0" type="revolute">
    <parent link="right_arm_base_link"/>
    <child link="right_l0"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0503" upper="3.0503" effort="80" velocity="1.74"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l1">
    <inertial>
      <origin xyz="0 -0.07 0.07125"/>
      <mass value="4.5"/>
      <inertia ixx="3.8576e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="2.4699e-02" iyz="1.4124e-02" izz="2.4199e-02"/>
    </inertial>
    <collision name="capsule_l1">
      <origin xyz="0 -0.07 0.07125" rpy="0.77655 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19977"/></geometry>
    </collision>
  </link>
  <joint name="right_j1" type="revolute">
    <parent link="right_l0"/>
    <child link="right_l1"/>
    <origin xyz="0.081 0.05 0.237" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.8095" upper="2.2736" effort="80" velocity="1.328"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l2">
    <inertial>
      <origin xyz="0 -0.021 0.13"/>
      <mass value="1.7"/>
      <inertia ixx="1.8496e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.8100e-02" iyz="2.4526e-03" izz="3.3136e-03"/>
    </inertial>
    <collision name="capsule_l2">
      <origin xyz="0 -0.021 0.13" rpy="0.16015 0 0"/>
      <geometry><cylinder radius="0.06" length="0.26337"/></geometry>
    </collision>
  </link>
  <joint name="right_j2" type="revolute">
    <parent link="right_l1"/>
    <child link="right_l2"/>
    <origin xyz="0 -0.14 0.1425" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0426" upper="3.0426" effort="40" velocity="1.957"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l3">
    <inertial>
      <origin xyz="0 -0.0625 -0.06325"/>
      <mass value="2.5"/>
      <inertia ixx="1.5336e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="9.5182e-03" iyz="-5.8871e-03" izz="9.3778e-03"/>
    </inertial>
    <collision name="capsule_l3">
      <origin xyz="0 -0.0625 -0.06325" rpy="2.3622 0 0"/>
      <geometry><cylinder radius="0.055" length="0.17784"/></geometry>
    </collision>
  </link>
  <joint name="right_j3" type="revolute">
    <parent link="right_l2"/>
    <child link="right_l3"/>
    <origin xyz="0 -0.042 0.26" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0439" upper="3.0439" effort="40" velocity="1.957"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l4">
    <inertial>
      <origin xyz="0 0.0155 0.1375"/>
      <mass value="1.1"/>
      <inertia ixx="1.1622e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.1493e-02" iyz="-1.1465e-03" izz="1.4509e-03"/>
    </inertial>
    <collision name="capsule_l4">
      <origin xyz="0 0.0155 0.1375" rpy="-0.11225 0 0"/>
      <geometry><cylinder radius="0.05" length="0.27674"/></geometry>
    </collision>
  </link>
  <joint name="right_j4" type="revolute">
    <parent link="right_l3"/>
    <child link="right_l4"/>
    <origin xyz="0 -0.125 -0.1265" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9761" upper="2.9761" effort="9" velocity="3.485"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l5">
    <inertial>
      <origin xyz="0 -0.055 0.05265"/>
      <mass value="1.56"/>
      <inertia ixx="6.7753e-03" ixy="0.0000e+00" ixz="0.0000e+00" iyy="4.0174e-03" iyz="2.6400e-03" izz="4.2481e-03"/>
    </inertial>
    <collision name="capsule_l5">
      <origin xyz="0 -0.055 0.05265" rpy="0.80722 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15228"/></geometry>
    </collision>
  </link>
  <joint name="right_j5" type="revolute">
    <parent link="right_l4"/>
    <child link="right_l5"/>
    <origin xyz="0 0.031 0.275" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9761" upper="2.9761" effort="9" velocity="3.485"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_l6">
    <inertial>
      <origin xyz="0 0 0.01225"/>
      <mass value="0.33"/>
      <inertia ixx="3.0850e-04" ixy="0.0000e+00" ixz="0.0000e+00" iyy="3.0850e-04" iyz="0.0000e+00" izz="2.2782e-04"/>
    </inertial>
    <collision name="capsule_l6">
      <origin xyz="0 0 0.01225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0245"/></geometry>
    </collision>
  </link>
  <joint name="right_j6" type="revolute">
    <parent link="right_l5"/>
    <child link="right_l6"/>
    <origin xyz="0 -0.11 0.1053" rpy="-1.5707963267948966 -0.17453 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.7124" upper="4.7124" effort="9" velocity="4.545"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="right_hand"/>
  <joint name="right_hand" type="fixed">
    <parent link="right_l6"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.0245" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 -0.068602"/>
      <mass value="0.5"/>
      <inertia ixx="1.1426e-03" ixy="0.0000e+00" ixz="0.0000e+00" iyy="7.7866e-04" iyz="0.0000e+00" izz="5.9616e-04"/>
    </inertial>
    <collision name="capsule_wrist">
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.045"/>
      <geometry><box size="0.05 0.13 0.07"/></geometry>
    </collision>
  </link>
  <joint name="hand" type="fixed">
    <parent link="right_hand"/>
    <child link="hand"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="rightclaw">
    <inertial>
      <origin xyz="0 0 0.015"/>
      <mass value="0.05"/>
      <inertia ixx="1.0833e-05" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.2083e-05" iyz="0.0000e+00" izz="2.0833e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
    <contact><lateral_friction value="1"/></contact>
  </link>
  <joint name="r_close" type="prismatic">
    <parent link="hand"/>
    <child link="rightclaw"/>
    <origin xyz="0 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.5"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="rightpad">
    <inertial>
      <origin xyz="0 0.007 0.025"/>
      <mass value="0.01"/>
      <inertia ixx="7.6333e-07" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.0833e-06" iyz="0.0000e+00" izz="3.4667e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0.007 0.025"/>
      <geometry><box size="0.02 0.004 0.03"/></geometry>
    </collision>
    <contact><lateral_friction value="2"/></contact>
  </link>
  <joint name="rightpad" type="fixed">
    <parent link="rightclaw"/>
    <child link="rightpad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leftclaw">
    <inertial>
      <origin xyz="0 0 0.015"/>
      <mass value="0.05"/>
      <inertia ixx="1.0833e-05" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.2083e-05" iyz="0.0000e+00" izz="2.0833e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
    <contact><lateral_friction value="1"/></contact>
  </link>
  <joint name="l_close" type="prismatic">
    <parent link="hand"/>
    <child link="leftclaw"/>
    <origin xyz="0 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.5"/>
    <dynamics damping="1.0" friction="0"/>
    <mimic joint="r_close" multiplier="1" offset="0"/>
  </joint>
  <link name="leftpad">
    <inertial>
      <origin xyz="0 -0.007 0.025"/>
      <mass value="0.01"/>
      <inertia ixx="7.6333e-07" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.0833e-06" iyz="0.0000e+00" izz="3.4667e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.007 0.025"/>
      <geometry><box size="0.02 0.004 0.03"/></geometry>
    </collision>
    <contact><lateral_friction value="2"/></contact>
  </link>
  <joint name="leftpad" type="fixed">
    <parent link="leftclaw"/>
    <child link="leftpad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
  <joint name="tcp" type="fixed">
    <parent link="hand"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
</robot>
