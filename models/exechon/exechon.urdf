<?xml version="1.0"?>
<robot name="exechon">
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
      <mass value="13.571680263507911" />
      <inertia ixx="0.5429803078758458" ixy="0.0" ixz="0.0" iyy="0.5429803078758458" iyz="0.0" izz="1.085734421080633" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.4" length="0.01" />
      </geometry>
      <material name="base" />
    </visual>
  </link>
  <link name="leg1_body1">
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
    <origin xyz="-0.3 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="0.0006232851892643401 0.0 0.0018698555677930204" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.7122168643687355e-05" ixy="0.0" ixz="-6.164166796284537e-06" iyy="2.9176890909115537e-05" iyz="0.0" izz="1.0684390520261917e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0500790569415042 0.0 0.15023717082451263" rpy="0.0 0.3217505543966423 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="4.743416490252567e-05 0.00019999999999999998 0.00014230249470757706" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.364810178870125e-08" ixy="9.857595206738672e-12" ixz="7.343710410710574e-10" iyy="8.410760798532602e-08" iyz="2.9572785620211047e-11" izz="4.5606424564890734e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00023717082451262837 0.0 0.0007115124735378854" rpy="0.0 0.3217505543966423 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00025 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_tx" type="prismatic">
    <origin xyz="0.04999999999999999 0.0 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="0.31622776601683783 0.0 0.9486832980505138" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="-0.00018973665961010276 0.00015 6.324555320336756e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.003717833096116e-08" ixy="-2.957278562021288e-11" ixz="-1.2211288963094535e-08" iyy="4.585121491191442e-08" iyz="9.85759520673783e-12" izz="4.747374109604241e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.00075 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023717082451262845 0.0 7.905694150420946e-05" rpy="0.0 1.2490457723982544 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body5">
    <inertial>
      <origin xyz="-0.0007115124735378854 0.0 0.00023717082451262837" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.8373585909013804e-09" ixy="-2.8011085957781928e-25" ixz="-7.624262488657775e-10" iyy="2.5500798443040483e-09" iyz="9.337028652593977e-26" izz="2.8042219272593072e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0007115124735378854 0.0 0.00023717082451262837" rpy="0.0 1.2490457723982544 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="-0.9486832980505138 0.0 0.31622776601683783" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg1_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_body6" />
    <axis xyz="0.31622776601683783 0.0 0.9486832980505138" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body7">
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
  <joint name="leg1_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
    <child link="leg1_body7" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body8">
    <inertial>
      <origin xyz="2.339643994826845e-18 0.0 4.67928798965369e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.118459956629158" />
      <inertia ixx="0.02395626060828039" ixy="0.0" ixz="-0.007343812937756042" iyy="0.026404198254199075" iyz="0.0" izz="0.004372759440930936" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="1.3877787807814457e-17 0.0 2.7755575615628914e-17" rpy="0.0 0.32175055439664196 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.31622776601683794" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body7" />
    <child link="leg1_body8" />
    <axis xyz="-0.9486832980505138 0.0 0.31622776601683783" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body9">
    <inertial>
      <origin xyz="0.15000049685759664 0.0 0.45000149057279" rpy="0.0 0.0 0.0" />
      <mass value="0.13226586817262231" />
      <inertia ixx="0.000987575469202729" ixy="0.0" ixz="-0.00032809128580813765" iyy="0.0010969392311387747" iyz="0.0" izz="0.00011266537371436132" />
    </inertial>
    <visual>
      <origin xyz="0.15000000000000002 0.0 0.45000000000000007" rpy="0.0 0.32175055439664196 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.31622776601683794" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.15007905694150417 0.0 0.4502371708245126" rpy="0.0 0.3217505543966423 0.0" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="-0.04999999999999999 0.0 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body8" />
    <child link="leg1_body9" />
    <axis xyz="0.31622776601683794 0.0 0.9486832980505139" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body10">
    <inertial>
      <origin xyz="4.743416490252569e-05 0.00019999999999999998 0.00014230249470757706" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.364810178870125e-08" ixy="9.857595206738675e-12" ixz="7.343710410710574e-10" iyy="8.410760798532602e-08" iyz="2.9572785620211047e-11" izz="4.5606424564890734e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00023717082451262845 0.0 0.0007115124735378854" rpy="0.0 0.3217505543966423 0.0" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00025 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tx" type="prismatic">
    <origin xyz="0.14999999999999997 0.0 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body9" />
    <child link="leg1_body10" />
    <axis xyz="0.31622776601683794 0.0 0.9486832980505138" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body11">
    <inertial>
      <origin xyz="-0.00018973665961010276 0.00015 6.324555320336759e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.003717833096116e-08" ixy="-2.957278562021288e-11" ixz="-1.2211288963094535e-08" iyy="4.585121491191442e-08" iyz="9.857595206737835e-12" izz="4.747374109604241e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.00075 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023717082451262845 0.0 7.905694150420948e-05" rpy="0.0 1.2490457723982544 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body10" />
    <child link="leg1_body11" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body12">
    <inertial>
      <origin xyz="-0.0007115124735378854 0.0 0.00023717082451262845" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.8373585909013804e-09" ixy="-2.8011085957781928e-25" ixz="-7.624262488657775e-10" iyy="2.5500798443040483e-09" iyz="9.337028652593977e-26" izz="2.8042219272593072e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0007115124735378854 0.0 0.00023717082451262845" rpy="0.0 1.2490457723982544 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body11" />
    <child link="leg1_body12" />
    <axis xyz="-0.9486832980505138 0.0 0.31622776601683794" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body13">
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
  <joint name="leg1_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body12" />
    <child link="leg1_body13" />
    <axis xyz="0.31622776601683794 0.0 0.9486832980505138" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body14">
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
  <joint name="leg1_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body13" />
    <child link="leg1_body14" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5927215456032284" />
      <inertia ixx="0.01998488522523162" ixy="0.0" ixz="-0.0060371952648333015" iyy="0.02199728364684272" iyz="0.0" izz="0.003885697852342816" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body14" />
    <child link="leg1_body15" />
    <axis xyz="-0.9486832980505138 0.0 0.31622776601683794" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body16">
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
  <joint name="leg1_passive_r" type="revolute">
    <origin xyz="0.05000000000000002 0.0 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body15" />
    <child link="leg1_body16" />
    <axis xyz="0.0 1.0 0.0" />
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
    <origin xyz="0.1 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body16" />
    <child link="leg1_platform" />
  </joint>
  <link name="leg2_body1">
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
    <origin xyz="0.3 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="-0.0006232851892643401 0.0 0.0018698555677930204" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.7122168643687355e-05" ixy="-4.9861111555362755e-25" ixz="6.164166796284537e-06" iyy="2.9176890909115537e-05" iyz="1.4958333466608821e-24" izz="1.0684390520261917e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0500790569415042 0.0 0.15023717082451263" rpy="0.0 0.3217505543966423 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body1" />
    <child link="leg2_body2" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
    <inertial>
      <origin xyz="-4.743416490252567e-05 0.00019999999999999998 0.00014230249470757706" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.364810178870125e-08" ixy="-9.857595206733715e-12" ixz="-7.343710410710574e-10" iyy="8.410760798532602e-08" iyz="2.957278562021114e-11" izz="4.5606424564890734e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00023717082451262837 0.0 0.0007115124735378854" rpy="0.0 0.3217505543966423 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00025 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_tx" type="prismatic">
    <origin xyz="-0.04999999999999999 0.0 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="-0.31622776601683783 0.0 0.9486832980505138" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
    <inertial>
      <origin xyz="-0.00018973665961010276 0.00015 -6.324555320336756e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.003717833096118e-08" ixy="-2.957278562021288e-11" ixz="1.2211288963094533e-08" iyy="4.585121491191442e-08" iyz="-9.85759520673752e-12" izz="4.747374109604241e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.00075 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023717082451262845 0.0 -7.905694150420946e-05" rpy="0.0 1.8925468811915387 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body5">
    <inertial>
      <origin xyz="-0.0007115124735378854 0.0 -0.00023717082451262837" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.837358590901381e-09" ixy="-2.8011085957781946e-25" ixz="7.624262488657774e-10" iyy="2.5500798443040483e-09" iyz="-9.337028652593977e-26" izz="2.8042219272593072e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0007115124735378854 0.0 -0.00023717082451262837" rpy="0.0 1.8925468811915387 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="-0.9486832980505138 0.0 -0.31622776601683783" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg2_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_body6" />
    <axis xyz="-0.31622776601683783 0.0 0.9486832980505138" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body7">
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
  <joint name="leg2_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body6" />
    <child link="leg2_body7" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body8">
    <inertial>
      <origin xyz="-2.339643994826845e-18 0.0 4.67928798965369e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.118459956629158" />
      <inertia ixx="0.02395626060828039" ixy="5.333817169513994e-20" ixz="0.007343812937756042" iyy="0.026404198254199075" iyz="-1.6001451508542001e-19" izz="0.004372759440930936" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.3877787807814457e-17 0.0 2.7755575615628914e-17" rpy="0.0 0.32175055439664196 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.31622776601683794" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body7" />
    <child link="leg2_body8" />
    <axis xyz="-0.9486832980505138 0.0 -0.31622776601683783" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body9">
    <inertial>
      <origin xyz="-0.15000049685759664 0.0 0.45000149057279" rpy="0.0 0.0 0.0" />
      <mass value="0.13226586817262231" />
      <inertia ixx="0.000987575469202729" ixy="1.33931974675138e-20" ixz="0.00032809128580813765" iyy="0.0010969392311387747" iyz="-4.0179592402541477e-20" izz="0.00011266537371436132" />
    </inertial>
    <visual>
      <origin xyz="-0.15000000000000002 0.0 0.45000000000000007" rpy="0.0 0.32175055439664196 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.31622776601683794" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.15007905694150417 0.0 0.4502371708245126" rpy="0.0 0.3217505543966423 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.04999999999999999 0.0 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body8" />
    <child link="leg2_body9" />
    <axis xyz="-0.31622776601683794 0.0 0.9486832980505139" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body10">
    <inertial>
      <origin xyz="-4.743416490252569e-05 0.00019999999999999998 0.00014230249470757706" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.364810178870125e-08" ixy="-9.85759520673372e-12" ixz="-7.343710410710574e-10" iyy="8.410760798532602e-08" iyz="2.957278562021114e-11" izz="4.5606424564890734e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00023717082451262845 0.0 0.0007115124735378854" rpy="0.0 0.3217505543966423 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00025 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.14999999999999997 0.0 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body9" />
    <child link="leg2_body10" />
    <axis xyz="-0.31622776601683794 0.0 0.9486832980505138" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body11">
    <inertial>
      <origin xyz="-0.00018973665961010276 0.00015 -6.324555320336759e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.003717833096116e-08" ixy="-2.957278562021288e-11" ixz="1.2211288963094542e-08" iyy="4.585121491191442e-08" iyz="-9.857595206737525e-12" izz="4.747374109604242e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.00075 0.0" rpy="0.0 1.5707963267948966 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023717082451262845 0.0 -7.905694150420948e-05" rpy="0.0 1.892546881191539 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body10" />
    <child link="leg2_body11" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body12">
    <inertial>
      <origin xyz="-0.0007115124735378854 0.0 -0.00023717082451262845" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.8373585909013804e-09" ixy="-2.8011085957781928e-25" ixz="7.624262488657777e-10" iyy="2.5500798443040483e-09" iyz="-9.33702865259398e-26" izz="2.8042219272593076e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0007115124735378854 0.0 -0.00023717082451262845" rpy="0.0 1.892546881191539 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body11" />
    <child link="leg2_body12" />
    <axis xyz="-0.9486832980505138 0.0 -0.31622776601683794" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body13">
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
  <joint name="leg2_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body12" />
    <child link="leg2_body13" />
    <axis xyz="-0.31622776601683794 0.0 0.9486832980505138" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body14">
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
  <joint name="leg2_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body13" />
    <child link="leg2_body14" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5927215456032284" />
      <inertia ixx="0.01998488522523162" ixy="0.0" ixz="0.0060371952648333015" iyy="0.02199728364684272" iyz="0.0" izz="0.003885697852342816" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body14" />
    <child link="leg2_body15" />
    <axis xyz="-0.9486832980505138 0.0 -0.31622776601683794" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body16">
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
  <joint name="leg2_passive_r" type="revolute">
    <origin xyz="-0.05000000000000002 0.0 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body15" />
    <child link="leg2_body16" />
    <axis xyz="0.0 1.0 0.0" />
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
    <origin xyz="-0.1 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body16" />
    <child link="leg2_platform" />
  </joint>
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
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 -0.04862515610131215" rpy="0.0 0.0 0.0" />
      <mass value="30.848230016469245" />
      <inertia ixx="0.30418990947267543" ixy="0.0" ixz="0.0" iyy="0.30418990947267543" iyz="0.0" izz="0.20424115008234622" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.1" length="0.01" />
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
