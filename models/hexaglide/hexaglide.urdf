<?xml version="1.0"?>
<robot name="hexaglide">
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
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <mass value="27.56747553525044" />
      <inertia ixx="2.2400871162018925" ixy="0.0" ixz="0.0" iyy="2.2400871162018925" iyz="0.0" izz="4.4797147744781975" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.570087712549569" length="0.01" />
      </geometry>
      <material name="base" />
    </visual>
  </link>
  <link name="leg1_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="-0.45 -0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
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
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="0.0 -0.9049586611061539 0.4254994966964798" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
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
  <joint name="leg1_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="0.7110165782252933 -0.2992007129301067 -0.6363445284363743" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
    <origin xyz="0.546418141452981 0.23509333353215328 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="0.7031752452189963 0.30253719617771546 0.6434406106550401" />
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
    <axis xyz="0.39521719525316246 -0.9185877032576822 0.0" />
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
    <axis xyz="0.5910566327243338 0.25429879345506706 -0.7654960356264878" />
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
    <origin xyz="-0.09641814145298089 0.11490666646784671 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
    <child link="leg1_platform" />
  </joint>
  <link name="leg2_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.45 -0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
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
  <joint name="leg2_passive_u1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body1" />
    <child link="leg2_body2" />
    <axis xyz="0.0 -0.9049586611061539 0.4254994966964798" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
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
  <joint name="leg2_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="0.7110165782252933 0.2992007129301067 0.6363445284363743" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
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
  <joint name="leg2_passive_s1" type="revolute">
    <origin xyz="-0.546418141452981 0.23509333353215328 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="-0.7031752452189963 0.30253719617771546 0.6434406106550401" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body5">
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
  <joint name="leg2_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="0.39521719525316246 0.9185877032576822 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body6">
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
  <joint name="leg2_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_body6" />
    <axis xyz="-0.5910566327243338 0.25429879345506706 -0.7654960356264878" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg2_platform_frame" type="fixed">
    <origin xyz="0.09641814145298092 0.11490666646784668 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body6" />
    <child link="leg2_platform" />
  </joint>
  <link name="leg3_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="-0.45 0.0 0.1" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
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
  <joint name="leg3_passive_u1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="0.0 -0.9431549285191623 0.33235339747024406" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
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
  <joint name="leg3_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.6458792248196733 -0.2537317457153681 -0.7200418238981469" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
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
  <joint name="leg3_passive_s1" type="revolute">
    <origin xyz="0.5013030214988503 0.14095389311788625 0.4" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.7634396026840224 0.21466015472426597 0.6091641741168108" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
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
  <joint name="leg3_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="0.27067869709786496 -0.9626697475964446 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body6">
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
  <joint name="leg3_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="0.5864239217418269 0.1648877649686353 -0.7930441406205483" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg3_platform_frame" type="fixed">
    <origin xyz="-0.05130302149885032 -0.14095389311788625 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_platform" />
  </joint>
  <link name="leg4_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="0.45 0.0 0.1" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg4_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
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
  <joint name="leg4_passive_u1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body1" />
    <child link="leg4_body2" />
    <axis xyz="0.0 -0.9978865377142608 -0.06498044204716649" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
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
  <joint name="leg4_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.7984259715448095 -0.0391242686089263 0.6008204886391141" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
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
  <joint name="leg4_passive_s1" type="revolute">
    <origin xyz="-0.3022788370481688 -0.026047226650039557 0.4" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="-0.602092989464856 -0.0518820725729201 0.7967385283659949" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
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
  <joint name="leg4_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body4" />
    <child link="leg4_body5" />
    <axis xyz="-0.08585139248942557 0.9963079536005053 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body6">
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
  <joint name="leg4_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body5" />
    <child link="leg4_body6" />
    <axis xyz="-0.7937969327510025 -0.06840111211019635 -0.6043241823865639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg4_platform_frame" type="fixed">
    <origin xyz="-0.1477211629518312 0.026047226650039557 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
    <child link="leg4_platform" />
  </joint>
  <link name="leg5_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_slide" type="prismatic">
    <origin xyz="-0.45 0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg5_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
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
  <joint name="leg5_passive_u1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body1" />
    <child link="leg5_body2" />
    <axis xyz="0.0 -0.7991958211253215 -0.6010707441689565" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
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
  <joint name="leg5_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.900410104894066 0.2614910886237329 -0.34768384140628705" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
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
  <joint name="leg5_passive_s1" type="revolute">
    <origin xyz="0.3022788370481688 -0.37604722665003953 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body3" />
    <child link="leg5_body4" />
    <axis xyz="0.4350421163573213 -0.5412101718059245 0.71960399313035" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body5">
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
  <joint name="leg5_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body4" />
    <child link="leg5_body5" />
    <axis xyz="-0.779409716547031 -0.6265145598883374 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body6">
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
  <joint name="leg5_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body5" />
    <child link="leg5_body6" />
    <axis xyz="0.4508423790499512 -0.5608663443118376 -0.6943846866621234" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg5_platform_frame" type="fixed">
    <origin xyz="0.1477211629518312 0.02604722665003957 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body6" />
    <child link="leg5_platform" />
  </joint>
  <link name="leg6_body1">
    <inertial>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="2.54575033692832e-07" ixy="0.0" ixz="-2.5344120930947877e-23" iyy="6.684759388124704e-07" iyz="0.0" izz="6.684759388124704e-07" />
    </inertial>
    <visual>
      <origin xyz="0.037500000000000006 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="0.45 0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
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
  <joint name="leg6_passive_u1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body1" />
    <child link="leg6_body2" />
    <axis xyz="0.0 -0.9226092997245889 -0.385735764561317" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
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
  <joint name="leg6_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.7340944411819955 -0.26193286232584845 0.6264954325926743" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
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
  <joint name="leg6_passive_s1" type="revolute">
    <origin xyz="-0.5013030214988503 -0.20904610688211372 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="-0.6790473852579758 -0.28316648052954974 0.6772823583106342" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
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
  <joint name="leg6_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body4" />
    <child link="leg6_body5" />
    <axis xyz="-0.38488182204117344 0.9229658623493432 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body6">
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
  <joint name="leg6_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body5" />
    <child link="leg6_body6" />
    <axis xyz="-0.6251084958921714 -0.2606736681029398 -0.7357231864778938" />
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
    <origin xyz="0.051303021498850306 -0.14095389311788625 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_platform" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9085175370557994" />
      <inertia ixx="0.010751315458747671" ixy="0.0" ixz="0.0" iyy="0.010751315458747671" iyz="0.0" izz="0.02147082229187774" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.15" length="0.01" />
      </geometry>
      <material name="platform" />
    </visual>
  </link>
  <joint name="platform_frame" type="fixed">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_platform" />
    <child link="platform" />
  </joint>
</robot>
