<?xml version="1.0"?>
<robot name="rus6_leg6">
  <material name="base">
    <color rgba="0.55 0.57 0.6 1.0" />
  </material>
  <material name="actuator">
    <color rgba="0.15 0.15 0.18 1.0" />
  </material>
  <material name="link1">
    <color rgba="0.16 0.4 0.8 1.0" />
  </material>
  <material name="link2">
    <color rgba="0.95 0.55 0.1 1.0" />
  </material>
  <material name="joint">
    <color rgba="0.2 0.2 0.22 1.0" />
  </material>
  <material name="platform">
    <color rgba="0.2 0.7 0.35 1.0" />
  </material>
  <material name="constraint">
    <color rgba="0.55 0.35 0.7 1.0" />
  </material>
  <link name="base">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <link name="leg6_bend_a">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.16964600329384885" />
      <inertia ixx="5.230751768227007e-05" ixy="0.0" ixz="0.0" iyy="5.230751768227007e-05" iyz="0.0" izz="3.392920065876977e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.05" />
      </geometry>
      <material name="actuator" />
    </visual>
  </link>
  <joint name="leg6_actuated" type="revolute">
    <origin xyz="0.03344413330799057 -0.1462241086390249 0.0" rpy="1.5707963267948966 0.0 0.22485076753442873" />
    <parent link="base" />
    <child link="leg6_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg6_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_bend_a" />
    <child link="leg6_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_link1">
    <inertial>
      <origin xyz="0.23000000000000004 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.39018580757585236" />
      <inertia ixx="1.9509290378792618e-05" ixy="0.0" ixz="-4.2069812419883375e-19" iyy="0.006890031052110259" iyz="0.0" izz="0.006890031052110259" />
    </inertial>
    <visual>
      <origin xyz="0.23 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.01" length="0.46" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_bend_b" />
    <child link="leg6_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.04632466863277365" />
      <inertia ixx="4.743646067996022e-06" ixy="0.0" ixz="0.0" iyy="4.743646067996022e-06" iyz="0.0" izz="4.743646067996022e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.016" />
      </geometry>
      <material name="joint" />
    </visual>
  </link>
  <joint name="leg6_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_link1" />
    <child link="leg6_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_link2">
    <inertial>
      <origin xyz="0.18 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.14962777490517468" />
      <inertia ixx="3.6658804851767798e-06" ixy="0.0" ixz="-9.883799960457221e-20" iyy="0.0016178129092184748" iyz="0.0" izz="0.0016178129092184748" />
    </inertial>
    <visual>
      <origin xyz="0.18 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.36" />
      </geometry>
      <material name="link2" />
    </visual>
  </link>
  <joint name="leg6_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2636420541364837 -1.150588315067156" />
    <parent link="leg6_cross" />
    <child link="leg6_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_sph_a">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg6_passive_sph1" type="revolute">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_link2" />
    <child link="leg6_sph_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_sph_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg6_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_sph_a" />
    <child link="leg6_sph_b" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_sph_body">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.019543219579451383" />
      <inertia ixx="1.1256894477763997e-06" ixy="0.0" ixz="0.0" iyy="1.1256894477763997e-06" iyz="0.0" izz="1.1256894477763997e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.012" />
      </geometry>
      <material name="joint" />
    </visual>
  </link>
  <joint name="leg6_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_sph_b" />
    <child link="leg6_sph_body" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg6_platform_frame" type="fixed">
    <origin xyz="0.026689124923144056 -0.016958157164256298 -0.0509912886327576" rpy="-1.343311384856718 -0.3745148387941474 -1.0040238360920508" />
    <parent link="leg6_sph_body" />
    <child link="leg6_platform" />
  </joint>
</robot>
