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
    <axis xyz="-0.9453692292267901 0.32600156507468603 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
    <inertial>
      <origin xyz="0.00028625264098116547 0.0008301016545932871 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.744864892169207e-05" ixy="-1.257523070413309e-06" ixz="-3.3039125314945915e-06" iyy="3.423561306179789e-05" iyz="-9.58098849193014e-06" izz="1.2709993796681195e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.022999523419241795 0.06669612681905653 0.1752319097630618" rpy="0.0 0.3827554670614617 1.2387253486873036" />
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
    <axis xyz="-0.3024117828569966 -0.8769614158236374 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
    <inertial>
      <origin xyz="0.00021677521168425988 4.429906553285893e-05 0.00011638771581296613" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.354802438059853e-08" ixy="-1.633820542408211e-09" ixz="-4.292565513332191e-09" iyy="4.3783871226257415e-08" iyz="9.998514308314414e-10" izz="4.603023873206204e-08" />
    </inertial>
    <visual>
      <origin xyz="9.13158003111925e-05 0.0002648059304152183 0.0006957292891854252" rpy="0.0 0.3827554670614617 1.2387253486873036" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024814006452752676 -1.082765068773091e-05 -2.8447677530148624e-05" rpy="0.0 1.684834045425178 -0.04360757492712585" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_tx" type="prismatic">
    <origin xyz="0.022969084819138064 0.06660785817558479 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.12175440041492333 0.35307457388695773 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
    <inertial>
      <origin xyz="0.00014888403871651603 0.00018042184495037158 -8.821281584986965e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5814926862802636e-08" ixy="-7.631462718183797e-11" ixz="-2.874825445423581e-10" iyy="7.89590577821378e-08" iyz="-1.3523081328158632e-08" izz="4.858814969397758e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007444201935825803 -3.248295206319273e-05 -8.534303259044587e-05" rpy="0.0 1.684834045425178 -0.04360757492712585" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023364804420376268 -8.893026166472562e-05" rpy="0.0 1.9344817903089837 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body3" />
    <child link="leg5_body4" />
    <axis xyz="0.9925602581101071 -0.04331060275092364 -0.1137907101205945" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body5">
    <inertial>
      <origin xyz="0.0 0.0007009441326112881 -0.00026679078499417685" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.3592574557665523e-25" ixz="-5.173555876445981e-26" iyy="4.769915729577942e-09" iyz="-8.449057932536977e-10" izz="2.871664788582747e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007009441326112881 -0.00026679078499417685" rpy="0.0 1.9344817903089837 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body4" />
    <child link="leg5_body5" />
    <axis xyz="0.0 0.9345921768150507 -0.3557210466589025" />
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
  <joint name="leg5_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body5" />
    <child link="leg5_body6" />
    <axis xyz="0.12175440041492333 0.35307457388695773 0.9276390522472336" />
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
  <joint name="leg5_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body6" />
    <child link="leg5_body7" />
    <axis xyz="0.9925602581101071 -0.04331060275092364 -0.1137907101205945" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body8">
    <inertial>
      <origin xyz="7.361268709006753e-18 -2.6768249850933643e-18 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.03826640876656692" ixy="-0.001581571427813319" ixz="-0.00415529049346888" iyy="0.034225412754558954" iyz="-0.012049892368228744" izz="0.007152903950003043" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="3.8163916471489756e-17 -1.3877787807814457e-17 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 1.2387253486873036" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body7" />
    <child link="leg5_body8" />
    <axis xyz="0.0 0.9345921768150507 -0.3557210466589025" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body9">
    <inertial>
      <origin xyz="0.06890741495541396 0.19982403995356962 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.0018347665282133557" ixy="-7.98892693376959e-05" ixz="-0.0002098944856812918" iyy="0.0016306453528313444" iyz="-0.0006086712746364182" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="0.0689072544574143 0.1998235745267543 0.525" rpy="0.0 0.3827554670614617 1.2387253486873036" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.06893769305751803 0.19991184317022603 0.5252319097630617" rpy="0.0 0.3827554670614617 1.2387253486873036" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_slide" type="prismatic">
    <origin xyz="-0.022969084819138064 -0.06660785817558479 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body8" />
    <child link="leg5_body9" />
    <axis xyz="0.12175440041492337 0.35307457388695773 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body10">
    <inertial>
      <origin xyz="0.0002167752116842599 4.429906553285892e-05 0.00011638771581296613" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.354802438059853e-08" ixy="-1.633820542408212e-09" ixz="-4.292565513332191e-09" iyy="4.3783871226257415e-08" iyz="9.998514308314414e-10" izz="4.603023873206204e-08" />
    </inertial>
    <visual>
      <origin xyz="9.131580031119255e-05 0.0002648059304152183 0.0006957292891854252" rpy="0.0 0.3827554670614617 1.2387253486873036" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024814006452752676 -1.0827650687730915e-05 -2.844767753014864e-05" rpy="0.0 1.684834045425178 -0.04360757492712587" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_tx" type="prismatic">
    <origin xyz="0.0689072544574143 0.19982357452675428 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body9" />
    <child link="leg5_body10" />
    <axis xyz="0.1217544004149234 0.35307457388695773 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body11">
    <inertial>
      <origin xyz="0.00014888403871651603 0.00018042184495037158 -8.821281584986967e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5814926862802636e-08" ixy="-7.631462718183802e-11" ixz="-2.874825445423581e-10" iyy="7.89590577821378e-08" iyz="-1.3523081328158632e-08" izz="4.858814969397758e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007444201935825803 -3.2482952063192747e-05 -8.534303259044593e-05" rpy="0.0 1.684834045425178 -0.04360757492712587" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023364804420376268 -8.893026166472562e-05" rpy="0.0 1.9344817903089837 1.5707963267948966" />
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
    <axis xyz="0.9925602581101071 -0.04331060275092366 -0.11379071012059457" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body12">
    <inertial>
      <origin xyz="0.0 0.0007009441326112881 -0.00026679078499417685" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.3592574557665523e-25" ixz="-5.173555876445981e-26" iyy="4.769915729577942e-09" iyz="-8.449057932536977e-10" izz="2.871664788582747e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007009441326112881 -0.00026679078499417685" rpy="0.0 1.9344817903089837 1.5707963267948966" />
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
    <axis xyz="0.0 0.9345921768150507 -0.3557210466589025" />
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
    <axis xyz="0.1217544004149234 0.35307457388695773 0.9276390522472336" />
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
    <axis xyz="0.9925602581101071 -0.04331060275092366 -0.11379071012059457" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.022480051830612535" ixy="-0.0009558667204017969" ixz="-0.002511365485275881" iyy="0.02003776339695304" iyz="-0.007282687899299218" izz="0.0036757390526980706" />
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
    <axis xyz="0.0 0.9345921768150507 -0.3557210466589025" />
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
    <origin xyz="0.02296908481913809 0.06660785817558477 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body15" />
    <child link="leg5_body16" />
    <axis xyz="0.12175440041492337 0.35307457388695773 0.9276390522472336" />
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
    <axis xyz="-0.9453692292267901 0.32600156507468603 0.0" />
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
    <axis xyz="-0.3024117828569966 -0.8769614158236374 0.3734779628650856" />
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
    <origin xyz="0.2092324335849338 0.06798373876248841 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body18" />
    <child link="leg5_platform" />
  </joint>
</robot>
