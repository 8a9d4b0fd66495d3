<?xml version="1.0"?>
<robot name="stewart_beams_leg5">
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
  <link name="leg5_body1">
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
  <joint name="leg5_passive_u1" type="revolute">
    <origin xyz="-0.3011087728614862 -0.33441517146482747 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg5_body1" />
    <axis xyz="-0.3737407471594986 0.9275332090618965 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
    <inertial>
      <origin xyz="0.0013027264527297245 0.0005249213214479738 0.001962779318969129" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.047760808267699e-05" ixy="-3.619207709230734e-06" ixz="-1.3532896745623592e-05" iyy="3.8001271678415934e-05" iyz="-5.452952941768136e-06" izz="1.906998298534202e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.10467008253871272 0.042175821276340245 0.15770330977105013" rpy="0.0 0.6210995558192126 0.3830387661363089" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body1" />
    <child link="leg5_body2" />
    <axis xyz="-0.7543062575030458 -0.3039405829484006 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
    <inertial>
      <origin xyz="5.690953198564791e-05 0.00022783609904032575 8.574390440877635e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.4701235197288164e-08" ixy="-4.47541272151845e-09" ixz="1.9555432376253183e-09" iyy="8.231122868796006e-08" iyz="-6.742971646304795e-09" izz="4.634967045366981e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0004048193512419828 0.00016311813455264183 0.0006099293131503734" rpy="0.0 0.6210995558192126 0.3830387661363089" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.0067922828435818e-05 0.00024401559016224675 -4.530244777662291e-05" rpy="0.0 1.7530127959804556 1.6933996227902488" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_cylinder_tx" type="prismatic">
    <origin xyz="0.1045351427549654 0.042121448564822694 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.5397591349893104 0.21749084607018912 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
    <inertial>
      <origin xyz="-0.00018467745991320377 0.00014640935409734806 8.341784481035427e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.170167938729281e-08" ixy="-3.1271658379718857e-10" ixz="-1.8698424491604105e-08" iyy="4.5735423525622806e-08" iyz="-4.1614010452201195e-10" izz="5.592503142600239e-08" />
    </inertial>
    <visual>
      <origin xyz="-9.020376848530746e-05 0.0007320467704867402 -0.00013590734332986874" rpy="0.0 1.7530127959804556 1.6933996227902488" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00020829588277017786 0.0 0.00013824914184541005" rpy="0.0 0.9848398361994198 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body3" />
    <child link="leg5_body4" />
    <axis xyz="-0.12027169131374327 0.976062360648987 -0.18120979110649163" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body5">
    <inertial>
      <origin xyz="-0.0006248876483105336 0.0 0.00041474742553623015" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.314320959804993e-09" ixy="-2.160572235022387e-25" ixz="-1.1709536308766388e-09" iyy="2.5500798443040483e-09" iyz="1.4340046160030467e-25" izz="3.3272595583556957e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006248876483105336 0.0 0.00041474742553623015" rpy="0.0 0.9848398361994198 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body4" />
    <child link="leg5_body5" />
    <axis xyz="-0.8331835310807114 0.0 0.5529965673816402" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body6">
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
  <joint name="leg5_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body5" />
    <child link="leg5_body6" />
    <axis xyz="0.5397591349893104 0.21749084607018912 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body7">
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
  <joint name="leg5_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body6" />
    <child link="leg5_body7" />
    <axis xyz="-0.12027169131374327 0.976062360648987 -0.18120979110649163" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body8">
    <inertial>
      <origin xyz="0.0024383229542046456 0.0009824992073785548 0.0036737488959806253" rpy="0.0 0.0 0.0" />
      <mass value="3.408380642016045" />
      <inertia ixx="0.032634062741819986" ixy="-0.005061136347912507" ixz="-0.018924538494194478" iyy="0.043155229348738514" iyz="-0.007625464066804044" izz="0.016681525429239855" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.011615015861662845 0.004680160951646979 0.017500000000000016" rpy="0.0 0.6210995558192125 0.38303876613630894" />
      <geometry>
        <cylinder radius="0.014" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body7" />
    <child link="leg5_body8" />
    <axis xyz="-0.8331835310807114 0.0 0.5529965673816402" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body9">
    <inertial>
      <origin xyz="0.34839737378200414 0.1403834315726415 0.5249199926888626" rpy="0.0 0.0 0.0" />
      <mass value="0.17971033142597087" />
      <inertia ixx="0.001959809676271708" ixy="-0.0003239116455580976" ixz="-0.0012111664226573137" iyy="0.0026331620925217677" iyz="-0.000488028072004303" izz="0.0009388506946240346" />
    </inertial>
    <visual>
      <origin xyz="0.3484504758498847 0.14040482854940903 0.525" rpy="0.0 0.6210995558192125 0.38303876613630894" />
      <geometry>
        <cylinder radius="0.007" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.3369703997719692 0.13577904030927956 0.50770330977105" rpy="0.0 0.6210995558192126 0.38303876613630894" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_slide" type="prismatic">
    <origin xyz="-0.1045351427549654 -0.042121448564822694 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body8" />
    <child link="leg5_body9" />
    <axis xyz="0.5397591349893105 0.2174908460701892 0.8132390842004981" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body10">
    <inertial>
      <origin xyz="5.69095319856479e-05 0.00022783609904032575 8.574390440877633e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.4701235197288164e-08" ixy="-4.47541272151845e-09" ixz="1.9555432376253183e-09" iyy="8.231122868796006e-08" iyz="-6.742971646304795e-09" izz="4.634967045366981e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00040481935124198293 0.0001631181345526419 0.0006099293131503734" rpy="0.0 0.6210995558192126 0.38303876613630894" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.0067922828435838e-05 0.00024401559016224675 -4.530244777662294e-05" rpy="0.0 1.7530127959804556 1.6933996227902488" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_tx" type="prismatic">
    <origin xyz="0.33683545998822184 0.13572466759776203 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body9" />
    <child link="leg5_body10" />
    <axis xyz="0.5397591349893105 0.2174908460701892 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body11">
    <inertial>
      <origin xyz="-0.00018467745991320377 0.00014640935409734806 8.341784481035429e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.17016793872928e-08" ixy="-3.1271658379718857e-10" ixz="-1.86984244916041e-08" iyy="4.5735423525622806e-08" iyz="-4.1614010452201195e-10" izz="5.5925031426002396e-08" />
    </inertial>
    <visual>
      <origin xyz="-9.020376848530751e-05 0.0007320467704867402 -0.00013590734332986882" rpy="0.0 1.7530127959804556 1.6933996227902488" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00020829588277017786 3.469446951953614e-21 0.00013824914184541008" rpy="0.0 0.9848398361994197 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body10" />
    <child link="leg5_body11" />
    <axis xyz="-0.12027169131374335 0.976062360648987 -0.18120979110649174" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body12">
    <inertial>
      <origin xyz="-0.0006248876483105336 1.0408340855860843e-20 0.0004147474255362302" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.314320959804992e-09" ixy="-2.160572235022386e-25" ixz="-1.1709536308766388e-09" iyy="2.5500798443040483e-09" iyz="1.4340046160030467e-25" izz="3.3272595583556957e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006248876483105336 1.0408340855860843e-20 0.0004147474255362302" rpy="0.0 0.9848398361994197 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body11" />
    <child link="leg5_body12" />
    <axis xyz="-0.8331835310807114 1.3877787807814457e-17 0.5529965673816403" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body13">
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
  <joint name="leg5_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body12" />
    <child link="leg5_body13" />
    <axis xyz="0.5397591349893105 0.2174908460701892 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body14">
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
  <joint name="leg5_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body13" />
    <child link="leg5_body14" />
    <axis xyz="-0.12027169131374335 0.976062360648987 -0.18120979110649174" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.447686483533087" />
      <inertia ixx="0.0319902755782003" ixy="-0.005180340318881507" ixz="-0.01937026450949815" iyy="0.04275924519862357" iyz="-0.007805065155326264" izz="0.015662011222527385" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body14" />
    <child link="leg5_body15" />
    <axis xyz="-0.8331835310807114 1.3877787807814457e-17 0.5529965673816403" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body16">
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
  <joint name="leg5_passive_s1" type="revolute">
    <origin xyz="0.12776517447829105 0.05148177046811664 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body15" />
    <child link="leg5_body16" />
    <axis xyz="0.5397591349893105 0.2174908460701892 0.8132390842004981" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body17">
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
  <joint name="leg5_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body16" />
    <child link="leg5_body17" />
    <axis xyz="0.37374074715949857 -0.9275332090618965 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body18">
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
  <joint name="leg5_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body17" />
    <child link="leg5_body18" />
    <axis xyz="0.7543062575030458 0.3039405829484005 -0.5819297139077326" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg5_platform_frame" type="fixed">
    <origin xyz="-0.16349186160502674 0.1472087333989488 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body18" />
    <child link="leg5_platform" />
  </joint>
</robot>
