<?xml version="1.0"?>
<!-- Franka Emika Panda arm and hand, written for lwm from the joint table of franka_description
     (panda_arm.xacro, hand.xacro; docs/robots.md, "Panda and Sawyer kinematics"): joint origins,
     limits, the flange at 0.107 m, the hand yawed by -pi/4, fingers 0..0.04 m each (0.04 = open) at
     0.0584 m, and the tool centre point "panda_hand_tcp" at 0.1034 m on the hand. Masses are close
     to Franka's published link masses; inertias are those of the primitive collision shapes at
     uniform density. A cylinder collision named "capsule..." is read by lwm as a capsule.
     <contact><lateral_friction> sets finger friction (the PyBullet convention). -->
<robot name="panda">
  <link name="panda_link0">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="3"/>
      <inertia ixx="3.2536e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="3.2536e-02" iyz="0.0000e+00" izz="1.1239e-02"/>
    </inertial>
    <collision name="capsule_link0">
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 -0.065"/>
      <mass value="2.74"/>
      <inertia ixx="1.6428e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.6428e-02" iyz="0.0000e+00" izz="7.0361e-03"/>
    </inertial>
    <collision name="capsule_link1">
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.13"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.1 0"/>
      <mass value="2.74"/>
      <inertia ixx="2.3520e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="6.2858e-03" iyz="3.8267e-18" izz="2.3520e-02"/>
    </inertial>
    <collision name="capsule_link2">
      <origin xyz="0 -0.1 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 -0.06"/>
      <mass value="2.38"/>
      <inertia ixx="1.1317e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.1317e-02" iyz="0.0000e+00" izz="4.6061e-03"/>
    </inertial>
    <collision name="capsule_link3">
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.04125 0.05 0"/>
      <mass value="2.38"/>
      <inertia ixx="9.0940e-03" ixy="3.6870e-03" ixz="-1.7347e-18" iyy="7.6667e-03" iyz="8.6736e-19" izz="1.2136e-02"/>
    </inertial>
    <collision name="capsule_link4">
      <origin xyz="-0.04125 0.05 0" rpy="-1.5708 -0.6898 0.6898"/>
      <geometry><cylinder radius="0.065" length="0.12964"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 -0.14"/>
      <mass value="2.74"/>
      <inertia ixx="2.6263e-02" ixy="0.0000e+00" ixz="0.0000e+00" iyy="2.6263e-02" iyz="0.0000e+00" izz="4.6854e-03"/>
    </inertial>
    <collision name="capsule_link5">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.044 0 0"/>
      <mass value="1.55"/>
      <inertia ixx="2.1312e-03" ixy="0.0000e+00" ixz="-5.6599e-19" iyy="4.6802e-03" iyz="0.0000e+00" izz="4.6802e-03"/>
    </inertial>
    <collision name="capsule_link6">
      <origin xyz="0.044 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.055" length="0.088"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.54"/>
      <inertia ixx="1.3475e-03" ixy="0.0000e+00" ixz="0.0000e+00" iyy="1.3475e-03" iyz="0.0000e+00" izz="6.1364e-04"/>
    </inertial>
    <collision name="capsule_link7">
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0.03"/>
      <mass value="0.73"/>
      <inertia ixx="2.5854e-03" ixy="0.0000e+00" ixz="0.0000e+00" iyy="3.7108e-04" iyz="0.0000e+00" izz="2.6523e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.06 0.2 0.05"/></geometry>
    </collision>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand_tcp"/>
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0.009 0.03"/>
      <mass value="0.015"/>
      <inertia ixx="3.5300e-06" ixy="0.0000e+00" ixz="0.0000e+00" iyy="3.6250e-06" iyz="0.0000e+00" izz="9.0500e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0.009 0.03"/>
      <geometry><box size="0.02 0.018 0.05"/></geometry>
    </collision>
    <contact><lateral_friction value="2"/></contact>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.2"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 -0.009 0.03"/>
      <mass value="0.015"/>
      <inertia ixx="3.5300e-06" ixy="0.0000e+00" ixz="0.0000e+00" iyy="3.6250e-06" iyz="0.0000e+00" izz="9.0500e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.009 0.03"/>
      <geometry><box size="0.02 0.018 0.05"/></geometry>
    </collision>
    <contact><lateral_friction value="2"/></contact>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="100" velocity="0.2"/>
    <dynamics damping="1.0" friction="0"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
</robot>
