<?xml version="1.0"?>
<robot name="stewart_leg3">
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
  <joint name="leg3_passive_u1" type="revolute">
    <origin xyz="-0.13905764746872631 0.42797543233281915 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="0.7550102516415592 0.6557129859291713 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="0.04180385993439789 -0.04813438727911292 0.1583494799970862" rpy="0.0 0.0 0.0" />
      <mass value="0.693234449260055" />
      <inertia ixx="0.00903292939371087" ixy="0.0006584235032944523" ixz="-0.002166040231487035" iyy="0.00884662727158792" iyz="0.0024940524518107044" izz="0.0013999816054697542" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.046199554862158355 -0.053195740042845496 0.17500000000000002" rpy="0.0 0.3827554670614617 -0.8556697537058922" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="-0.6082649728135401 0.7003769942697213 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="0.13859866458647507 -0.1595872201285365 0.525" rpy="0.0 0.0 0.0" />
      <mass value="0.15681902079485163" />
      <inertia ixx="0.0017508185437171027" ixy="0.00012833450432787156" ixz="-0.0004221867811085762" iyy="0.0017145060634088363" iyz="0.0004861202304737598" izz="0.00026306701895663934" />
    </inertial>
    <visual>
      <origin xyz="0.13859866458647507 -0.1595872201285365 0.525" rpy="0.0 0.3827554670614617 -0.8556697537058922" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.24489435020900943 -0.2819796907253452 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
    <origin xyz="0.1847982194486334 -0.21278296017138193 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.24489435020900943 -0.2819796907253452 0.9276390522472336" />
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
    <axis xyz="0.7550102516415592 0.6557129859291713 0.0" />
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
    <axis xyz="-0.6082649728135401 0.7003769942697213 0.3734779628650856" />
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
    <origin xyz="-0.04574057197990708 -0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_platform" />
  </joint>
</robot>
