<?xml version="1.0"?>
<robot name="rus5p_chain_constraining">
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
  <link name="base" />
  <link name="constraining_body1">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_base_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="constraining_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body2">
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
    <parent link="constraining_body1" />
    <child link="constraining_body2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body3">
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
  <joint name="constraining_virtual_torsion" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body2" />
    <child link="constraining_body3" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body4">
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
    <parent link="constraining_body3" />
    <child link="constraining_body4" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body5">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="constraint" />
    </visual>
  </link>
  <joint name="constraining_passive_top_ry" type="revolute">
    <origin xyz="0.0 0.0 0.68" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body4" />
    <child link="constraining_body5" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="constraining_body6">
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
  <link name="constraining_platform" />
  <joint name="constraining_platform_frame" type="fixed">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="constraining_body6" />
    <child link="constraining_platform" />
  </joint>
</robot>
