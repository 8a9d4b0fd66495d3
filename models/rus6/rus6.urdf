<?xml version="1.0"?>
<robot name="rus6">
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
      <mass value="1.9085175370557994" />
      <inertia ixx="0.010751315458747671" ixy="0.0" ixz="0.0" iyy="0.010751315458747671" iyz="0.0" izz="0.02147082229187774" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.15" length="0.01" />
      </geometry>
      <material name="base" />
    </visual>
  </link>
  <link name="leg1_bend_a">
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
  <joint name="leg1_actuated" type="revolute">
    <origin xyz="0.10991172607313579 -0.10207552337178566 0.0" rpy="1.5707963267948966 0.0 0.8223467836621682" />
    <parent link="base" />
    <child link="leg1_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg1_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_bend_a" />
    <child link="leg1_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_link1">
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
  <joint name="leg1_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_bend_b" />
    <child link="leg1_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_cross">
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
  <joint name="leg1_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_link1" />
    <child link="leg1_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_link2">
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
  <joint name="leg1_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2636420541364837 -1.1505883150671554" />
    <parent link="leg1_cross" />
    <child link="leg1_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_sph_a">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg1_passive_sph1" type="revolute">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_link2" />
    <child link="leg1_sph_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_sph_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg1_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_sph_a" />
    <child link="leg1_sph_b" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_sph_body">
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
  <joint name="leg1_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_sph_b" />
    <child link="leg1_sph_body" />
    <axis xyz="1.0 0.0 0.0" />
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
    <origin xyz="0.0016042840864860762 0.016153666183861735 -0.05776231765944133" rpy="-1.2128560740312853 -0.963452786373814 -1.1551648025549657" />
    <parent link="leg1_sph_body" />
    <child link="leg1_platform" />
  </joint>
  <link name="leg2_bend_a">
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
  <joint name="leg2_actuated" type="revolute">
    <origin xyz="0.10991172607313579 0.10207552337178566 0.0" rpy="1.5707963267948966 0.0 2.319245869927625" />
    <parent link="base" />
    <child link="leg2_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg2_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_bend_a" />
    <child link="leg2_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_link1">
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
  <joint name="leg2_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_bend_b" />
    <child link="leg2_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_cross">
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
  <joint name="leg2_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_link1" />
    <child link="leg2_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_link2">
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
  <joint name="leg2_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.26364205413648356 -1.1505883150671559" />
    <parent link="leg2_cross" />
    <child link="leg2_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_sph_centre">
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
  <joint name="leg2_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_link2" />
    <child link="leg2_sph_centre" />
  </joint>
  <link name="leg3_bend_a">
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
  <joint name="leg3_actuated" type="revolute">
    <origin xyz="0.0334441333079907 0.14622410863902485 0.0" rpy="1.5707963267948966 0.0 2.9167418860553638" />
    <parent link="base" />
    <child link="leg3_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg3_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_bend_a" />
    <child link="leg3_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_link1">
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
  <joint name="leg3_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_bend_b" />
    <child link="leg3_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_cross">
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
  <joint name="leg3_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_link1" />
    <child link="leg3_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_link2">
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
  <joint name="leg3_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2636420541364836 -1.1505883150671556" />
    <parent link="leg3_cross" />
    <child link="leg3_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_sph_centre">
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
  <joint name="leg3_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_link2" />
    <child link="leg3_sph_centre" />
  </joint>
  <link name="leg4_bend_a">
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
  <joint name="leg4_actuated" type="revolute">
    <origin xyz="-0.14335585938112647 0.04414858526723923 0.0" rpy="1.5707963267948966 0.0 -1.8695443348587661" />
    <parent link="base" />
    <child link="leg4_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg4_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_bend_a" />
    <child link="leg4_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_link1">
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
  <joint name="leg4_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_bend_b" />
    <child link="leg4_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_cross">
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
  <joint name="leg4_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_link1" />
    <child link="leg4_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_link2">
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
  <joint name="leg4_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2636420541364836 -1.1505883150671559" />
    <parent link="leg4_cross" />
    <child link="leg4_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_sph_centre">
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
  <joint name="leg4_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_link2" />
    <child link="leg4_sph_centre" />
  </joint>
  <link name="leg5_bend_a">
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
  <joint name="leg5_actuated" type="revolute">
    <origin xyz="-0.1433558593811265 -0.04414858526723919 0.0" rpy="1.5707963267948966 0.0 -1.2720483187310274" />
    <parent link="base" />
    <child link="leg5_bend_a" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_bend_b">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg5_virtual_inplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_bend_a" />
    <child link="leg5_bend_b" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_link1">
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
  <joint name="leg5_virtual_outofplane" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_bend_b" />
    <child link="leg5_link1" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_cross">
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
  <joint name="leg5_passive_hooke1" type="revolute">
    <origin xyz="0.46 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_link1" />
    <child link="leg5_cross" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_link2">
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
  <joint name="leg5_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.2636420541364837 -1.1505883150671554" />
    <parent link="leg5_cross" />
    <child link="leg5_link2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_sph_centre">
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
  <joint name="leg5_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_link2" />
    <child link="leg5_sph_centre" />
  </joint>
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
  <link name="leg6_sph_centre">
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
  <joint name="leg6_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_link2" />
    <child link="leg6_sph_centre" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 0.0 0.0" />
      <mass value="0.3053628059289279" />
      <inertia ixx="0.0002773712153854428" ixy="0.0" ixz="0.0" iyy="0.0002773712153854428" iyz="0.0" izz="0.0005496530506720702" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.06" length="0.01" />
      </geometry>
      <material name="platform" />
    </visual>
  </link>
  <joint name="platform_frame" type="fixed">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_platform" />
    <child link="platform" />
  </joint>
  <link name="platform_anchor_1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_1_frame" type="fixed">
    <origin xyz="0.05549667495391694 -0.022806119114379977 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_1" />
  </joint>
  <link name="platform_anchor_2">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_2_frame" type="fixed">
    <origin xyz="0.05549667495391694 0.022806119114379977 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_2" />
  </joint>
  <link name="platform_anchor_3">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_3_frame" type="fixed">
    <origin xyz="-0.007997658962171536 0.059464589892849654 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_3" />
  </joint>
  <link name="platform_anchor_4">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_4_frame" type="fixed">
    <origin xyz="-0.04749901599174539 0.03665847077846967 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_4" />
  </joint>
  <link name="platform_anchor_5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_5_frame" type="fixed">
    <origin xyz="-0.04749901599174541 -0.03665847077846967 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_5" />
  </joint>
  <link name="platform_anchor_6">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="platform_anchor_6_frame" type="fixed">
    <origin xyz="-0.007997658962171588 -0.05946458989284965 0.0" rpy="0.0 0.0 0.0" />
    <parent link="platform" />
    <child link="platform_anchor_6" />
  </joint>
</robot>
