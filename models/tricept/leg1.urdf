<?xml version="1.0"?>
<robot name="tricept_leg1">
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
  <link name="leg1_body1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.06595836608064841" />
      <inertia ixx="8.548204244052034e-06" ixy="0.0" ixz="0.0" iyy="8.548204244052034e-06" iyz="0.0" izz="8.548204244052034e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_u1" type="revolute">
    <origin xyz="2.143131898507868e-17 0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="1.0 -6.123233995736766e-17 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-3.214450465824252e-18 -0.05249595994636621 0.18259464329170855" rpy="0.0 0.0 0.0" />
      <mass value="0.7579088114778773" />
      <inertia ixx="0.012638872128657188" ixy="-1.344082253397678e-19" ixz="4.675068707470184e-19" iyy="0.01167977712778776" iyz="0.0033359826117197473" izz="0.001035454348762407" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.52085954754864e-18 -0.0575 0.2" rpy="0.0 0.2799498225237909 -1.5707963267948968" />
      <geometry>
        <cylinder radius="0.014" length="0.4162030754331352" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="5.884852234082533e-17 0.9610693039298835 0.2763074248798415" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="-1.0562578642645921e-17 -0.17250000000000001 0.6000000000000001" rpy="0.0 0.0 0.0" />
      <mass value="0.1729876113493072" />
      <inertia ixx="0.0024992673462376747" ixy="-3.063232093229272e-20" ixz="1.065472032427573e-19" iyy="0.0023087823671320558" iyz="0.0006625564490630237" izz="0.00019472317558367718" />
    </inertial>
    <visual>
      <origin xyz="-1.0562578642645921e-17 -0.17250000000000001 0.6000000000000001" rpy="0.0 0.2799498225237909 -1.5707963267948968" />
      <geometry>
        <cylinder radius="0.007" length="0.4162030754331352" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-1.691895017298728e-17 -0.2763074248798415 0.9610693039298835" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.06595836608064841" />
      <inertia ixx="8.548204244052034e-06" ixy="0.0" ixz="0.0" iyy="8.548204244052034e-06" iyz="0.0" izz="8.548204244052034e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_s1" type="revolute">
    <origin xyz="-1.408343819019456e-17 -0.22999999999999998 0.8" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="-1.691895017298728e-17 -0.2763074248798415 0.9610693039298835" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.06595836608064841" />
      <inertia ixx="8.548204244052034e-06" ixy="0.0" ixz="0.0" iyy="8.548204244052034e-06" iyz="0.0" izz="8.548204244052034e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="1.0 -6.123233995736766e-17 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body6">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.06595836608064841" />
      <inertia ixx="8.548204244052034e-06" ixy="0.0" ixz="0.0" iyy="8.548204244052034e-06" iyz="0.0" izz="8.548204244052034e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_body6" />
    <axis xyz="5.884852234082533e-17 0.9610693039298835 0.2763074248798415" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg1_platform_frame" type="fixed">
    <origin xyz="-7.347880794884118e-18 -0.12 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
    <child link="leg1_platform" />
  </joint>
</robot>
