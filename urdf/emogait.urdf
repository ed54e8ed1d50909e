<?xml version="1.0"?>
<robot name="emogait_quadruped">
  <material name="body"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="FL"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="FR"><color rgba="0.2 0.7 0.25 1"/></material>
  <material name="HL"><color rgba="0.2 0.4 0.9 1"/></material>
  <material name="HR"><color rgba="0.95 0.6 0.1 1"/></material>
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.011016666666666668" ixy="0" ixz="0" iyy="0.021016666666666666" iyz="0" izz="0.030833333333333334"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.25 0.06"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.25 0.06"/></geometry>
    </collision>
  </link>
  <link name="FL_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FL_j1" type="revolute">
    <parent link="body"/>
    <child link="FL_link1"/>
    <origin xyz="0.175 0.125 0" rpy="-6.123233995736765e-17 -0.7853981633974483 1.3962634015954636"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.0625000000000005e-05" iyz="0" izz="4.656250000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
    </collision>
  </link>
  <joint name="FL_j2" type="revolute">
    <parent link="FL_link1"/>
    <child link="FL_link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link3">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008978666666666668" ixy="0" ixz="0" iyy="0.0008978666666666668" iyz="0" izz="3.2399999999999995e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="FL_j3" type="revolute">
    <parent link="FL_link2"/>
    <child link="FL_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FL_j4" type="revolute">
    <parent link="FL_link3"/>
    <child link="FL_link4"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link5">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008944666666666668" ixy="0" ixz="0" iyy="0.0008944666666666668" iyz="0" izz="2.5600000000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="FL_j5" type="revolute">
    <parent link="FL_link4"/>
    <child link="FL_link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.656250000000001e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FL_j6" type="revolute">
    <parent link="FL_link5"/>
    <child link="FL_link6"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_link7">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.7083333333333336e-05" ixy="0" ixz="0" iyy="3.708333333333334e-05" iyz="0" izz="3.3333333333333335e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
      <material name="FL"/>
    </visual>
    <collision>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FL_j7" type="revolute">
    <parent link="FL_link6"/>
    <child link="FL_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FL_foot"/>
  <joint name="FL_foot_joint" type="fixed">
    <parent link="FL_link7"/>
    <child link="FL_foot"/>
    <origin xyz="0 0.04 -2.4492935982947064e-18" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="FR_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FR_j1" type="revolute">
    <parent link="body"/>
    <child link="FR_link1"/>
    <origin xyz="0.175 -0.125 0" rpy="-6.123233995736765e-17 0.7853981633974483 1.7453292519943295"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.0625000000000005e-05" iyz="0" izz="4.656250000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
    </collision>
  </link>
  <joint name="FR_j2" type="revolute">
    <parent link="FR_link1"/>
    <child link="FR_link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link3">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008978666666666668" ixy="0" ixz="0" iyy="0.0008978666666666668" iyz="0" izz="3.2399999999999995e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="FR_j3" type="revolute">
    <parent link="FR_link2"/>
    <child link="FR_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FR_j4" type="revolute">
    <parent link="FR_link3"/>
    <child link="FR_link4"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link5">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008944666666666668" ixy="0" ixz="0" iyy="0.0008944666666666668" iyz="0" izz="2.5600000000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="FR_j5" type="revolute">
    <parent link="FR_link4"/>
    <child link="FR_link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.656250000000001e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FR_j6" type="revolute">
    <parent link="FR_link5"/>
    <child link="FR_link6"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_link7">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.7083333333333336e-05" ixy="0" ixz="0" iyy="3.708333333333334e-05" iyz="0" izz="3.3333333333333335e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
      <material name="FR"/>
    </visual>
    <collision>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
    </collision>
  </link>
  <joint name="FR_j7" type="revolute">
    <parent link="FR_link6"/>
    <child link="FR_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="FR_foot"/>
  <joint name="FR_foot_joint" type="fixed">
    <parent link="FR_link7"/>
    <child link="FR_foot"/>
    <origin xyz="0 0.04 -2.4492935982947064e-18" rpy="-1.5707963267948966 0 3.141592653589793"/>
  </joint>
  <link name="HL_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HL_j1" type="revolute">
    <parent link="body"/>
    <child link="HL_link1"/>
    <origin xyz="-0.175 0.125 0" rpy="-6.123233995736765e-17 -0.7853981633974483 -1.7453292519943295"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.0625000000000005e-05" iyz="0" izz="4.656250000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
    </collision>
  </link>
  <joint name="HL_j2" type="revolute">
    <parent link="HL_link1"/>
    <child link="HL_link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link3">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008978666666666668" ixy="0" ixz="0" iyy="0.0008978666666666668" iyz="0" izz="3.2399999999999995e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="HL_j3" type="revolute">
    <parent link="HL_link2"/>
    <child link="HL_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HL_j4" type="revolute">
    <parent link="HL_link3"/>
    <child link="HL_link4"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link5">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008944666666666668" ixy="0" ixz="0" iyy="0.0008944666666666668" iyz="0" izz="2.5600000000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="HL_j5" type="revolute">
    <parent link="HL_link4"/>
    <child link="HL_link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.656250000000001e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HL_j6" type="revolute">
    <parent link="HL_link5"/>
    <child link="HL_link6"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_link7">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.7083333333333336e-05" ixy="0" ixz="0" iyy="3.708333333333334e-05" iyz="0" izz="3.3333333333333335e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
      <material name="HL"/>
    </visual>
    <collision>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HL_j7" type="revolute">
    <parent link="HL_link6"/>
    <child link="HL_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HL_foot"/>
  <joint name="HL_foot_joint" type="fixed">
    <parent link="HL_link7"/>
    <child link="HL_foot"/>
    <origin xyz="0 0.04 -2.4492935982947064e-18" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="HR_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HR_j1" type="revolute">
    <parent link="body"/>
    <child link="HR_link1"/>
    <origin xyz="-0.175 -0.125 0" rpy="-6.123233995736765e-17 0.7853981633974483 -1.3962634015954638"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.0625000000000005e-05" iyz="0" izz="4.656250000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.05 0.045"/></geometry>
    </collision>
  </link>
  <joint name="HR_j2" type="revolute">
    <parent link="HR_link1"/>
    <child link="HR_link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link3">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008978666666666668" ixy="0" ixz="0" iyy="0.0008978666666666668" iyz="0" izz="3.2399999999999995e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="HR_j3" type="revolute">
    <parent link="HR_link2"/>
    <child link="HR_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="4.656250000000001e-05" ixy="0" ixz="0" iyy="5.65625e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.035 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HR_j4" type="revolute">
    <parent link="HR_link3"/>
    <child link="HR_link4"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link5">
    <inertial>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0008944666666666668" ixy="0" ixz="0" iyy="0.0008944666666666668" iyz="0" izz="2.5600000000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.23"/></geometry>
    </collision>
  </link>
  <joint name="HR_j5" type="revolute">
    <parent link="HR_link4"/>
    <child link="HR_link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.65625e-05" ixy="0" ixz="0" iyy="4.656250000000001e-05" iyz="0" izz="4.0625000000000005e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.035 0.045 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HR_j6" type="revolute">
    <parent link="HR_link5"/>
    <child link="HR_link6"/>
    <origin xyz="0 0 0.23" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_link7">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.7083333333333336e-05" ixy="0" ixz="0" iyy="3.708333333333334e-05" iyz="0" izz="3.3333333333333335e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
      <material name="HR"/>
    </visual>
    <collision>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.05"/></geometry>
    </collision>
  </link>
  <joint name="HR_j7" type="revolute">
    <parent link="HR_link6"/>
    <child link="HR_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="6.0" velocity="6.6"/>
  </joint>
  <link name="HR_foot"/>
  <joint name="HR_foot_joint" type="fixed">
    <parent link="HR_link7"/>
    <child link="HR_foot"/>
    <origin xyz="0 0.04 -2.4492935982947064e-18" rpy="-1.5707963267948966 0 3.141592653589793"/>
  </joint>
</robot>
