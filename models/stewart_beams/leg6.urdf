<?xml version="1.0"?>
<robot name="stewart_beams_leg6">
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
    <origin xyz="-0.1390576474687264 -0.4279754323328191 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="-0.7550102516415589 0.6557129859291716 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="0.0005757628001106989 0.0006629528862867192 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.6127918951594366e-05" ixy="-2.0200468741760187e-06" ixz="-6.645423161630558e-06" iyy="3.5556343031895596e-05" iyz="-7.651766430121137e-06" izz="1.2709993796681195e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.046260778449710625 0.05326623496552678 0.1752319097630618" rpy="0.0 0.3827554670614617 0.8556697537058918" />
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
    <axis xyz="-0.6082649728135404 -0.7003769942697211 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="0.0002306441066065053 2.805214942395685e-05 9.228419691573968e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.182805104001673e-08" ixy="-2.6338255224379834e-09" ixz="-8.66459355684137e-09" iyy="4.380318560565615e-08" iyz="1.3154808757221754e-09" izz="4.773089769324514e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00018367076265675715 0.00021148476804400877 0.0006957292891854252" rpy="0.0 0.3827554670614617 0.8556697537058918" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002423874425939423 -1.7806005231056126e-05 -5.8577076151681686e-05" rpy="0.0 1.8073033318717442 -0.07332920498951591" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_tx" type="prismatic">
    <origin xyz="0.046199554862158376 0.05319574004284544 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.24489435020900954 0.28197969072534507 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <inertial>
      <origin xyz="0.00014543246555636538 0.00018067099888199441 -9.331338663438891e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.570440620283035e-08" ixy="-1.4012375996785065e-10" ixz="-5.648889517247292e-10" iyy="8.067278785693262e-08" iyz="-1.1292021277615667e-08" izz="4.698494027915503e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007271623277818269 -5.341801569316838e-05 -0.00017573122845504507" rpy="0.0 1.8073033318717442 -0.07332920498951591" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023919325252578515 -7.27089261792249e-05" rpy="0.0 1.8658965105719019 1.5707963267948966" />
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
    <axis xyz="0.9695497703757693 -0.0712240209242245 -0.23430830460672675" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
    <inertial>
      <origin xyz="0.0 0.0007175797575773554 -0.00021812677853767472" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.424542047092251e-25" ixz="-4.3302610524127027e-26" iyy="4.8765335582794946e-09" iyz="-7.071852970877151e-10" izz="2.7650469598811943e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007175797575773554 -0.00021812677853767472" rpy="0.0 1.8658965105719019 1.5707963267948966" />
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
    <axis xyz="0.0 0.9567730101031406 -0.2908357047168996" />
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
    <axis xyz="0.24489435020900954 0.28197969072534507 0.9276390522472336" />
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
    <axis xyz="0.9695497703757693 -0.0712240209242245 -0.23430830460672675" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body8">
    <inertial>
      <origin xyz="0.0 6.692062462733411e-18 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.0366053427919469" ixy="-0.002540588315401917" ixz="-0.008357867657019884" iyy="0.035886478729178974" iyz="-0.0096235333115624" izz="0.0071529039500030445" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 3.469446951953614e-17 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 0.8556697537058918" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body7" />
    <child link="leg6_body8" />
    <axis xyz="0.0 0.9567730101031406 -0.2908357047168996" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body9">
    <inertial>
      <origin xyz="0.138598987408921 0.15958759183728904 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.001750861783413069" ixy="-0.00012833169633442814" ixz="-0.00042217754354834715" iyy="0.001714550097631631" iyz="-0.0004861095940324769" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="0.13859866458647513 0.15958722012853643 0.525" rpy="0.0 0.3827554670614617 0.8556697537058918" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.13865988817402736 0.15965771505121776 0.5252319097630617" rpy="0.0 0.3827554670614617 0.8556697537058919" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="-0.046199554862158376 -0.05319574004284544 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body8" />
    <child link="leg6_body9" />
    <axis xyz="0.24489435020900954 0.28197969072534507 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body10">
    <inertial>
      <origin xyz="0.0002306441066065053 2.805214942395685e-05 9.228419691573971e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.182805104001673e-08" ixy="-2.6338255224379834e-09" ixz="-8.664593556841363e-09" iyy="4.3803185605656153e-08" iyz="1.315480875722175e-09" izz="4.773089769324513e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00018367076265675712 0.00021148476804400877 0.0006957292891854252" rpy="0.0 0.3827554670614617 0.8556697537058919" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002423874425939423 -1.7806005231056123e-05 -5.8577076151681666e-05" rpy="0.0 1.807303331871744 -0.0733292049895159" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tx" type="prismatic">
    <origin xyz="0.1385986645864751 0.15958722012853643 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body9" />
    <child link="leg6_body10" />
    <axis xyz="0.2448943502090095 0.28197969072534507 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body11">
    <inertial>
      <origin xyz="0.00014543246555636538 0.0001806709988819944 -9.331338663438891e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.570440620283035e-08" ixy="-1.4012375996785057e-10" ixz="-5.648889517247286e-10" iyy="8.067278785693262e-08" iyz="-1.1292021277615667e-08" izz="4.698494027915503e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007271623277818269 -5.341801569316837e-05 -0.000175731228455045" rpy="0.0 1.807303331871744 -0.0733292049895159" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="3.469446951953614e-21 0.00023919325252578513 -7.27089261792249e-05" rpy="0.0 1.8658965105719019 1.5707963267948966" />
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
    <axis xyz="0.9695497703757693 -0.07122402092422449 -0.23430830460672666" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body12">
    <inertial>
      <origin xyz="1.0408340855860843e-20 0.0007175797575773553 -0.00021812677853767472" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.424542047092251e-25" ixz="-4.3302610524127027e-26" iyy="4.8765335582794946e-09" iyz="-7.071852970877151e-10" izz="2.7650469598811943e-09" />
    </inertial>
    <visual>
      <origin xyz="1.0408340855860843e-20 0.0007175797575773553 -0.00021812677853767472" rpy="0.0 1.8658965105719019 1.5707963267948966" />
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
    <axis xyz="1.3877787807814457e-17 0.9567730101031405 -0.2908357047168996" />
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
    <axis xyz="0.2448943502090095 0.28197969072534507 0.9276390522472336" />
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
    <axis xyz="0.9695497703757693 -0.07122402092422449 -0.23430830460672666" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.021476140367867984" ixy="-0.0015354752736599134" ixz="-0.00505130998598871" iyy="0.021041674859697587" iyz="-0.005816250258085956" izz="0.0036757390526980706" />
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
    <axis xyz="1.3877787807814457e-17 0.9567730101031405 -0.2908357047168996" />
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
    <origin xyz="0.04619955486215836 0.05319574004284544 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body15" />
    <child link="leg6_body16" />
    <axis xyz="0.24489435020900954 0.28197969072534507 0.9276390522472336" />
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
    <axis xyz="-0.7550102516415589 0.6557129859291716 0.0" />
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
    <axis xyz="-0.6082649728135404 -0.7003769942697211 0.3734779628650856" />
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
    <origin xyz="-0.04574057197990707 0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body18" />
    <child link="leg6_platform" />
  </joint>
</robot>
