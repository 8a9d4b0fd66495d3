<?xml version="1.0"?>
<robot name="stewart_beams_leg3">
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
    <axis xyz="0.7550102516415592 0.6557129859291713 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="0.0005757628001106986 -0.0006629528862867199 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.612791895159437e-05" ixy="2.0200468741760195e-06" ixz="-6.645423161630553e-06" iyy="3.555634303189558e-05" iyz="7.651766430121146e-06" izz="1.2709993796681195e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0462607784497106 -0.053266234965526835 0.1752319097630618" rpy="0.0 0.3827554670614617 -0.855669753705892" />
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
    <axis xyz="-0.6082649728135401 0.7003769942697213 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="0.00023064410660650524 -2.8052149423956852e-05 9.228419691573971e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.182805104001673e-08" ixy="2.6338255224379818e-09" ixz="-8.664593556841363e-09" iyy="4.380318560565615e-08" iyz="-1.3154808757221747e-09" izz="4.773089769324513e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00018367076265675706 -0.00021148476804400877 0.0006957292891854252" rpy="0.0 0.3827554670614617 -0.855669753705892" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002423874425939423 1.780600523105612e-05 -5.857707615168166e-05" rpy="0.0 1.807303331871744 0.07332920498951588" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_tx" type="prismatic">
    <origin xyz="0.04619955486215835 -0.053195740042845496 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.24489435020900943 -0.28197969072534507 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="0.00014543246555636538 0.00020203820515926174 2.3020895252370924e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.570440620283035e-08" ixy="1.979573296773962e-10" ixz="-5.473089543531928e-10" iyy="8.068128487174294e-08" iyz="1.1279336247983211e-08" izz="4.697644326434469e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007271623277818269 5.341801569316836e-05 -0.00017573122845504496" rpy="0.0 1.807303331871744 0.07332920498951588" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-21 0.00023919325252578513 7.270892617922489e-05" rpy="0.0 1.2756961430178912 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.9695497703757693 0.07122402092422447 -0.23430830460672664" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
    <inertial>
      <origin xyz="-1.0408340855860843e-20 0.0007175797575773553 0.00021812677853767467" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.42454204709225e-25" ixz="4.3302610524127027e-26" iyy="4.876533558279493e-09" iyz="7.071852970877154e-10" izz="2.765046959881194e-09" />
    </inertial>
    <visual>
      <origin xyz="-1.0408340855860843e-20 0.0007175797575773553 0.00021812677853767467" rpy="0.0 1.2756961430178912 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="-1.3877787807814457e-17 0.9567730101031405 0.29083570471689957" />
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
  <joint name="leg3_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="0.24489435020900943 -0.28197969072534507 0.9276390522472336" />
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
  <joint name="leg3_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_body7" />
    <axis xyz="0.9695497703757693 0.07122402092422447 -0.23430830460672664" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body8">
    <inertial>
      <origin xyz="1.3384124925466821e-18 0.0 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.0366053427919469" ixy="0.0025405883154019163" ixz="-0.00835786765701988" iyy="0.03588647872917897" iyz="0.009623533311562397" izz="0.007152903950003042" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="6.938893903907228e-18 0.0 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 -0.8556697537058922" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="-1.3877787807814457e-17 0.9567730101031405 0.29083570471689957" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="0.1385989874089209 -0.1595875918372891 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.0017508617834130693" ixy="0.00012833169633442822" ixz="-0.000422177543548347" iyy="0.0017145500976316307" iyz="0.00048610959403247694" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="0.13859866458647507 -0.1595872201285365 0.525" rpy="0.0 0.3827554670614617 -0.8556697537058922" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.1386598881740273 -0.15965771505121776 0.5252319097630617" rpy="0.0 0.3827554670614617 -0.8556697537058923" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="-0.04619955486215835 0.053195740042845496 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="0.24489435020900943 -0.2819796907253452 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="0.00023064410660650524 -2.8052149423956883e-05 9.228419691573971e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.182805104001673e-08" ixy="2.633825522437984e-09" ixz="-8.664593556841363e-09" iyy="4.380318560565615e-08" iyz="-1.3154808757221754e-09" izz="4.773089769324513e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00018367076265675706 -0.00021148476804400894 0.0006957292891854252" rpy="0.0 0.3827554670614617 -0.8556697537058923" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002423874425939423 1.780600523105613e-05 -5.857707615168166e-05" rpy="0.0 1.807303331871744 0.07332920498951592" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="0.13859866458647505 -0.15958722012853643 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="0.24489435020900943 -0.28197969072534523 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="0.00014543246555636538 0.00020203820515926176 2.302089525237096e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.570440620283035e-08" ixy="1.979573296773963e-10" ixz="-5.473089543531928e-10" iyy="8.068128487174295e-08" iyz="1.1279336247983221e-08" izz="4.6976443264344705e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007271623277818269 5.3418015693168386e-05 -0.00017573122845504496" rpy="0.0 1.807303331871744 0.07332920498951592" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-21 0.00023919325252578513 7.270892617922494e-05" rpy="0.0 1.275696143017891 1.5707963267948966" />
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
    <axis xyz="0.9695497703757693 0.07122402092422452 -0.23430830460672664" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="-1.0408340855860843e-20 0.0007175797575773553 0.00021812677853767483" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.4245420470922505e-25" ixz="4.3302610524127067e-26" iyy="4.876533558279494e-09" iyz="7.071852970877159e-10" izz="2.7650469598811947e-09" />
    </inertial>
    <visual>
      <origin xyz="-1.0408340855860843e-20 0.0007175797575773553 0.00021812677853767483" rpy="0.0 1.275696143017891 1.5707963267948966" />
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
    <axis xyz="-1.3877787807814457e-17 0.9567730101031405 0.2908357047168998" />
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
    <axis xyz="0.24489435020900943 -0.28197969072534523 0.9276390522472336" />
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
    <axis xyz="0.9695497703757693 0.07122402092422452 -0.23430830460672664" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.021476140367867984" ixy="0.0015354752736599139" ixz="-0.0050513099859887094" iyy="0.021041674859697587" iyz="0.005816250258085959" izz="0.0036757390526980724" />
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
    <axis xyz="-1.3877787807814457e-17 0.9567730101031405 0.2908357047168998" />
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
    <origin xyz="0.04619955486215835 -0.053195740042845496 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="0.24489435020900943 -0.2819796907253452 0.9276390522472336" />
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
    <axis xyz="0.7550102516415592 0.6557129859291713 0.0" />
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
    <axis xyz="-0.6082649728135401 0.7003769942697213 0.3734779628650856" />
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
    <origin xyz="-0.04574057197990708 -0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body18" />
    <child link="leg3_platform" />
  </joint>
</robot>
