<?xml version="1.0"?>
<robot name="hexapod_leg6">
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
  <link name="leg6_body1">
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
  <joint name="leg6_passive_u1" type="revolute">
    <origin xyz="-0.15390906449655084 -0.4228616793536588 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="-0.7263318223266533 0.6873442251707969 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="0.0006927433963023747 0.0007320372456988772 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.9958124972664535e-05" ixy="-2.682900558077691e-06" ixz="-6.852199535206793e-06" iyy="2.9661934158734467e-05" iyz="-7.2408705756069754e-06" izz="1.4003637980873413e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.05565981124984588 0.05881695176156078 0.15022006250265812" rpy="0.0 0.49440750206805767 0.8129700509951912" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body1" />
    <child link="leg6_body2" />
    <axis xyz="-0.6050347615148136 -0.6393535943257936 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="0.00023798625481097604 2.7915535718527244e-05 7.129702228419381e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="-4.2914093562764504e-09" ixz="-1.0960373878906948e-08" iyy="4.426708401326362e-08" iyz="2.206098170774999e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0002446138782741591 0.000258488887324413 0.0006601875079744102" rpy="0.0 0.49440750206805767 0.8129700509951912" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518028 -2.97278021829442e-05 -7.592559913836028e-05" rpy="0.0 1.8793725282611933 -0.1251324874131535" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_tx" type="prismatic">
    <origin xyz="0.05557827329042116 0.058730788799119304 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.3261518376988788 0.34465184976588403 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00016839706717754739 -0.00011847305914752771" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="-2.477264230664706e-10" ixz="-7.135248786551435e-10" iyy="7.872470842608675e-08" iyz="-1.3737901996924915e-08" izz="4.904660678454294e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355409 -8.91834065488326e-05 -0.00022777679741508083" rpy="0.0 1.8793725282611933 -0.1251324874131535" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023279218560914243 -9.114712458063945e-05" rpy="0.0 1.9439871720605788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="0.945317395780721 -0.1189112087317768 -0.3037023965534411" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
    <inertial>
      <origin xyz="0.0 0.0006983765568274273 -0.00027344137374191835" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="-5.28309954853616e-26" iyy="4.753682886713627e-09" iyz="-8.627956325390244e-10" izz="2.8878976314470614e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006983765568274273 -0.00027344137374191835" rpy="0.0 1.9439871720605788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body4" />
    <child link="leg6_body5" />
    <axis xyz="0.0 0.9311687424365697 -0.3645884983225578" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body6">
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
  <joint name="leg6_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body5" />
    <child link="leg6_body6" />
    <axis xyz="0.3261518376988788 0.34465184976588403 0.8802500106325468" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body7">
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
  <joint name="leg6_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_body7" />
    <axis xyz="0.945317395780721 -0.1189112087317768 -0.3037023965534411" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body8">
    <inertial>
      <origin xyz="0.0 -4.673711628080204e-18 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.02183414669590891" ixy="-0.002616536289931296" ixz="-0.006682703425491539" iyy="0.021545282462361766" iyz="-0.007061760293250025" izz="0.006274310131869755" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 -2.0816681711721685e-17 0.0" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body7" />
    <child link="leg6_body8" />
    <axis xyz="0.0 0.9311687424365697 -0.3645884983225578" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body9">
    <inertial>
      <origin xyz="0.16673529557162614 0.17619286908043663 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.001227228237727719" ixy="-0.00015392589455557102" ixz="-0.0003931308374268233" iyy="0.0012102348997316227" iyz="-0.0004154300379698014" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="0.16673481987126348 0.17619236639735786 0.44999999999999996" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.1668163578306882 0.17627852935979932 0.4502200625026581" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="-0.05557827329042116 -0.058730788799119304 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body8" />
    <child link="leg6_body9" />
    <axis xyz="0.3261518376988788 0.3446518497658841 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body10">
    <inertial>
      <origin xyz="0.00023798625481097598 2.791553571852725e-05 7.12970222841938e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="-4.291409356276454e-09" ixz="-1.096037387890695e-08" iyy="4.4267084013263625e-08" iyz="2.206098170775e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00024461387827415915 0.00025848888732441313 0.0006601875079744102" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518025 -2.9727802182944215e-05 -7.592559913836029e-05" rpy="0.0 1.8793725282611933 -0.12513248741315358" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tx" type="prismatic">
    <origin xyz="0.16673481987126348 0.17619236639735786 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body9" />
    <child link="leg6_body10" />
    <axis xyz="0.32615183769887884 0.34465184976588414 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body11">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00016839706717754739 -0.00011847305914752774" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="-2.4772642306647083e-10" ixz="-7.135248786551435e-10" iyy="7.872470842608674e-08" iyz="-1.373790199692492e-08" izz="4.9046606784542955e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355408 -8.918340654883265e-05 -0.00022777679741508086" rpy="0.0 1.8793725282611933 -0.12513248741315358" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-21 0.0002327921856091424 -9.114712458063946e-05" rpy="0.0 1.943987172060579 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body10" />
    <child link="leg6_body11" />
    <axis xyz="0.9453173957807209 -0.11891120873177685 -0.30370239655344117" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body12">
    <inertial>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 -0.0002734413737419184" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="-5.283099548536164e-26" iyy="4.753682886713626e-09" iyz="-8.627956325390247e-10" izz="2.887897631447062e-09" />
    </inertial>
    <visual>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 -0.0002734413737419184" rpy="0.0 1.943987172060579 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body11" />
    <child link="leg6_body12" />
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 -0.36458849832255785" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body13">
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
  <joint name="leg6_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body12" />
    <child link="leg6_body13" />
    <axis xyz="0.32615183769887884 0.34465184976588414 0.8802500106325468" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body14">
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
  <joint name="leg6_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body13" />
    <child link="leg6_body14" />
    <axis xyz="0.9453173957807209 -0.11891120873177685 -0.30370239655344117" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.01690237625868572" ixy="-0.0020031551117640233" ixz="-0.005116111547425858" iyy="0.016681228985375423" iyz="-0.005406308058447535" izz="0.0049901523497690335" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body14" />
    <child link="leg6_body15" />
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 -0.36458849832255785" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body16">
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
  <joint name="leg6_passive_s1" type="revolute">
    <origin xyz="0.055578273290421164 0.05873078879911928 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body15" />
    <child link="leg6_body16" />
    <axis xyz="0.3261518376988788 0.3446518497658841 0.8802500106325468" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body17">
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
  <joint name="leg6_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body16" />
    <child link="leg6_body17" />
    <axis xyz="-0.7263318223266533 0.6873442251707969 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body18">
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
  <joint name="leg6_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body17" />
    <child link="leg6_body18" />
    <axis xyz="-0.6050347615148136 -0.6393535943257936 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg6_platform_frame" type="fixed">
    <origin xyz="-0.0684040286651338 0.18793852415718168 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body18" />
    <child link="leg6_platform" />
  </joint>
</robot>
