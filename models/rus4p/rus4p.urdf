<?xml version="1.0"?>
<robot name="rus4p">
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
  <link name="leg1_sph_centre">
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
  <joint name="leg1_sph_centre_frame" type="fixed">
    <origin xyz="0.36 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_link2" />
    <child link="leg1_sph_centre" />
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
  <link name="constraining_body1">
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
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_base_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="constraining_body1" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body2">
    <inertial>
      <origin xyz="0.0 0.0 0.15223607826273922" rpy="0.0 0.0 0.0" />
      <mass value="0.6312188490557529" />
      <inertia ixx="0.0071885999272951265" ixy="0.0" ixz="0.0" iyy="0.0071885999272951265" iyz="0.0" izz="6.394373157561227e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="constraint" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.17" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.34" />
      </geometry>
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_virtual_bend_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body1" />
    <child link="constraining_body2" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body3">
    <inertial>
      <origin xyz="0.0 0.0 0.51" rpy="0.0 0.0 0.0" />
      <mass value="0.1413151207437761" />
      <inertia ixx="0.0013630667733941547" ixy="0.0" ixz="0.0" iyy="0.0013630667733941547" iyz="0.0" izz="3.462220458222515e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.51" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.34" />
      </geometry>
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body2" />
    <child link="constraining_body3" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body4">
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
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_virtual_torsion" type="revolute">
    <origin xyz="0.0 0.0 0.68" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body3" />
    <child link="constraining_body4" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body5">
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
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_top_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body4" />
    <child link="constraining_body5" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body6">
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
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_top_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body5" />
    <child link="constraining_body6" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="constraining_platform_frame" type="fixed">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body6" />
    <child link="constraining_platform" />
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
    <parent link="constraining_platform" />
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
</robot>
