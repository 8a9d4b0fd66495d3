<?xml version="1.0"?>
<robot name="exechon_leg3">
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
  <link name="leg3_body1">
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
    <origin xyz="0.0 0.4 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="0.0 -0.447213595499958 0.8944271909999159" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg3_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="0.0 -0.0009348433747891484 0.0018696867495782963" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.174620104828465e-05" ixy="-4.986111155536273e-25" ixz="9.972222311072544e-25" iyy="2.7122894489594467e-05" iyz="9.246613117380365e-06" izz="1.3252974813523921e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 -0.07511180339887501 0.15022360679775" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.0 0.8944271909999159 0.447213595499958" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="0.00019999999999999998 -6.708203932499369e-05 0.00013416407864998736" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.410760798532602e-08" ixy="-1.3940744833750355e-11" ixz="2.7881489667503204e-11" iyy="4.389289213572493e-08" iyz="-9.791613880947428e-10" izz="4.5361634217867054e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 -0.0003354101966249685 0.0006708203932499369" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00025 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_tx" type="prismatic">
    <origin xyz="0.0 -0.07500000000000001 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.0 -0.447213595499958 0.8944271909999159" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
    <inertial>
      <origin xyz="0.00015 0.00017888543819998315 8.944271909999159e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.585121491191442e-08" ixy="2.7881489667502645e-11" ixz="1.3940744833751479e-11" iyy="7.596674867659633e-08" iyz="1.6281718617459387e-08" izz="5.1544170750407256e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00075 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00022360679774997898 0.0001118033988749895" rpy="0.0 1.1071487177940904 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body6">
    <inertial>
      <origin xyz="0.0 0.0006708203932499369 0.0003354101966249685" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2449371536791968e-25" ixz="6.224685768395986e-26" iyy="4.583216507946121e-09" iyz="1.0165683318210366e-09" izz="3.058364010214567e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006708203932499369 0.0003354101966249685" rpy="0.0 1.1071487177940904 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="0.0 0.8944271909999159 0.447213595499958" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body7">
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
  <joint name="leg3_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_body7" />
    <axis xyz="0.0 -0.447213595499958 0.8944271909999159" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body8">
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
  <joint name="leg3_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="0.0 2.3424775555892437e-18 -4.684955111178487e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.303625227470008" />
      <inertia ixx="0.03137793256774997" ixy="6.368721124358144e-20" ixz="-1.2737442248716286e-19" iyy="0.02551055871024105" iyz="0.011734747715017832" izz="0.007908437137714308" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 1.3877787807814457e-17 -2.7755575615628914e-17" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.3354101966249684" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="0.0 0.8944271909999159 0.447213595499958" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="0.0 -0.22500066271499788 0.45000132542999566" rpy="0.0 0.0 0.0" />
      <mass value="0.14023871375364308" />
      <inertia ixx="0.0013086933703757772" ixy="1.598404559515836e-20" ixz="-3.1968091190316714e-20" iyy="0.0010476540855996318" iyz="0.0005220785695522908" izz="0.000264536231271196" />
    </inertial>
    <visual>
      <origin xyz="0.0 -0.22499999999999998 0.4499999999999999" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.3354101966249684" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 -0.22511180339887502 0.4502236067977499" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.07500000000000001 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="0.0 -0.447213595499958 0.8944271909999159" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="0.00019999999999999998 -6.708203932499368e-05 0.00013416407864998736" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.410760798532602e-08" ixy="-1.3940744833750355e-11" ixz="2.7881489667503204e-11" iyy="4.389289213572493e-08" iyz="-9.791613880947428e-10" izz="4.5361634217867054e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 -0.00033541019662496844 0.0006708203932499369" rpy="0.0 0.46364760900080615 -1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00025 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="0.0 -0.22500000000000003 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body10" />
    <child link="leg3_body11" />
    <axis xyz="0.0 -0.4472135954999579 0.8944271909999159" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="0.00015 0.00017888543819998315 8.944271909999158e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.585121491191442e-08" ixy="2.7881489667502645e-11" ixz="1.3940744833751477e-11" iyy="7.596674867659633e-08" iyz="1.6281718617459387e-08" izz="5.1544170750407256e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00075 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00022360679774997898 0.00011180339887498949" rpy="0.0 1.1071487177940904 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body11" />
    <child link="leg3_body12" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body13">
    <inertial>
      <origin xyz="0.0 0.0006708203932499369 0.00033541019662496844" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2449371536791968e-25" ixz="6.224685768395986e-26" iyy="4.583216507946121e-09" iyz="1.0165683318210366e-09" izz="3.058364010214567e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006708203932499369 0.00033541019662496844" rpy="0.0 1.1071487177940904 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body12" />
    <child link="leg3_body13" />
    <axis xyz="0.0 0.8944271909999159 0.4472135954999579" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body14">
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
  <joint name="leg3_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body13" />
    <child link="leg3_body14" />
    <axis xyz="0.0 -0.4472135954999579 0.8944271909999159" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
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
  <joint name="leg3_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body14" />
    <child link="leg3_body15" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body16">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.7459954341199952" />
      <inertia ixx="0.02612282939521945" ixy="0.0" ixz="0.0" iyy="0.021295546628266975" iyz="0.009654565533904943" izz="0.006813698327409561" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="0.0 0.8944271909999159 0.4472135954999579" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body17">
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
  <joint name="leg3_passive_r" type="revolute">
    <origin xyz="0.0 -0.07499999999999998 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body16" />
    <child link="leg3_body17" />
    <axis xyz="1.0 0.0 0.0" />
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
    <origin xyz="0.0 -0.1 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body17" />
    <child link="leg3_platform" />
  </joint>
</robot>
