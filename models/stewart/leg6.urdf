<?xml version="1.0"?>
<robot name="stewart_leg6">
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
  <link name="leg6_body1">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_u1" type="revolute">
    <origin xyz="-0.1390576474687264 -0.4279754323328191 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="-0.8850317117354218 0.4655307392886847 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.07563737726843828 0.14379604143294197 0.175" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body1" />
    <child link="leg6_body2" />
    <axis xyz="-0.3411616322406402 -0.6485906039668545 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <visual>
      <origin xyz="0.22691213180531483 0.4313881242988259 0.5249999999999999" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_s1" type="revolute">
    <origin xyz="0.3025495090737531 0.5751841657317679 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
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
    <axis xyz="0.8850317117354218 -0.4655307392886847 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body6">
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
    <axis xyz="0.3411616322406402 0.6485906039668545 -0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_platform" />
  <joint name="leg6_platform_frame" type="fixed">
    <origin xyz="-0.16349186160502674 -0.14720873339894883 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_platform" />
  </joint>
</robot>
