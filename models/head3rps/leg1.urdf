<?xml version="1.0"?>
<robot name="head3rps_leg1">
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
      <origin xyz="-2.668439591954221e-18 -0.043578925675747365 0.10894731418936841" rpy="0.0 0.0 0.0" />
      <mass value="0.5136084925190874" />
      <inertia ixx="0.0037770039984286108" ixy="-6.830345097097589e-20" ixz="1.7075862742743992e-19" iyy="0.0032632679871467366" iyz="0.0012843400282046866" izz="0.0005661539279168934" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.0616169978683836e-18 -0.05000000000000001 0.12500000000000003" rpy="0.0 0.3805063771123646 -1.5707963267948968" />
      <geometry>
        <cylinder radius="0.014" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_r" type="revolute">
    <origin xyz="2.143131898507868e-17 0.35 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="1.0 -6.123233995736766e-17 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-9.18485099360515e-18 -0.15000000000000002 0.37500000000000017" rpy="0.0 0.0 0.0" />
      <mass value="0.11191253160960975" />
      <inertia ixx="0.0006775091403202767" ixy="-1.4967014503845692e-20" ixz="3.741753625961425e-20" iyy="0.0005844377909001608" iyz="0.00023267837355028998" izz="9.581320644455137e-05" />
    </inertial>
    <visual>
      <origin xyz="-9.18485099360515e-18 -0.15000000000000002 0.3750000000000001" rpy="0.0 0.3805063771123646 -1.5707963267948968" />
      <geometry>
        <cylinder radius="0.007" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="-2.2741120151511186e-17 -0.3713906763541037 0.9284766908852594" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg1_passive_s1" type="revolute">
    <origin xyz="-1.2246467991473531e-17 -0.19999999999999998 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-2.2741120151511186e-17 -0.3713906763541037 0.9284766908852594" />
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
  <joint name="leg1_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="1.0 -6.123233995736766e-17 0.0" />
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
  <joint name="leg1_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="5.685280037877798e-17 0.9284766908852594 0.3713906763541037" />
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
    <origin xyz="-9.184850993605149e-18 -0.15 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_platform" />
  </joint>
</robot>
