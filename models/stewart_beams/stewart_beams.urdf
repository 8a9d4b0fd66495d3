<?xml version="1.0"?>
<robot name="stewart_beams">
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
      <mass value="17.1766578335022" />
      <inertia ixx="0.8697114416363284" ixy="0.0" ixz="0.0" iyy="0.8697114416363284" iyz="0.0" izz="1.7391366056420985" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.45000000000000007" length="0.01" />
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
    <origin xyz="0.4401664203302126 -0.09356026086799171 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="-0.616396948321556 -0.7874355860004507 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-0.001105958425726905 0.0008657335415219426 0.001962779318969129" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.29860299617149e-05" ixy="5.067445756334419e-06" ixz="1.1488844146024092e-05" iyy="3.549284979937802e-05" iyz="-8.993355897617722e-06" izz="1.906998298534202e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.08886037392013925 0.06955903985656911 0.15770330977105013" rpy="0.0 0.6210995558192126 2.4774338685295043" />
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
    <axis xyz="0.640373394825889 -0.5012780897570038 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="-3.3517681983675734e-05 0.00024049555734267534 5.948488793699727e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.517436837431191e-08" ixy="6.276752136976169e-09" ixz="-3.143150627752407e-09" iyy="7.920620591516338e-08" iyz="-1.1139550093535128e-08" izz="4.898156004944273e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003436741239615075 0.00026902477484277174 0.0006099293131503734" rpy="0.0 0.6210995558192126 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="4.40214285107822e-05 0.00023336325296765127 -7.812621836634675e-05" rpy="0.0 1.8886251611348057 1.3843482134242604" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_cylinder_tx" type="prismatic">
    <origin xyz="-0.08874581587881875 0.06946936493162152 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-0.45823216528200994 0.35869969979036237 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="-0.00014783031825611206 0.00014001795178059074 -0.00014505574853643265" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.43649046083243e-08" ixy="3.770057042214544e-10" ixz="1.7279501584979426e-08" iyy="4.5536254250068716e-08" iyz="-7.283587525225461e-10" izz="5.346097548052499e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00013206428553234662 0.0007000897589029538 -0.00023437865509904027" rpy="0.0 1.8886251611348057 1.3843482134242604" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00021780396920322674 0.0 -0.00012272502189578075" rpy="0.0 2.0839189189271945 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="0.1760857140431288 0.933453011870605 -0.312504873465387" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body5">
    <inertial>
      <origin xyz="-0.0006534119076096802 0.0 -0.0003681750656873423" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.479061722423991e-09" ixy="-2.362321482652837e-25" ixz="1.086914733899748e-09" iyy="2.5500798443040483e-09" iyz="-1.3310866498164237e-25" izz="3.1625187957366975e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006534119076096802 0.0 -0.0003681750656873423" rpy="0.0 2.0839189189271945 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="-0.8712158768129069 0.0 -0.490900087583123" />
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
  <joint name="leg1_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_body6" />
    <axis xyz="-0.45823216528200994 0.35869969979036237 0.813239084200498" />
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
  <joint name="leg1_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
    <child link="leg1_body7" />
    <axis xyz="0.1760857140431288 0.933453011870605 -0.312504873465387" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body8">
    <inertial>
      <origin xyz="-0.0020700307498902216 0.0016204000172826655 0.0036737488959806314" rpy="0.0 0.0 0.0" />
      <mass value="3.4083806420160454" />
      <inertia ixx="0.03614186504769987" ixy="0.007086366953476241" ixz="0.016066114844594942" iyy="0.03964742704285866" iyz="-0.01257639905746691" izz="0.01668152542923986" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.009860646208757637 0.007718818325735732 0.017500000000000043" rpy="0.0 0.6210995558192125 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.014" length="0.43037774106010646" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body7" />
    <child link="leg1_body8" />
    <axis xyz="-0.8712158768129069 0.0 -0.490900087583123" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body9">
    <inertial>
      <origin xyz="-0.29577430490334394 0.2315292605206774 0.5249199926888627" rpy="0.0 0.0 0.0" />
      <mass value="0.1797103314259709" />
      <inertia ixx="0.00218430827482432" ixy="0.0004535259718651411" ixz="0.001028227919444325" iyy="0.002408663493969158" iyz="-0.0008048868542298033" izz="0.000938850694624035" />
    </inertial>
    <visual>
      <origin xyz="-0.29581938626272913 0.23156454977207175 0.5250000000000001" rpy="0.0 0.6210995558192125 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.007" length="0.43037774106010646" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.286073298095292 0.2239354063712836 0.50770330977105" rpy="0.0 0.6210995558192125 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.08874581587881875 -0.06946936493162152 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body8" />
    <child link="leg1_body9" />
    <axis xyz="-0.45823216528200994 0.3586996997903624 0.8132390842004981" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body10">
    <inertial>
      <origin xyz="-3.3517681983675734e-05 0.00024049555734267534 5.948488793699731e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.517436837431191e-08" ixy="6.27675213697617e-09" ixz="-3.1431506277524067e-09" iyy="7.920620591516338e-08" iyz="-1.1139550093535128e-08" izz="4.898156004944273e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003436741239615075 0.00026902477484277174 0.0006099293131503736" rpy="0.0 0.6210995558192125 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="4.40214285107822e-05 0.00023336325296765127 -7.812621836634678e-05" rpy="0.0 1.8886251611348057 1.3843482134242604" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.2859587400539715 0.223845731446336 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body9" />
    <child link="leg1_body10" />
    <axis xyz="-0.45823216528201 0.35869969979036237 0.8132390842004981" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body11">
    <inertial>
      <origin xyz="-0.00014783031825611208 0.00014001795178059074 -0.00014505574853643265" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.436490460832429e-08" ixy="3.77005704221462e-10" ixz="1.7279501584979436e-08" iyy="4.5536254250068716e-08" iyz="-7.283587525225418e-10" izz="5.346097548052501e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00013206428553234662 0.0007000897589029538 -0.00023437865509904032" rpy="0.0 1.8886251611348057 1.3843482134242604" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00021780396920322676 -6.938893903907229e-21 -0.00012272502189578075" rpy="0.0 2.083918918927195 -3.141592653589793" />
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
    <axis xyz="0.1760857140431288 0.933453011870605 -0.3125048734653871" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body12">
    <inertial>
      <origin xyz="-0.0006534119076096803 -2.0816681711721686e-20 -0.0003681750656873423" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.47906172242399e-09" ixy="2.3623214826528363e-25" ixz="1.0869147338997487e-09" iyy="2.5500798443040483e-09" iyz="1.331086649816424e-25" izz="3.1625187957366987e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006534119076096803 -2.0816681711721686e-20 -0.0003681750656873423" rpy="0.0 2.083918918927195 -3.141592653589793" />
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
    <axis xyz="-0.871215876812907 -2.7755575615628914e-17 -0.49090008758312303" />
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
    <axis xyz="-0.45823216528201 0.35869969979036237 0.8132390842004981" />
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
    <axis xyz="0.1760857140431288 0.933453011870605 -0.3125048734653871" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.4476864835330865" />
      <inertia ixx="0.03558069647711759" ixy="0.007253270791375457" ixz="0.01644451695745435" iyy="0.039168824299706265" iyz="-0.012872608565586386" izz="0.015662011222527382" />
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
    <axis xyz="-0.871215876812907 -2.7755575615628914e-17 -0.49090008758312303" />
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
  <joint name="leg1_passive_s1" type="revolute">
    <origin xyz="-0.10846710829633402 0.08490700158309294 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body15" />
    <child link="leg1_body16" />
    <axis xyz="-0.45823216528200994 0.3586996997903624 0.8132390842004981" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body17">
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
    <parent link="leg1_body16" />
    <child link="leg1_body17" />
    <axis xyz="0.616396948321556 0.7874355860004507 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body18">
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
    <parent link="leg1_body17" />
    <child link="leg1_body18" />
    <axis xyz="-0.6403733948258891 0.5012780897570039 -0.5819297139077325" />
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
    <origin xyz="-0.04574057197990708 -0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body18" />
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
    <origin xyz="0.4401664203302126 0.09356026086799171 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="0.039354409401159564 -0.9992253151620439 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="-0.0018206631345698294 -7.170667245138793e-05 0.001962529170655741" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.904635983669752e-05" ixy="-6.911350066117769e-07" ixz="1.891557040603837e-05" iyy="4.656735345787661e-05" iyz="7.44988232904179e-07" izz="2.6205102470319153e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.1462847094041105 -0.005761411621247228 0.15768321111982955" rpy="0.0 0.7483031123085786 -3.102228078617095" />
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
    <axis xyz="0.7322767558115082 0.02884066166646868 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
    <inertial>
      <origin xyz="-0.0001056225850613239 0.00019591180006088487 0.00011385269483796708" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.4549057492328615e-08" ixy="-7.176118020644089e-10" ixz="-1.2350225606658258e-09" iyy="8.407850991030475e-08" iyz="7.735280997442638e-10" izz="4.473456693628464e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0005099018196078124 -2.0082442526976836e-05 0.0005496333594886618" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-4.5527764247017955e-06 0.0002499103607078503 4.90752867529341e-06" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_cylinder_tx" type="prismatic">
    <origin xyz="-0.14611474213090792 -0.005754717473738236 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="-0.6798690928104165 -0.026776590035969116 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
    <inertial>
      <origin xyz="-0.0001493531338969012 0.0001499462164247102 -0.00013307807323179976" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="6.528133213612872e-08" ixy="-6.740760487158893e-11" ixz="2.0294053589731933e-08" iyy="4.584945979995025e-08" iyz="2.6842208871324275e-11" izz="6.223134240283904e-08" />
    </inertial>
    <visual>
      <origin xyz="-1.3658329274105386e-05 0.0007497310821235509 1.472258602588023e-05" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00018327683505260016 0.0 -0.0001700282380462198" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="-0.01821110569880718 0.9996414428314012 0.019630114701173637" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body5">
    <inertial>
      <origin xyz="-0.0005498305051578004 0.0 -0.0005100847141386594" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="3.915957249559438e-09" ixy="-1.6727173923737056e-25" ixz="1.2671417450877774e-09" iyy="2.5500798443040483e-09" iyz="-1.5518010821877378e-25" izz="3.72562326860125e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0005498305051578004 0.0 -0.0005100847141386594" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="-0.7331073402104006 0.0 -0.6801129521848792" />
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
  <joint name="leg2_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_body6" />
    <axis xyz="-0.6798690928104165 -0.026776590035969116 0.7328444793182158" />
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
  <joint name="leg2_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body6" />
    <child link="leg2_body7" />
    <axis xyz="-0.01821110569880718 0.9996414428314012 0.019630114701173637" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body8">
    <inertial>
      <origin xyz="-0.0034147159025643475 -0.00013448831367565372 0.0036807904993736962" rpy="0.0 0.0 0.0" />
      <mass value="3.7750515057626823" />
      <inertia ixx="0.03413540515141895" ixy="-0.0010773667786323673" ixz="0.029486289884596353" iyy="0.06144777722851625" iyz="0.001161315177099464" izz="0.02970634821348845" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.016234971347878685 -0.0006394130526375802 0.017499999999999988" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body7" />
    <child link="leg2_body8" />
    <axis xyz="-0.7331073402104006 0.0 -0.6801129521848792" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body9">
    <inertial>
      <origin xyz="-0.4869821458481755 -0.01917975300261116 0.5249277851948053" rpy="0.0 0.0 0.0" />
      <mass value="0.19933374708839213" />
      <inertia ixx="0.002032948505061111" ixy="-6.865090584802065e-05" ixz="0.001878896352497987" iyy="0.0037733206059449883" iyz="7.400018309840388e-05" izz="0.001750724496606565" />
    </inertial>
    <visual>
      <origin xyz="-0.48704914043635983 -0.019182391579127447 0.5249999999999999" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.47098413636168374 -0.01854967267399886 0.5076832111198295" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.14611474213090792 0.005754717473738236 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body8" />
    <child link="leg2_body9" />
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body10">
    <inertial>
      <origin xyz="-0.0001056225850613239 0.00019591180006088487 0.00011385269483796708" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.4549057492328615e-08" ixy="-7.176118020644089e-10" ixz="-1.2350225606658258e-09" iyy="8.407850991030475e-08" iyz="7.735280997442638e-10" izz="4.473456693628464e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0005099018196078124 -2.008244252697683e-05 0.0005496333594886618" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-4.552776424701794e-06 0.0002499103607078503 4.907528675293408e-06" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.4708141690884811 -0.018542978526489867 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body9" />
    <child link="leg2_body10" />
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body11">
    <inertial>
      <origin xyz="-0.0001493531338969012 0.0001499462164247102 -0.00013307807323179976" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="6.528133213612872e-08" ixy="-6.740760487158893e-11" ixz="2.0294053589731933e-08" iyy="4.584945979995025e-08" iyz="2.6842208871324275e-11" izz="6.223134240283904e-08" />
    </inertial>
    <visual>
      <origin xyz="-1.3658329274105381e-05 0.0007497310821235509 1.4722586025880223e-05" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00018327683505260016 0.0 -0.0001700282380462198" rpy="0.0 2.3187130236334887 3.141592653589793" />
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
    <axis xyz="-0.018211105698807174 0.9996414428314012 0.01963011470117363" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body12">
    <inertial>
      <origin xyz="-0.0005498305051578004 0.0 -0.0005100847141386594" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="3.915957249559438e-09" ixy="-1.6727173923737056e-25" ixz="1.2671417450877774e-09" iyy="2.5500798443040483e-09" iyz="-1.5518010821877378e-25" izz="3.72562326860125e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0005498305051578004 0.0 -0.0005100847141386594" rpy="0.0 2.3187130236334887 3.141592653589793" />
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
    <axis xyz="-0.7331073402104006 0.0 -0.6801129521848792" />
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
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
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
    <axis xyz="-0.018211105698807174 0.9996414428314012 0.01963011470117363" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.7089671458609894" />
      <inertia ixx="0.03327463193084379" ixy="-0.0010994438296215254" ixz="0.030090513384127063" iyy="0.06114668028805287" iyz="0.0011851124714729305" izz="0.028754816193039486" />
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
    <axis xyz="-0.7331073402104006 0.0 -0.6801129521848792" />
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
  <joint name="leg2_passive_s1" type="revolute">
    <origin xyz="-0.17858468482666523 -0.007033543579013396 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body15" />
    <child link="leg2_body16" />
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body17">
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
    <parent link="leg2_body16" />
    <child link="leg2_body17" />
    <axis xyz="-0.039354409401159564 0.9992253151620439 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body18">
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
    <parent link="leg2_body17" />
    <child link="leg2_body18" />
    <axis xyz="-0.7322767558115082 -0.02884066166646868 -0.6803961854190639" />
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
    <origin xyz="0.2092324335849338 -0.06798373876248845 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body18" />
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
  <joint name="leg3_passive_u1" type="revolute">
    <origin xyz="-0.13905764746872631 0.42797543233281915 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="0.9901376954810543 -0.14009762306144588 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="-0.00019676802700281987 -0.0013906548629699165 0.001962779318969129" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.92546815972475e-05" ixy="-1.4482380471036853e-06" ixz="2.0440525995995055e-06" iyy="2.9224198163845423e-05" iyz="1.4446308839385859e-05" izz="1.9069982985342026e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0158097086185735 -0.11173486113290937 0.15770330977105013" rpy="0.0 0.6210995558192126 -1.7113563362568869" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="0.11393286267715681 0.8052186727054041 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="0.0001871051817313445 -9.585497489563859e-05 0.00013529033504665816" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.384826538176206e-08" ixy="-1.8148784122890143e-09" ixz="2.561531195797119e-09" iyy="4.430811901412134e-08" iyz="-1.2770512929761582e-09" izz="4.520574994303461e-08" />
    </inertial>
    <visual>
      <origin xyz="-6.114522728047544e-05 -0.0004321429093954135 0.0006099293131503734" rpy="0.0 0.6210995558192126 -1.7113563362568869" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002491677839842995 -1.1782991270694865e-05 1.6630590520729346e-05" rpy="0.0 1.504224804019901 -0.04725418137809735" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_tx" type="prismatic">
    <origin xyz="-0.015789326876146675 -0.11159081349644423 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="-0.08152696970730058 -0.5761905458605514 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="0.00014950067039057967 0.0001561212629249889 0.0001256013567421695" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.583494456217258e-08" ixy="-8.963977763986388e-11" ixz="1.8025952046912844e-10" iyy="7.050658163255031e-08" iyz="1.9194035665162884e-08" izz="5.7020608144195116e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007475033519528985 -3.5348973812084594e-05 4.989177156218804e-05" rpy="0.0 1.504224804019901 -0.04725418137809735" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00020398882210925727 0.00014452875303716485" rpy="0.0 0.9543796926108788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.9966711359371981 -0.047131965082779455 0.06652236208291738" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
    <inertial>
      <origin xyz="0.0 0.0006119664663277718 0.00043358625911149454" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.036072542165928e-25" ixz="7.34070970296031e-26" iyy="4.2421147116425855e-09" iyz="1.1988288718136851e-09" izz="3.3994658065181025e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006119664663277718 0.00043358625911149454" rpy="0.0 0.9543796926108788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486593" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg3_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="-0.08152696970730058 -0.5761905458605514 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg3_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_body7" />
    <axis xyz="0.9966711359371981 -0.047131965082779455 0.06652236208291738" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body8">
    <inertial>
      <origin xyz="-0.00036829220431442073 -0.0026028992246612125 0.0036737488959806197" rpy="0.0 0.0 0.0" />
      <mass value="3.408380642016045" />
      <inertia ixx="0.04490801034631792" ixy="-0.002025230605563733" ixz="0.0028584236495995423" iyy="0.030881281744240582" iyz="0.020201863124270948" izz="0.016681525429239858" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0017543696529051939 -0.012398979277382677 0.017499999999999988" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.014" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486593" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="-0.05262306887866017 -0.37191269209331884 0.5249199926888625" rpy="0.0 0.0 0.0" />
      <mass value="0.17971033142597087" />
      <inertia ixx="0.0027453397020941856" ixy="-0.00012961432630704354" ixz="0.0001829385032129894" iyy="0.0018476320666992898" iyz="0.001292914926234106" izz="0.000938850694624035" />
    </inertial>
    <visual>
      <origin xyz="-0.05263108958715561 -0.3719693783214807 0.5249999999999999" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.007" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05089710167667727 -0.3597144466805631 0.50770330977105" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.015789326876146675 0.11159081349644423 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="0.00018710518173134454 -9.58549748956386e-05 0.00013529033504665816" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.384826538176206e-08" ixy="-1.8148784122890137e-09" ixz="2.5615311957971196e-09" iyy="4.430811901412134e-08" iyz="-1.2770512929761578e-09" izz="4.520574994303461e-08" />
    </inertial>
    <visual>
      <origin xyz="-6.11452272804754e-05 -0.0004321429093954136 0.0006099293131503734" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002491677839842995 -1.1782991270694858e-05 1.6630590520729336e-05" rpy="0.0 1.504224804019901 -0.04725418137809733" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.05087671993425044 -0.359570399044098 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="-0.08152696970730053 -0.5761905458605515 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="0.00014950067039057967 0.0001561212629249889 0.00012560135674216948" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.583494456217258e-08" ixy="-8.963977763986383e-11" ixz="1.8025952046912844e-10" iyy="7.050658163255031e-08" iyz="1.9194035665162884e-08" izz="5.7020608144195116e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007475033519528985 -3.5348973812084574e-05 4.989177156218801e-05" rpy="0.0 1.504224804019901 -0.04725418137809733" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00020398882210925727 0.00014452875303716487" rpy="0.0 0.9543796926108787 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body10" />
    <child link="leg3_body11" />
    <axis xyz="0.9966711359371981 -0.047131965082779434 0.06652236208291734" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="0.0 0.0006119664663277718 0.0004335862591114946" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.0360725421659282e-25" ixz="7.340709702960313e-26" iyy="4.2421147116425855e-09" iyz="1.1988288718136851e-09" izz="3.399465806518103e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006119664663277718 0.00043358625911149465" rpy="0.0 0.9543796926108787 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body11" />
    <child link="leg3_body12" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486595" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body13">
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
    <parent link="leg3_body12" />
    <child link="leg3_body13" />
    <axis xyz="-0.08152696970730053 -0.5761905458605515 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg3_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body13" />
    <child link="leg3_body14" />
    <axis xyz="0.9966711359371981 -0.047131965082779434 0.06652236208291734" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.447686483533087" />
      <inertia ixx="0.04455330910991792" ixy="-0.0020729304724939556" ixz="0.002925747552043801" iyy="0.03019621166690596" iyz="0.02067767372091265" izz="0.01566201122252739" />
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
    <parent link="leg3_body14" />
    <child link="leg3_body15" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486595" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body16">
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
    <origin xyz="-0.019298066181957035 -0.13638877205120958 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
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
  <joint name="leg3_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body16" />
    <child link="leg3_body17" />
    <axis xyz="-0.9901376954810543 0.14009762306144588 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body18">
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
    <parent link="leg3_body17" />
    <child link="leg3_body18" />
    <axis xyz="-0.11393286267715681 -0.8052186727054041 -0.5819297139077325" />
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
    <origin xyz="0.2092324335849338 0.06798373876248841 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body18" />
    <child link="leg3_platform" />
  </joint>
  <link name="leg4_body1">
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
  <joint name="leg4_passive_u1" type="revolute">
    <origin xyz="-0.30110877286148624 0.3344151714648274 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg4_body1" />
    <axis xyz="0.8456773023342623 0.5336945758733593 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <inertial>
      <origin xyz="0.0009724313672486666 -0.0015408871900455849 0.001962529170655741" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="4.158856457941132e-05" ixy="7.93238029104899e-06" ixz="-1.0102963938234684e-05" iyy="3.402514871516282e-05" iyz="1.600887038225027e-05" izz="2.620510247031916e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.07813188352771426 -0.1238055687185605 0.15768321111982955" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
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
    <inertial>
      <origin xyz="0.0002408167467793124 -4.146000424000588e-05 5.280494786520687e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.908425719520221e-08" ixy="7.9791098371764e-09" ixz="-1.0162480363576529e-08" iyy="4.625259891339916e-08" iyz="-3.6289546794610903e-09" izz="4.802527823031662e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0002723428152023091 -0.0004315467079527873 0.0005496333594886618" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023293522967356327 5.6061671688189475e-05 -7.140215504065686e-05" rpy="0.0 1.8604377682100388 0.23618306069770692" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_cylinder_tx" type="prismatic">
    <origin xyz="0.07804110258931349 -0.12366171981590957 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
    <inertial>
      <origin xyz="0.00013976113780413794 0.00019094349553987672 8.066849366825839e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.552843714988441e-08" ixy="5.343090557528126e-10" ixz="-6.334830264238145e-10" iyy="6.871843824951532e-08" iyz="1.9611517781464437e-08" izz="5.911525893951827e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0006988056890206898 0.0001681850150645684 -0.00021420646512197058" rpy="0.0 1.8604377682100388 0.23618306069770692" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="6.938893903907229e-21 0.00019663311565870382 0.00015438723336581566" rpy="0.0 0.9051737446302016 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="0.931740918694253 0.22424668675275788 -0.28560862016262745" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
    <inertial>
      <origin xyz="2.0816681711721686e-20 0.0005898993469761114 0.00046316170009744694" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.626994975891646e-26" ixz="7.558671462716709e-26" iyy="4.122287436337006e-09" iyz="1.2344247284979392e-09" izz="3.5192930818236824e-09" />
    </inertial>
    <visual>
      <origin xyz="2.0816681711721686e-20 0.0005898993469761114 0.00046316170009744694" rpy="0.0 0.9051737446302016 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body4" />
    <child link="leg4_body5" />
    <axis xyz="2.7755575615628914e-17 0.7865324626348152 0.6175489334632626" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body6">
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
  <joint name="leg4_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body5" />
    <child link="leg4_body6" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body7">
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
  <joint name="leg4_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
    <child link="leg4_body7" />
    <axis xyz="0.931740918694253 0.22424668675275788 -0.28560862016262745" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body8">
    <inertial>
      <origin xyz="0.0018238282474374182 -0.002889986561489599 0.0036807904993736962" rpy="0.0 0.0 0.0" />
      <mass value="3.7750515057626823" />
      <inertia ixx="0.0536866572097529" ixy="0.012365287417505692" ixz="-0.015748873387466743" iyy="0.041896525170182324" iyz="0.02495521851486284" izz="0.029706348213488453" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.008671233621034835 -0.013740191090656606 0.017499999999999988" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body7" />
    <child link="leg4_body8" />
    <axis xyz="2.7755575615628914e-17 0.7865324626348152 0.6175489334632626" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body9">
    <inertial>
      <origin xyz="0.26010122626265986 -0.41214903299267297 0.5249277851948053" rpy="0.0 0.0 0.0" />
      <mass value="0.19933374708839213" />
      <inertia ixx="0.00327877415226682" ixy="0.0007879286786255761" ixz="-0.0010035342146969108" iyy="0.0025274949587392797" iyz="0.0015901718807919767" izz="0.001750724496606565" />
    </inertial>
    <visual>
      <origin xyz="0.26013700863104494 -0.4122057327196985 0.5249999999999999" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.2515565559484109 -0.3986093905316928 0.5076832111198295" rpy="0.0 0.7483031123085786 -1.0078329762238993" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="-0.07804110258931349 0.12366171981590957 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body8" />
    <child link="leg4_body9" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body10">
    <inertial>
      <origin xyz="0.0002408167467793124 -4.146000424000588e-05 5.280494786520687e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.908425719520222e-08" ixy="7.979109837176405e-09" ixz="-1.0162480363576529e-08" iyy="4.6252598913399165e-08" iyz="-3.6289546794610907e-09" izz="4.802527823031662e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0002723428152023092 -0.00043154670795278737 0.0005496333594886618" rpy="0.0 0.7483031123085786 -1.0078329762238993" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023293522967356324 5.6061671688189495e-05 -7.140215504065686e-05" rpy="0.0 1.8604377682100388 0.23618306069770703" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_tx" type="prismatic">
    <origin xyz="0.25146577501001016 -0.39846554162904185 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body9" />
    <child link="leg4_body10" />
    <axis xyz="0.3631237536030789 -0.5753956106037165 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body11">
    <inertial>
      <origin xyz="0.00013976113780413794 0.00019094349553987672 8.066849366825842e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.552843714988441e-08" ixy="5.343090557528129e-10" ixz="-6.334830264238145e-10" iyy="6.871843824951531e-08" iyz="1.9611517781464433e-08" izz="5.911525893951828e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0006988056890206897 0.0001681850150645685 -0.00021420646512197058" rpy="0.0 1.8604377682100388 0.23618306069770703" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0001966331156587038 0.00015438723336581568" rpy="0.0 0.9051737446302015 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body10" />
    <child link="leg4_body11" />
    <axis xyz="0.9317409186942529 0.22424668675275797 -0.28560862016262745" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body12">
    <inertial>
      <origin xyz="0.0 0.0005898993469761113 0.000463161700097447" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.626994975891641e-26" ixz="7.558671462716709e-26" iyy="4.122287436337005e-09" iyz="1.2344247284979392e-09" izz="3.5192930818236824e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0005898993469761113 0.00046316170009744705" rpy="0.0 0.9051737446302015 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body11" />
    <child link="leg4_body12" />
    <axis xyz="0.0 0.7865324626348151 0.6175489334632627" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body13">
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
  <joint name="leg4_virtual_rod_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body12" />
    <child link="leg4_body13" />
    <axis xyz="0.3631237536030789 -0.5753956106037165 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body14">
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
  <joint name="leg4_virtual_rod_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body13" />
    <child link="leg4_body14" />
    <axis xyz="0.9317409186942529 0.22424668675275797 -0.28560862016262745" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.7089671458609894" />
      <inertia ixx="0.053226521912264305" ixy="0.012618672881236465" ixz="-0.016071594198700856" iyy="0.04119479030663235" iyz="0.025466592767833238" izz="0.028754816193039497" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body14" />
    <child link="leg4_body15" />
    <axis xyz="0.0 0.7865324626348151 0.6175489334632627" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body16">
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
  <joint name="leg4_passive_s1" type="revolute">
    <origin xyz="0.09538356983138316 -0.15114210199722278 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body15" />
    <child link="leg4_body16" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body17">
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
  <joint name="leg4_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body16" />
    <child link="leg4_body17" />
    <axis xyz="-0.8456773023342623 -0.5336945758733593 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body18">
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
  <joint name="leg4_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body17" />
    <child link="leg4_body18" />
    <axis xyz="0.3911151235708681 -0.6197499423003858 -0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.01" />
      <inertia ixx="1.0000000000000001e-07" ixy="0.0" ixz="0.0" iyy="1.0000000000000001e-07" iyz="0.0" izz="1.0000000000000001e-07" />
    </inertial>
  </link>
  <joint name="leg4_platform_frame" type="fixed">
    <origin xyz="-0.04574057197990707 0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body18" />
    <child link="leg4_platform" />
  </joint>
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
    <origin xyz="-0.1390576474687264 -0.4279754323328191 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="-0.8850317117354218 0.4655307392886847 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="0.0008482317673211633 0.001612593862496973 0.001962529170655741" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="4.278564552575237e-05" ixy="-7.241245284437211e-06" ixz="-8.81260646780369e-06" iyy="3.282806776882177e-05" iyz="-1.6753858615154453e-05" izz="2.620510247031916e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.06815282587639629 0.12956698033980774 0.15768321111982955" rpy="0.0 0.7483031123085784 1.086562126169296" />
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
    <axis xyz="-0.3411616322406402 -0.6485906039668545 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="0.00023721392423141306 5.0107990762520365e-05 6.098150057580243e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.028816617851792e-08" ixy="-7.281023068390889e-09" ixz="-8.861016091062615e-09" iyy="4.592935382628626e-08" iyz="3.0741974041939926e-09" izz="4.714461433411381e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00023755900440550334 0.0004516291504797641 0.0005496333594886619" rpy="0.0 0.7483031123085784 1.086562126169296" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002371276541878905 -5.0272299166790566e-05 -6.118146415241242e-05" rpy="0.0 1.8180332683489775 -0.20891193710331774" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_cylinder_tx" type="prismatic">
    <origin xyz="0.06807363954159446 0.1294164372896478 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.732844479318216" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <inertial>
      <origin xyz="0.00014227659251273432 0.00012436192920507128 -0.0001636810367371804" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5605622607456206e-08" ixy="-4.44056890716239e-10" ixz="-5.869909568713028e-10" iyy="6.77911127549384e-08" iyz="-1.98473256544472e-08" izz="5.996539897652338e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007113829625636716 -0.0001508168975003717 -0.00018354439245723728" rpy="0.0 1.8180332683489775 -0.20891193710331774" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-6.938893903907229e-21 0.00019315663588143203 -0.0001587151978071662" rpy="0.0 2.258624657475164 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="0.948510616751562 -0.20108919666716227 -0.24472585660964968" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
    <inertial>
      <origin xyz="-2.0816681711721686e-20 0.0005794699076442961 -0.0004761455934214987" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.289593057487948e-26" ixz="-7.633181189655472e-26" iyy="4.067185521460225e-09" iyz="-1.246593090345721e-09" izz="3.5743949967004626e-09" />
    </inertial>
    <visual>
      <origin xyz="-2.0816681711721686e-20 0.0005794699076442961 -0.00047614559342149866" rpy="0.0 2.258624657475164 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body4" />
    <child link="leg6_body5" />
    <axis xyz="-2.7755575615628914e-17 0.7726265435257281 -0.6348607912286648" />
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
  <joint name="leg6_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body5" />
    <child link="leg6_body6" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.732844479318216" />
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
  <joint name="leg6_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_body7" />
    <axis xyz="0.948510616751562 -0.20108919666716227 -0.24472585660964968" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body8">
    <inertial>
      <origin xyz="0.0015908876551269237 0.00302447487516525 0.0036807904993736967" rpy="0.0 0.0 0.0" />
      <mass value="3.775051505762682" />
      <inertia ixx="0.05555271120873095" ixy="-0.011287920638873324" ixz="-0.013737416497129621" iyy="0.04003047117120425" iyz="-0.026116533691962297" izz="0.02970634821348845" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.007563737726843822 0.014379604143294172 0.017499999999999988" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body7" />
    <child link="leg6_body8" />
    <axis xyz="-2.7755575615628914e-17 0.7726265435257281 -0.6348607912286648" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body9">
    <inertial>
      <origin xyz="0.22688091958551557 0.431328785995284 0.5249277851948053" rpy="0.0 0.0 0.0" />
      <mass value="0.19933374708839213" />
      <inertia ixx="0.0033976810091812188" ixy="-0.0007192777727775559" ixz="-0.0008753621378010763" iyy="0.002408588101824882" iyz="-0.0016641720638903802" izz="0.001750724496606565" />
    </inertial>
    <visual>
      <origin xyz="0.22691213180531483 0.4313881242988259 0.5249999999999999" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.21942758041327284 0.4171590632056917 0.5076832111198295" rpy="0.0 0.7483031123085787 1.086562126169296" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="-0.06807363954159446 -0.1294164372896478 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body8" />
    <child link="leg6_body9" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body10">
    <inertial>
      <origin xyz="0.000237213924231413 5.0107990762520385e-05 6.098150057580243e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.028816617851792e-08" ixy="-7.28102306839089e-09" ixz="-8.861016091062615e-09" iyy="4.592935382628626e-08" iyz="3.0741974041939935e-09" izz="4.714461433411381e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00023755900440550334 0.0004516291504797642 0.0005496333594886618" rpy="0.0 0.7483031123085787 1.086562126169296" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023712765418789047 -5.027229916679057e-05 -6.11814641524124e-05" rpy="0.0 1.8180332683489775 -0.2089119371033178" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tx" type="prismatic">
    <origin xyz="0.219348394078471 0.41700852015553175 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body9" />
    <child link="leg6_body10" />
    <axis xyz="0.3167453392073378 0.6021722006396856 0.7328444793182157" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body11">
    <inertial>
      <origin xyz="0.0001422765925127343 0.0001243619292050712 -0.00016368103673718038" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5605622607456206e-08" ixy="-4.440568907162391e-10" ixz="-5.869909568713029e-10" iyy="6.77911127549384e-08" iyz="-1.98473256544472e-08" izz="5.996539897652338e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007113829625636714 -0.00015081689750037172 -0.00018354439245723718" rpy="0.0 1.8180332683489775 -0.2089119371033178" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00019315663588143195 -0.0001587151978071662" rpy="0.0 2.258624657475164 1.5707963267948966" />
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
    <axis xyz="0.9485106167515619 -0.2010891966671623 -0.24472585660964957" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body12">
    <inertial>
      <origin xyz="0.0 0.0005794699076442959 -0.0004761455934214987" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.289593057487948e-26" ixz="-7.633181189655472e-26" iyy="4.067185521460225e-09" iyz="-1.246593090345721e-09" izz="3.5743949967004626e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0005794699076442959 -0.00047614559342149866" rpy="0.0 2.258624657475164 1.5707963267948966" />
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
    <axis xyz="0.0 0.7726265435257278 -0.6348607912286648" />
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
    <axis xyz="0.3167453392073378 0.6021722006396856 0.7328444793182157" />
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
    <axis xyz="0.9485106167515619 -0.2010891966671623 -0.24472585660964957" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.70896714586099" />
      <inertia ixx="0.05513081448523692" ixy="-0.011519229051614942" ixz="-0.01401891918542622" iyy="0.03929049773365978" iyz="-0.026651705239306177" izz="0.028754816193039507" />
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
    <axis xyz="0.0 0.7726265435257278 -0.6348607912286648" />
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
    <origin xyz="0.08320111499528211 0.1581756455762362 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body15" />
    <child link="leg6_body16" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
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
    <axis xyz="0.8850317117354218 -0.4655307392886847 0.0" />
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
    <axis xyz="0.3411616322406402 0.6485906039668545 -0.6803961854190639" />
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
    <origin xyz="-0.16349186160502674 -0.14720873339894883 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body18" />
    <child link="leg6_platform" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 -0.054597556259053034" rpy="0.0 0.0 0.0" />
      <mass value="64.10543327971115" />
      <inertia ixx="0.8932435077218168" ixy="0.0" ixz="0.0" iyy="0.8932435077218168" iyz="0.0" izz="0.9436014853690097" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.22000000000000003" length="0.01" />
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
