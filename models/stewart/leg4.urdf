<?xml version="1.0"?>
<robot name="stewart_leg4">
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
  <link name="leg4_body1">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_passive_u1" type="revolute">
    <origin xyz="-0.30110877286148624 0.3344151714648274 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg4_body1" />
    <axis xyz="0.8456773023342623 0.5336945758733593 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.08671233621034832 -0.13740191090656617 0.175" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body1" />
    <child link="leg4_body2" />
    <axis xyz="-0.3911151235708681 0.6197499423003858 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
    <visual>
      <origin xyz="0.26013700863104494 -0.4122057327196985 0.5249999999999999" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_passive_s1" type="revolute">
    <origin xyz="0.3468493448413933 -0.5496076436262647 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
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
    <axis xyz="-0.8456773023342623 -0.5336945758733593 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body6">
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
    <axis xyz="0.3911151235708681 -0.6197499423003858 -0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_platform" />
  <joint name="leg4_platform_frame" type="fixed">
    <origin xyz="-0.04574057197990707 0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
    <child link="leg4_platform" />
  </joint>
</robot>
