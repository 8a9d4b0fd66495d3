<?xml version="1.0"?>
<robot name="head3rps">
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
      <mass value="10.39081770174824" />
      <inertia ixx="0.31830538226355437" ixy="0.0" ixz="0.0" iyy="0.31830538226355437" iyz="0.0" izz="0.6364375842320796" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.35" length="0.01" />
      </geometry>
      <material name="base" />
    </visual>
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
  <link name="leg2_body1">
    <inertial>
      <origin xyz="0.03774045670483114 0.021789462837873686 0.10894731418936841" rpy="0.0 0.0 0.0" />
      <mass value="0.5136084925190874" />
      <inertia ixx="0.003391701989967205" ixy="-0.00022245421830449608" ixz="-0.0011122710915224807" iyy="0.0036485699956081423" iyz="-0.0006421700141023434" izz="0.0005661539279168933" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.04330127018922193 0.02500000000000001 0.12500000000000003" rpy="0.0 0.3805063771123646 0.523598775598299" />
      <geometry>
        <cylinder radius="0.014" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_passive_r" type="revolute">
    <origin xyz="-0.3031088913245535 -0.17500000000000002 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="-0.5000000000000001 0.8660254037844387 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="0.1299038105676658 0.07500000000000002 0.37500000000000017" rpy="0.0 0.0 0.0" />
      <mass value="0.11191253160960975" />
      <inertia ixx="0.0006077056282551898" ixy="-4.030107648115926e-05" ixz="-0.0002015053824057963" iyy="0.0006542413029652477" iyz="-0.00011633918677514502" izz="9.581320644455137e-05" />
    </inertial>
    <visual>
      <origin xyz="0.1299038105676658 0.07500000000000002 0.3750000000000001" rpy="0.0 0.3805063771123646 0.523598775598299" />
      <geometry>
        <cylinder radius="0.007" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body1" />
    <child link="leg2_body2" />
    <axis xyz="0.3216337604513384 0.1856953381770519 0.9284766908852594" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg2_passive_s1" type="revolute">
    <origin xyz="0.1732050807568877 0.1 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="0.3216337604513384 0.1856953381770519 0.9284766908852594" />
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
  <joint name="leg2_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="-0.5000000000000001 0.8660254037844387 0.0" />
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
  <joint name="leg2_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="-0.8040844011283462 -0.4642383454426298 0.3713906763541037" />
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
    <origin xyz="0.12990381056766578 0.07500000000000001 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_platform" />
  </joint>
  <link name="leg3_body1">
    <inertial>
      <origin xyz="-0.03774045670483114 0.0217894628378737 0.10894731418936841" rpy="0.0 0.0 0.0" />
      <mass value="0.5136084925190874" />
      <inertia ixx="0.0033917019899672054" ixy="0.00022245421830449606" ixz="0.0011122710915224807" iyy="0.0036485699956081423" iyz="-0.0006421700141023437" izz="0.0005661539279168933" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.043301270189221926 0.025000000000000026 0.12500000000000003" rpy="0.0 0.3805063771123646 2.617993877991494" />
      <geometry>
        <cylinder radius="0.014" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_r" type="revolute">
    <origin xyz="0.30310889132455343 -0.17500000000000016 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="-0.5000000000000004 -0.8660254037844384 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="-0.12990381056766578 0.07500000000000008 0.37500000000000017" rpy="0.0 0.0 0.0" />
      <mass value="0.11191253160960975" />
      <inertia ixx="0.0006077056282551899" ixy="4.030107648115925e-05" ixz="0.0002015053824057963" iyy="0.0006542413029652478" iyz="-0.00011633918677514507" izz="9.581320644455137e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.12990381056766578 0.07500000000000008 0.3750000000000001" rpy="0.0 0.3805063771123646 2.617993877991494" />
      <geometry>
        <cylinder radius="0.007" length="0.26925824035672524" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="-0.32163376045133835 0.18569533817705203 0.9284766908852594" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg3_passive_s1" type="revolute">
    <origin xyz="-0.17320508075688767 0.10000000000000009 0.5" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="-0.32163376045133835 0.18569533817705203 0.9284766908852594" />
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
  <joint name="leg3_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="-0.5000000000000004 -0.8660254037844384 0.0" />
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
  <joint name="leg3_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="0.804084401128346 -0.4642383454426301 0.3713906763541037" />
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
    <origin xyz="-0.12990381056766576 0.07500000000000007 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_platform" />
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
