<?xml version="1.0"?>
<robot name="rus6_beams">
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
      <mass value="1.9085175370558" />
      <inertia ixx="0.010751315458747676" ixy="0.0" ixz="0.0" iyy="0.010751315458747676" iyz="0.0" izz="0.021470822291877755" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.15000000000000002" length="0.01" />
      </geometry>
      <material name="base" />
    </visual>
  </link>
  <link name="leg1_body1">
    <inertial>
      <origin xyz="-0.024393707177537742 -0.026266379761192626 0.07340082365283447" rpy="0.0 0.0 0.0" />
      <mass value="0.22481488356500845" />
      <inertia ixx="0.0012238986652889474" ixy="-0.0001274456113203875" ixz="0.00035614397290015807" iyy="0.0012050285461268823" iyz="0.00038348467388627894" izz="0.0002706184559289207" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.034342053473012744 -0.03697844742237277 0.10333546240031805" rpy="0.0 0.45429816202242096 -2.319245869927625" />
      <geometry>
        <cylinder radius="0.009" length="0.22999999999999998" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0687587635840103 -0.07403728277392461 0.206895567110202" rpy="0.0 0.45429816202242096 -2.319245869927625" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_actuated" type="revolute">
    <origin xyz="0.10991172607313579 -0.10207552337178566 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="0.732744840487572 -0.6805034891452378 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="0.00014608002617595868 -6.835574459256385e-05 0.00019101863294879737" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.067821803176395e-08" ixy="-3.682156879087384e-09" ixz="1.028970684963906e-08" iyy="4.407049516011377e-08" iyz="-1.864430306201994e-09" izz="4.861342114704029e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00022396991395443093 -0.00024116378753721371 0.0006739269286977264" rpy="0.0 0.45429816202242096 -2.319245869927625" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023859251120855613 -2.515373385640141e-05 7.029155901156515e-05" rpy="0.0 1.2857871727740786 -0.10503749515720337" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_crank_tx" type="prismatic">
    <origin xyz="-0.06868410694602549 -0.07395689484474555 0.2066709248006361" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="-0.29862655193924126 -0.32155171671628496 0.8985692382636352" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="0.00014315550672513368 0.00017321401324626917 0.00010956005891469524" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5632916222931424e-08" ixy="-2.070465826962718e-10" ixz="6.668857316602751e-10" iyy="7.950577712266367e-08" iyz="1.2850406756237783e-08" izz="4.82234409933229e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007157775336256684 -7.546120156920423e-05 0.00021087467703469545" rpy="0.0 1.2857871727740786 -0.10503749515720337" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023538281695013752 8.423140438469519e-05" rpy="0.0 1.2271466454802589 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="0.9543700448342245 -0.10061493542560564 0.2811662360462606" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="0.0 0.0007061484508504125 0.00025269421315408556" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.379516615736296e-25" ixz="4.936580478604143e-26" iyy="4.803001448633997e-09" iyz="8.062047738239601e-10" izz="2.8385790695266903e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007061484508504125 0.00025269421315408556" rpy="0.0 1.2271466454802589 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="0.0 0.9415312678005501 0.33692561753878075" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg1_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="-0.29862655193924126 -0.32155171671628496 0.8985692382636352" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg1_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_body6" />
    <axis xyz="0.9543700448342245 -0.10061493542560564 0.2811662360462606" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body7">
    <inertial>
      <origin xyz="-0.000803000081416601 -0.0008646453338662241 0.0024162324709524137" rpy="0.0 0.0 0.0" />
      <mass value="6.758295275685809" />
      <inertia ixx="0.11212078789235971" ixy="-0.01091499920171525" ixz="0.03050172649828288" iyy="0.11050466840847706" iyz="0.032843303633392176" izz="0.030477704098613192" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.034342053473012744 -0.03697844742237276 0.10333546240031805" rpy="0.0 0.45429816202242096 -2.319245869927625" />
      <geometry>
        <cylinder radius="0.009" length="0.22999999999999998" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
    <child link="leg1_body7" />
    <axis xyz="0.0 0.9415312678005501 0.33692561753878075" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body8">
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
  <joint name="leg1_passive_hooke1" type="revolute">
    <origin xyz="-0.06868410694602549 -0.07395689484474552 0.2066709248006361" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body7" />
    <child link="leg1_body8" />
    <axis xyz="0.732744840487572 -0.6805034891452378 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body9">
    <inertial>
      <origin xyz="0.013647217810030258 0.037375531287000684 0.04386983856513177" rpy="0.0 0.0 0.0" />
      <mass value="0.19046156789800398" />
      <inertia ixx="0.0006689245449757302" ixy="-0.00010063038730104387" ixz="-0.0001181157482884773" iyy="0.0004300728253988961" iyz="-0.0003234826986053425" izz="0.00032597800986968405" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.020738290693208032 0.05679579848672419 0.06666453759968194" rpy="0.0 0.7366592151142688 1.2206999114225985" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999985" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.04153418774945275 0.11374936308035594 0.1335142544704741" rpy="0.0 0.7366592151142687 1.2206999114225985" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body8" />
    <child link="leg1_body9" />
    <axis xyz="-0.5221005603582548 -0.5621815287070944 0.6413758131190721" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body10">
    <inertial>
      <origin xyz="0.0002291818140097209 6.477274537672228e-05 7.602754490035835e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.209033005309225e-08" ixy="-5.544919515797636e-09" ixz="-6.5083950819796285e-09" iyy="4.528124622277542e-08" iyz="2.2042414608100184e-09" izz="4.5990558063050356e-08" />
    </inertial>
    <visual>
      <origin xyz="0.000172819089110067 0.0004732983207227018 0.0005555378133306833" rpy="0.0 0.7366592151142687 1.2206999114225985" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024327249523463439 -3.7358648459772604e-05 -4.3850022207222886e-05" rpy="0.0 1.74710846924007 -0.15237670261216044" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tx" type="prismatic">
    <origin xyz="0.041476581386416064 0.11359159697344837 0.13332907519936388" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body9" />
    <child link="leg1_body10" />
    <axis xyz="0.23042545214675603 0.631064427630269 0.7407170844409111" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body11">
    <inertial>
      <origin xyz="0.0001459634971407806 0.00012982501459502319 -0.0001560132144654271" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.572124130098326e-08" ixy="-3.328677679694515e-10" ixz="-4.374801597149141e-10" iyy="6.703605115632074e-08" iyz="-2.003069791027695e-08" izz="6.060484188161398e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007298174857039031 -0.00011207594537931781 -0.00013155006662166866" rpy="0.0 1.74710846924007 -0.15237670261216044" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00019030025458860846 -0.0001621290014263667" rpy="0.0 2.2764295973144706 1.5707963267948966" />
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
    <axis xyz="0.9730899809385375 -0.1494345938390904 -0.17540008882889155" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body12">
    <inertial>
      <origin xyz="0.0 0.0005709007637658254 -0.00048638700427910004" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.016877351544341e-26" ixz="-7.682056569762557e-26" iyy="4.022647666768818e-09" iyz="-1.254575045655793e-09" izz="3.61893285139187e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0005709007637658254 -0.0004863870042791001" rpy="0.0 2.2764295973144706 1.5707963267948966" />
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
    <axis xyz="0.0 0.7612010183544338 -0.6485160057054669" />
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
    <axis xyz="0.23042545214675603 0.631064427630269 0.7407170844409111" />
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
    <axis xyz="0.9730899809385375 -0.1494345938390904 -0.17540008882889155" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body15">
    <inertial>
      <origin xyz="0.0017470029253447799 0.004784503581874083 0.005615850598600404" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043085" />
      <inertia ixx="0.014490991082986161" ixy="-0.0021588617459373056" ixz="-0.002533981806210424" iyy="0.009366814835873346" iyz="-0.0069397966381909895" izz="0.0071336294012974985" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.020738290693208032 0.0567957984867242 0.066664537599682" rpy="0.0 0.7366592151142684 1.2206999114225985" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999994" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body14" />
    <child link="leg1_body15" />
    <axis xyz="0.0 0.7612010183544338 -0.6485160057054669" />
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
  <joint name="leg1_passive_sph1" type="revolute">
    <origin xyz="0.041476581386416064 0.11359159697344838 0.133329075199364" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body15" />
    <child link="leg1_body16" />
    <axis xyz="0.23042545214675605 0.6310644276302692 0.7407170844409112" />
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
  <joint name="leg1_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body16" />
    <child link="leg1_body17" />
    <axis xyz="0.9393396478614955 -0.3429883758313709 0.0" />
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
  <joint name="leg1_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body17" />
    <child link="leg1_body18" />
    <axis xyz="0.25405734974293653 0.6957849252637192 -0.6718170888101583" />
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
    <origin xyz="-0.05549667495391694 0.022806119114379977 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body18" />
    <child link="leg1_platform" />
  </joint>
  <link name="leg2_body1">
    <inertial>
      <origin xyz="0.02743715829290667 -0.029543472586776594 0.07104253754520254" rpy="0.0 0.0 0.0" />
      <mass value="0.22481488356500845" />
      <inertia ixx="0.0011925223709305162" ixy="0.00016123062222993923" ixz="-0.0003877077245934063" iyy="0.001168649904687607" iyz="0.0004174715329819011" izz="0.00033837339172662737" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.03862669787682614 -0.041592018300843525 0.10001540993664272" rpy="0.0 0.51620372212871 -0.8223467836621682" />
      <geometry>
        <cylinder radius="0.009" length="0.22999999999999998" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.07733736683599321 -0.08327445403277584 0.20024824467749552" rpy="0.0 0.51620372212871 -0.8223467836621682" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_actuated" type="revolute">
    <origin xyz="0.10991172607313579 0.10207552337178566 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="0.732744840487572 0.6805034891452378 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="0.00023876329780432045 -2.8456048484688862e-05 6.84276327680741e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.981131150759143e-08" ixy="4.6380869896737845e-09" ixz="-1.1153105584794976e-08" iyy="4.439766805012887e-08" iyz="-2.3911074259036556e-09" izz="4.9153154781197695e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00025191324702277917 -0.0002712522932663708 0.0006522744126302787" rpy="0.0 0.51620372212871 -0.8223467836621682" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002354758104997058 3.224301271073162e-05 -7.753406219747703e-05" rpy="0.0 1.886132671252893 0.1360808197179028" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_crank_tx" type="prismatic">
    <origin xyz="0.07725339575365228 -0.08318403660168705 0.20003081987328544" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body1" />
    <child link="leg2_body2" />
    <axis xyz="0.33588432936370555 -0.3616697243551611 0.8696992168403715" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
    <inertial>
      <origin xyz="0.00014128548629982346 0.0002040142911948304 3.0275078022910792e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.557504664615729e-08" ixy="3.2447999570894924e-10" ixz="-7.038033612691538e-10" iyy="7.815435846397859e-08" iyz="1.4326118283886044e-08" izz="4.963272922878212e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007064274314991174 9.672903813219486e-05 -0.00023260218659243112" rpy="0.0 1.886132671252893 0.1360808197179028" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0002308356044604893 9.599439417674627e-05" rpy="0.0 1.1766960662828578 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="0.9419032419988232 0.12897205084292648 -0.31013624878990814" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
    <inertial>
      <origin xyz="0.0 0.0006925068133814679 0.00028798318253023876" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.326731424117356e-25" ixz="5.517293555777987e-26" iyy="4.716796688770678e-09" iyz="9.010424164125269e-10" izz="2.92478382939001e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006925068133814679 0.0002879831825302388" rpy="0.0 1.1766960662828578 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="0.0 0.9233424178419571 0.38397757670698507" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg2_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="0.33588432936370555 -0.3616697243551611 0.8696992168403715" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg2_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_body6" />
    <axis xyz="0.9419032419988232 0.12897205084292648 -0.31013624878990814" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body7">
    <inertial>
      <origin xyz="0.0009031854069041132 -0.0009725217540676128 0.002338601632693609" rpy="0.0 0.0 0.0" />
      <mass value="6.758295275685809" />
      <inertia ixx="0.10943358490179053" ixy="0.013808495205910005" ixz="-0.033204984154357464" iyy="0.10738904254929413" iyz="0.03575408679849424" izz="0.0362805329483653" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.03862669787682613 -0.041592018300843525 0.10001540993664272" rpy="0.0 0.51620372212871 -0.8223467836621683" />
      <geometry>
        <cylinder radius="0.009" length="0.22999999999999998" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body6" />
    <child link="leg2_body7" />
    <axis xyz="0.0 0.9233424178419571 0.38397757670698507" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body8">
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
  <joint name="leg2_passive_hooke1" type="revolute">
    <origin xyz="0.07725339575365225 -0.08318403660168705 0.20003081987328544" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body7" />
    <child link="leg2_body8" />
    <axis xyz="0.732744840487572 0.6805034891452378 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body9">
    <inertial>
      <origin xyz="-0.03437122583746525 0.014329224665302868 0.04605466082376396" rpy="0.0 0.0 0.0" />
      <mass value="0.19046156789800403" />
      <inertia ixx="0.00047259779464372664" ixy="9.716623158754825e-05" ixz="0.0003122958808876524" iyy="0.0006651602913739754" iyz="-0.00013019488628217762" izz="0.0002872172942266098" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05223046065663083 0.021774667236492105 0.0699845900633573" rpy="0.0 0.67994618478056 2.7466061886466746" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999994" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.10460600592619676 0.04360981965975224 0.1401635817657795" rpy="0.0 0.6799461847805602 2.7466061886466746" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body8" />
    <child link="leg2_body9" />
    <axis xyz="0.5481024095289891 -0.5901795053918625 0.5926819552541926" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body10">
    <inertial>
      <origin xyz="-5.810944710085356e-05 0.00023034931723712055 7.786195608912923e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.507485986733271e-08" ixy="5.355023460817604e-09" ixz="-2.239739605392016e-09" iyy="8.188289322961435e-08" iyz="-7.17529803439331e-09" izz="4.6404381241970925e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00043525383880525727 0.00018145556030410098 0.0005832049171946444" rpy="0.0 0.6799461847805602 2.7466061886466746" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="3.617665082524735e-05 0.0002425727564703755 -4.847378418724955e-05" rpy="0.0 1.7659274146673631 1.4227501825121796" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.10446092131326168 0.04354933447298421 0.1399691801267146" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body9" />
    <child link="leg2_body10" />
    <axis xyz="-0.580338451740343 0.24194074707213462 0.7776065562595258" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body11">
    <inertial>
      <origin xyz="-0.0001385771689936403 0.0001455436538822253 -0.00014870579359365616" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="6.959037823565879e-08" ixy="3.194641480424418e-10" ixz="1.9444371041482765e-08" iyy="4.5707926086485814e-08" iyz="-4.786261854672107e-10" izz="5.806383001677341e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00010852995247574205 0.0007277182694111265 -0.00014542135256174864" rpy="0.0 1.7659274146673631 1.4227501825121796" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00020035394936098586 0.0 -0.00014952690385163308" rpy="0.0 2.2119340472468827 3.141592653589793" />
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
    <axis xyz="0.14470660330098942 0.970291025881502 -0.1938951367489982" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body12">
    <inertial>
      <origin xyz="-0.0006010618480829575 0.0 -0.0004485807115548993" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.18235128883418e-09" ixy="-1.9989559998834523e-25" ixz="1.2181865948959917e-09" iyy="2.5500798443040483e-09" iyz="-1.4918483142035896e-25" izz="3.4592292293265074e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006010618480829575 0.0 -0.0004485807115548993" rpy="0.0 2.2119340472468827 3.141592653589793" />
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
    <axis xyz="-0.8014157974439434 0.0 -0.5981076154065323" />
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
    <axis xyz="-0.580338451740343 0.24194074707213462 0.7776065562595258" />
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
    <axis xyz="0.14470660330098942 0.970291025881502 -0.1938951367489982" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body15">
    <inertial>
      <origin xyz="-0.0043999174719411 0.0018343077509767663 0.005895533309781534" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043085" />
      <inertia ixx="0.010279119079274293" ixy="0.0020845439036590793" ixz="0.0066998016080889325" iyy="0.014410235127247602" iyz="-0.0027931201205695375" izz="0.006302081113635104" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05223046065663086 0.021774667236492105 0.06998459006335728" rpy="0.0 0.6799461847805605 2.7466061886466746" />
      <geometry>
        <cylinder radius="0.009" length="0.1799999999999999" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body14" />
    <child link="leg2_body15" />
    <axis xyz="-0.8014157974439434 0.0 -0.5981076154065323" />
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
  <joint name="leg2_passive_sph1" type="revolute">
    <origin xyz="-0.1044609213132617 0.04354933447298421 0.13996918012671455" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body15" />
    <child link="leg2_body16" />
    <axis xyz="-0.580338451740343 0.24194074707213462 0.7776065562595258" />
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
  <joint name="leg2_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body16" />
    <child link="leg2_body17" />
    <axis xyz="0.3847956959619974 0.9230017726792956 0.0" />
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
  <joint name="leg2_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body17" />
    <child link="leg2_body18" />
    <axis xyz="-0.7177322298745847 0.2992196560004963 -0.628751177861482" />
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
    <origin xyz="-0.05549667495391694 -0.022806119114379977 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body18" />
    <child link="leg2_platform" />
  </joint>
  <link name="leg3_body1">
    <inertial>
      <origin xyz="0.03494420572741112 -0.007992380227630182 0.0734008236528345" rpy="0.0 0.0 0.0" />
      <mass value="0.22481488356500845" />
      <inertia ixx="0.0010993749389131059" ixy="5.5551804376799825e-05" ixz="-0.0005101794559975877" iyy="0.001329552272502725" iyz="0.00011668739099311419" izz="0.0002706184559289207" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.04919530159678838 -0.01125186701456627 0.10333546240031806" rpy="0.0 0.45429816202242096 -0.22485076753442967" />
      <geometry>
        <cylinder radius="0.009" length="0.23" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.09849754950139586 -0.02252819460959899 0.20689556711020202" rpy="0.0 0.45429816202242096 -0.22485076753442965" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_actuated" type="revolute">
    <origin xyz="0.0334441333079907 0.14622410863902485 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="0.22296088871993802 0.9748273909268325 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="7.25792435233538e-05 0.00018436403757706306 0.00015245378007075122" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.392439836472731e-08" ixy="1.6143833294129782e-09" ixz="1.0945508289681984e-09" iyy="8.37353042433621e-08" iyz="3.391036184787723e-09" izz="4.570243173082859e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00032083892345731555 -7.338174139934523e-05 0.0006739269286977264" rpy="0.0 0.45429816202242096 -0.22485076753442965" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="1.0514323539863357e-05 0.00024880048232116513 2.208549291400744e-05" rpy="0.0 1.4823390417716527 1.5285613965453504" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_crank_tx" type="prismatic">
    <origin xyz="0.09839060319357676 -0.02250373402913254 0.20667092480063612" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="0.4277852312764207 -0.09784232186579365 0.8985692382636352" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="-0.00017427169050425112 0.00014928028939269907 9.922082990795089e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.658867743034502e-08" ixy="7.44476169618548e-11" ixz="-1.5790575430972957e-08" iyy="4.582778083837249e-08" iyz="2.285501386871793e-10" izz="5.09456760702005e-08" />
    </inertial>
    <visual>
      <origin xyz="3.154297061959007e-05 0.0007464014469634953 6.625647874202233e-05" rpy="0.0 1.4823390417716527 1.5285613965453504" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022572535578521143 1.734723475976807e-21 0.00010746191769943304" rpy="0.0 1.1264722674145329 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.042057294159453425 0.9952019292846606 0.08834197165602976" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="-0.0006771760673556342 5.2041704279304214e-21 0.0003223857530982991" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.6219248375432944e-09" ixy="-2.5372783392999124e-25" ixz="-9.863510254528743e-10" iyy="2.5500798443040483e-09" iyz="1.2079316261565722e-25" izz="3.0196556806173945e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006771760673556343 5.2041704279304214e-21 0.0003223857530982991" rpy="0.0 1.1264722674145329 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="-0.9029014231408456 6.938893903907228e-18 0.4298476707977322" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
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
  <joint name="leg3_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="0.4277852312764207 -0.09784232186579365 0.8985692382636352" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg3_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="0.042057294159453425 0.9952019292846606 0.08834197165602976" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body7">
    <inertial>
      <origin xyz="0.0011503048651001285 -0.00026309580281463706 0.002416232470952414" rpy="0.0 0.0 0.0" />
      <mass value="6.75829527568581" />
      <inertia ixx="0.1014560316884755" ixy="0.004757699336560947" ixz="-0.04369399853986484" iyy="0.1211694246123614" iyz="0.009993618190101871" izz="0.030477704098613202" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.04919530159678839 -0.01125186701456627 0.10333546240031806" rpy="0.0 0.45429816202242096 -0.2248507675344296" />
      <geometry>
        <cylinder radius="0.009" length="0.23" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_body7" />
    <axis xyz="-0.9029014231408456 6.938893903907228e-18 0.4298476707977322" />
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
  <joint name="leg3_passive_hooke1" type="revolute">
    <origin xyz="0.09839060319357679 -0.02250373402913254 0.20667092480063612" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="0.22296088871993802 0.9748273909268325 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="-0.03919176847949782 -0.006868928329034695 0.0438698385651318" rpy="0.0 0.0 0.0" />
      <mass value="0.190461567898004" />
      <inertia ixx="0.0004026372834977341" ixy="-5.311063479504557e-05" ixz="0.0003392021088212105" iyy="0.0006963600868768931" iyz="5.94501106978415e-05" izz="0.0003259780098696841" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.059555749664328944 -0.010438012671977526 0.06666453759968197" rpy="0.0 0.7366592151142687 -2.968090293363793" />
      <geometry>
        <cylinder radius="0.009" length="0.1799999999999999" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.11927693196661436 -0.020905019823599432 0.13351425447047416" rpy="0.0 0.7366592151142687 -2.9680902933637925" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="0.7479137655778416 -0.1710615842467922 0.6413758131190721" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="-0.00011471309268436292 0.00018125367062255402 0.00012840565895878362" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.4721420865452786e-08" ixy="-2.9562394124726085e-09" ixz="-1.4754436932961517e-09" iyy="8.358584408612608e-08" iyz="3.3091067542128716e-09" izz="4.505486938733915e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0004962979138694081 -8.698343893314613e-05 0.0005555378133306833" rpy="0.0 0.7366592151142687 -2.9680902933637925" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.9316887388101632e-05 0.0002483129480114791 2.1622620365808698e-05" rpy="0.0 1.484197647212174 1.6484324787397189" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.11911149932865789 -0.02087602534395505 0.13332907519936393" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="-0.6617305518258776 -0.11597791857752818 0.7407170844409111" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="-0.00016074004394022807 0.00014898776880688743 -0.0001202717049851668" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="6.605890382440712e-08" ixy="-2.1095709157573595e-10" ixz="2.020667755526794e-08" iyy="4.581828846196558e-08" iyz="1.8966385217320978e-10" izz="6.148494205254529e-08" />
    </inertial>
    <visual>
      <origin xyz="-5.79506621643049e-05 0.0007449388440344373 6.48678610974261e-05" rpy="0.0 1.484197647212174 1.6484324787397189" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0001864373893842089 1.734723475976807e-21 -0.00016655659650581503" rpy="0.0 2.2999334404803236 3.141592653589793" />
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
    <axis xyz="-0.07726754955240653 0.9932517920459164 0.08649048146323479" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="-0.0005593121681526267 5.2041704279304214e-21 -0.0004996697895174451" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="3.963471730383684e-09" ixy="-1.7309058492282665e-25" ixz="1.2626745249539409e-09" iyy="2.5500798443040483e-09" iyz="-1.5463303153497485e-25" izz="3.6781087877770042e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0005593121681526267 5.2041704279304214e-21 -0.0004996697895174451" rpy="0.0 2.2999334404803236 3.141592653589793" />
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
    <axis xyz="-0.7457495575368356 6.938893903907228e-18 -0.6662263860232601" />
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
    <axis xyz="-0.6617305518258776 -0.11597791857752818 0.7407170844409111" />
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
    <axis xyz="-0.07726754955240653 0.9932517920459164 0.08649048146323479" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
    <inertial>
      <origin xyz="-0.005017003109072985 -0.0008793028771027316 0.005615850598600398" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043083" />
      <inertia ixx="0.008778229782411407" ixy="-0.0011394025287655965" ixz="0.007277031088876448" iyy="0.015079576136448076" iyz="0.0012754057021896893" izz="0.007133629401297494" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05955574966432895 -0.010438012671977533 0.06666453759968194" rpy="0.0 0.736659215114269 -2.9680902933637925" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999988" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body14" />
    <child link="leg3_body15" />
    <axis xyz="-0.7457495575368356 6.938893903907228e-18 -0.6662263860232601" />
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
  <joint name="leg3_passive_sph1" type="revolute">
    <origin xyz="-0.1191114993286579 -0.020876025343955065 0.13332907519936388" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="-0.6617305518258776 -0.11597791857752818 0.7407170844409111" />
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
  <joint name="leg3_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body16" />
    <child link="leg3_body17" />
    <axis xyz="-0.17263317725801575 0.9849861857456695 0.0" />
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
  <joint name="leg3_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body17" />
    <child link="leg3_body18" />
    <axis xyz="-0.7295960957201061 -0.12787234373632841 -0.6718170888101584" />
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
    <origin xyz="0.007997658962171536 -0.059464589892849654 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body18" />
    <child link="leg3_platform" />
  </joint>
  <link name="leg4_body1">
    <inertial>
      <origin xyz="0.011866818629704368 0.03853301238270037 0.07104253754520255" rpy="0.0 0.0 0.0" />
      <mass value="0.2248148835650085" />
      <inertia ixx="0.0013142478359674348" ixy="-9.09523922236426e-05" ixz="-0.00016768709062245658" iyy="0.0010469244396506903" iyz="-0.0005445005052323017" izz="0.0003383733917266278" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.016706395504784713 0.05424771077605965 0.10001540993664274" rpy="0.0 0.5162037221287102 1.2720483187310272" />
      <geometry>
        <cylinder radius="0.009" length="0.23000000000000004" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.033449109260666784 0.10861335135815421 0.20024824467749555" rpy="0.0 0.5162037221287102 1.2720483187310272" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_actuated" type="revolute">
    <origin xyz="-0.14335585938112647 0.04414858526723923 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg4_body1" />
    <axis xyz="-0.9557057292075098 0.29432390178159484 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <inertial>
      <origin xyz="0.0002196692722801294 5.6905316375097254e-05 0.0001049151837636881" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.33091966136081e-08" ixy="-2.6074017462317515e-09" ixz="-4.807213996465507e-09" iyy="4.4141251937381904e-08" iyz="1.3605260043395322e-09" izz="4.591168578792799e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00010895475329207423 0.0003537894181047368 0.0006522744126302786" rpy="0.0 0.5162037221287102 1.2720483187310272" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002473479020271432 -1.7315709057312613e-05 -3.1924623452959514e-05" rpy="0.0 1.6988444535851062 -0.069891456717534" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_crank_tx" type="prismatic">
    <origin xyz="0.033412791009569426 0.1084954215521193 0.20003081987328547" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body1" />
    <child link="leg4_body2" />
    <axis xyz="0.1452730043894323 0.471719224139649 0.8696992168403714" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
    <inertial>
      <origin xyz="0.0001484087412162859 0.00016541542468011494 -0.00011451018648353812" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.579955375537326e-08" ixy="-1.4063943966287022e-10" ixz="-3.239821162747712e-10" iyy="7.486280281463898e-08" iyz="-1.7039932267831316e-08" izz="5.269977776890576e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007420437060814296 -5.194712717193784e-05 -9.577387035887853e-05" rpy="0.0 1.6988444535851062 -0.069891456717534" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.734723475976807e-21 0.00021975606264312817 -0.00011919426551470304" rpy="0.0 2.067780883020298 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.989391608108573 -0.06926283622925045 -0.12769849381183807" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
    <inertial>
      <origin xyz="-5.2041704279304214e-21 0.0006592681879293845 -0.0003575827965441091" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2024282035990648e-25" ixz="-6.521892722245499e-26" iyy="4.513794124104954e-09" iyz="-1.0651059108285414e-09" izz="3.127786394055734e-09" />
    </inertial>
    <visual>
      <origin xyz="-5.2041704279304214e-21 0.0006592681879293845 -0.0003575827965441091" rpy="0.0 2.067780883020298 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="-6.938893903907228e-18 0.8790242505725127 -0.47677706205881215" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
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
  <joint name="leg4_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body4" />
    <child link="leg4_body5" />
    <axis xyz="0.1452730043894323 0.471719224139649 0.8696992168403714" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg4_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body5" />
    <child link="leg4_body6" />
    <axis xyz="0.989391608108573 -0.06926283622925045 -0.12769849381183807" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body7">
    <inertial>
      <origin xyz="0.0003906358413034985 0.0012684423837401536 0.002338601632693609" rpy="0.0 0.0 0.0" />
      <mass value="6.758295275685811" />
      <inertia ixx="0.11985868577377204" ixy="-0.007789560411142554" ixz="-0.01436145537943113" iyy="0.0969639416773128" iyz="-0.04663340320918047" izz="0.03628053294836533" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.01670639550478472 0.05424771077605964 0.10001540993664274" rpy="0.0 0.51620372212871 1.2720483187310272" />
      <geometry>
        <cylinder radius="0.009" length="0.23" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
    <child link="leg4_body7" />
    <axis xyz="-6.938893903907228e-18 0.8790242505725127 -0.47677706205881215" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body8">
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
  <joint name="leg4_passive_hooke1" type="revolute">
    <origin xyz="0.03341279100956944 0.10849542155211928 0.20003081987328547" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body7" />
    <child link="leg4_body8" />
    <axis xyz="-0.9557057292075098 0.29432390178159484 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body9">
    <inertial>
      <origin xyz="0.004776140342045769 -0.03693096706710842 0.046054660823763936" rpy="0.0 0.0 0.0" />
      <mass value="0.190461567898004" />
      <inertia ixx="0.0007011680921362319" ixy="3.4798891198502556e-05" ixz="-4.3395861480634164e-05" iyy="0.0004365899938814697" iyz="0.0003355536094870349" izz="0.00028721729422660997" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00725781534256055 -0.05612023939825203 0.06998459006335728" rpy="0.0 0.6799461847805605 -1.4421840161397166" />
      <geometry>
        <cylinder radius="0.009" length="0.1799999999999999" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.01453579128329488 -0.11239636835038809 0.14016358176577945" rpy="0.0 0.6799461847805605 -1.4421840161397166" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body8" />
    <child link="leg4_body9" />
    <axis xyz="0.2370592396977934 0.7697603632234977 0.5926819552541928" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body10">
    <inertial>
      <origin xyz="0.00021144497861360059 -8.34438252001171e-05 0.00010405839252586165" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.386383044993364e-08" ixy="1.904483679223158e-09" ixz="-2.374981129837066e-09" iyy="4.445675464710616e-08" iyz="-1.3136934495907583e-09" izz="4.504154924187823e-08" />
    </inertial>
    <visual>
      <origin xyz="6.048179452133797e-05 -0.00046766866165210054 0.0005832049171946443" rpy="0.0 0.6799461847805605 -1.4421840161397166" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024918577463666625 1.261238391287875e-05 -1.5728238641333985e-05" rpy="0.0 1.6337508574517052 0.05057122644746614" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_tx" type="prismatic">
    <origin xyz="0.0145156306851211 -0.11224047879650406 0.13996918012671455" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body9" />
    <child link="leg4_body10" />
    <axis xyz="0.08064239269511729 -0.623558215536134 0.7776065562595257" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body11">
    <inertial>
      <origin xyz="0.00014951146478199974 0.00016359691425252504 0.00011568220064380183" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5835295717083334e-08" ixy="1.4733328432491133e-10" ixz="-1.340654219845721e-10" iyy="6.818585136279206e-08" iyz="1.9857696590636756e-08" izz="5.93409872590426e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007475573239099987 3.7837151738636254e-05 -4.7184715924001954e-05" rpy="0.0 1.6337508574517052 0.05057122644746614" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00019503685488099726 0.0001563989297857528" rpy="0.0 0.8949014292543804 1.5707963267948966" />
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
    <axis xyz="0.9967430985466649 0.050449535651515005 -0.06291295456533594" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body12">
    <inertial>
      <origin xyz="0.0 0.0005851105646429918 0.00046919678935725833" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="9.471326188756036e-26" ixz="7.595001880424307e-26" iyy="4.096864794111673e-09" iyz="1.2403579359717828e-09" izz="3.5447157240490153e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0005851105646429918 0.00046919678935725833" rpy="0.0 0.8949014292543804 1.5707963267948966" />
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
    <axis xyz="0.0 0.780147419523989 0.6255957191430112" />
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
    <axis xyz="0.08064239269511729 -0.623558215536134 0.7776065562595257" />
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
    <axis xyz="0.9967430985466649 0.050449535651515005 -0.06291295456533594" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body15">
    <inertial>
      <origin xyz="0.0006114016252659689 -0.00472759418074438 0.005895533309781534" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043085" />
      <inertia ixx="0.015182724091127019" ixy="0.0007465537699336897" ixz="-0.0009309878238097921" iyy="0.009506630115394876" iyz="0.007198758453205618" izz="0.006302081113635107" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.007257815342560554 -0.05612023939825203 0.06998459006335728" rpy="0.0 0.6799461847805605 -1.4421840161397166" />
      <geometry>
        <cylinder radius="0.009" length="0.1799999999999999" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body14" />
    <child link="leg4_body15" />
    <axis xyz="0.0 0.780147419523989 0.6255957191430112" />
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
  <joint name="leg4_passive_sph1" type="revolute">
    <origin xyz="0.014515630685121107 -0.11224047879650406 0.13996918012671455" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body15" />
    <child link="leg4_body16" />
    <axis xyz="0.08064239269511729 -0.623558215536134 0.7776065562595257" />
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
  <joint name="leg4_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body16" />
    <child link="leg4_body17" />
    <axis xyz="-0.9917408308593384 -0.12825803836964472 0.0" />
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
  <joint name="leg4_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body17" />
    <child link="leg4_body18" />
    <axis xyz="0.09973429152922152 -0.7711841721864908 -0.6287511778614823" />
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
    <origin xyz="0.04749901599174539 -0.03665847077846967 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body18" />
    <child link="leg4_platform" />
  </joint>
  <link name="leg5_body1">
    <inertial>
      <origin xyz="-0.01055049854987337 0.0342587599888228 0.0734008236528345" rpy="0.0 0.0 0.0" />
      <mass value="0.22481488356500845" />
      <inertia ixx="0.0013201172129216924" ixy="7.189380694358764e-05" ixz="0.00015403548309742942" iyy="0.0011088099984941384" iyz="-0.0005001720648793932" izz="0.0002706184559289207" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.014853248123775628 0.04823031443693903 0.10333546240031806" rpy="0.0 0.45429816202242096 1.8695443348587657" />
      <geometry>
        <cylinder radius="0.009" length="0.23" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.02973878591738555 0.09656547738352358 0.20689556711020202" rpy="0.0 0.45429816202242096 1.8695443348587657" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_actuated" type="revolute">
    <origin xyz="-0.1433558593811265 -0.04414858526723919 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg5_body1" />
    <axis xyz="-0.95570572920751 -0.2943239017815946 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
    <inertial>
      <origin xyz="0.00017895098581410845 7.383429184586441e-05 0.00015819305301996813" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.346143125769002e-08" ixy="2.0850309446692545e-09" ixz="4.4672658534722874e-09" iyy="4.395676612575059e-08" iyz="1.185799768547782e-09" izz="4.594393695547738e-08" />
    </inertial>
    <visual>
      <origin xyz="-9.686900950288453e-05 0.0003145455289365589 0.0006739269286977264" rpy="0.0 0.45429816202242096 1.8695443348587657" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024790598464335674 1.3656482573190798e-05 2.9259584100528604e-05" rpy="0.0 1.4534891318259415 0.05503172354730476" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_crank_tx" type="prismatic">
    <origin xyz="-0.029706496247551256 0.09646062887387806 0.20667092480063612" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body1" />
    <child link="leg5_body2" />
    <axis xyz="-0.12915867933717937 0.4193940385820785 0.8985692382636352" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
    <inertial>
      <origin xyz="0.00014874359078601403 0.00018942574636179998 -6.703156581311374e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.581037907325149e-08" ixy="1.6060957317600602e-10" ixz="2.7102527937716847e-10" iyy="7.68370032039433e-08" iyz="-1.5581600500346556e-08" izz="5.071475206172321e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007437179539300702 4.0969447719572395e-05 8.777875230158581e-05" rpy="0.0 1.4534891318259415 0.05503172354730476" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00022653982102235692 -0.00010573414534178865" rpy="0.0 2.0074798954143436 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.991623938573427 0.05462593029276319 0.11703833640211442" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
    <inertial>
      <origin xyz="0.0 0.0006796194630670708 -0.000317202436025366" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.277810727841333e-25" ixz="-5.96399452454492e-26" iyy="4.636903128749809e-09" iyz="-9.73994220814897e-10" izz="3.0046773894108805e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006796194630670708 -0.000317202436025366" rpy="0.0 2.0074798954143436 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body3" />
    <child link="leg5_body4" />
    <axis xyz="0.0 0.9061592840894277 -0.4229365813671546" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body5">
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
  <joint name="leg5_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body4" />
    <child link="leg5_body5" />
    <axis xyz="-0.12915867933717937 0.4193940385820785 0.8985692382636352" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg5_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body5" />
    <child link="leg5_body6" />
    <axis xyz="0.991623938573427 0.05462593029276319 0.11703833640211442" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body7">
    <inertial>
      <origin xyz="-0.0003473047836835269 0.001127741136680861 0.002416232470952414" rpy="0.0 0.0 0.0" />
      <mass value="6.75829527568581" />
      <inertia ixx="0.12036136487042008" ixy="0.006157299865154307" ixz="0.013192272041581937" iyy="0.10226409143041681" iyz="-0.042836921823494065" izz="0.030477704098613202" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.014853248123775628 0.04823031443693903 0.10333546240031806" rpy="0.0 0.45429816202242096 1.8695443348587657" />
      <geometry>
        <cylinder radius="0.009" length="0.23" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body6" />
    <child link="leg5_body7" />
    <axis xyz="0.0 0.9061592840894277 -0.4229365813671546" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body8">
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
  <joint name="leg5_passive_hooke1" type="revolute">
    <origin xyz="-0.029706496247551256 0.09646062887387806 0.20667092480063612" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body7" />
    <child link="leg5_body8" />
    <axis xyz="-0.95570572920751 -0.2943239017815946 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body9">
    <inertial>
      <origin xyz="0.025544550669467557 -0.03050660295796599 0.0438698385651318" rpy="0.0 0.0 0.0" />
      <mass value="0.190461567898004" />
      <inertia ixx="0.0005769342270884761" ixy="0.00015374102209608954" ixz="-0.0002210863605327331" iyy="0.0005220631432861511" iyz="0.00026403258790750104" izz="0.00032597800986968416" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.038817458971120905 -0.04635778581474665 0.06666453759968197" rpy="0.0 0.7366592151142687 -0.873695190970597" />
      <geometry>
        <cylinder radius="0.009" length="0.1799999999999999" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0777427442171616 -0.09284434325675649 0.13351425447047416" rpy="0.0 0.7366592151142687 -0.8736951909705971" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body8" />
    <child link="leg5_body9" />
    <axis xyz="-0.2258132052195869 0.7332431129538864 0.6413758131190721" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body10">
    <inertial>
      <origin xyz="0.0002451369920581793 -2.801493217353573e-05 4.028670624387582e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.701525734572457e-08" ixy="8.487843168080224e-09" ixz="-1.2205892280530184e-08" iyy="4.6512941605664515e-08" iyz="-4.471785124005417e-09" izz="4.98339353875289e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00032347882475934105 -0.00038631488178955567 0.0005555378133306833" rpy="0.0 0.7366592151142687 -0.8736951909705971" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00022555153388288885 6.156005523046925e-05 -8.852607052782605e-05" rpy="0.0 1.9327524441011659 0.266441866816716" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_tx" type="prismatic">
    <origin xyz="0.07763491794224181 -0.0927155716294933 0.13332907519936393" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body9" />
    <child link="leg5_body10" />
    <axis xyz="0.4313050996791214 -0.5150865090527409 0.7407170844409111" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body11">
    <inertial>
      <origin xyz="0.0001353309203297333 0.00020113732933197252 6.106813204863076e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.539584589888111e-08" ixy="5.669148281241756e-10" ixz="-7.659875880381483e-10" iyy="7.100114008366816e-08" iyz="1.8861122889760345e-08" izz="5.696514835636873e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0006766546016486665 0.00018468016569140775 -0.00026557821158347815" rpy="0.0 1.9327524441011659 0.266441866816716" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00020525162024211374 0.000142729717956658" rpy="0.0 0.9631717048638664 1.5707963267948966" />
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
    <axis xyz="0.9022061355315554 0.246240220921877 -0.3541042821113042" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body12">
    <inertial>
      <origin xyz="0.0 0.0006157548607263412 0.000428189153869974" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.0489399154569729e-25" ixz="7.29421273800672e-26" iyy="4.263128726948882e-09" iyz="1.1912353411751433e-09" izz="3.378451791211806e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006157548607263412 0.000428189153869974" rpy="0.0 0.9631717048638664 1.5707963267948966" />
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
    <axis xyz="0.0 0.821006480968455 0.5709188718266319" />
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
    <axis xyz="0.4313050996791214 -0.5150865090527409 0.7407170844409111" />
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
    <axis xyz="0.9022061355315554 0.246240220921877 -0.3541042821113042" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body15">
    <inertial>
      <origin xyz="0.0032700001837282027 -0.003905200704771348 0.005615850598600397" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043083" />
      <inertia ixx="0.012517488012891672" ixy="0.003298264274702902" ixz="-0.004743049282666025" iyy="0.011340317905967812" iyz="0.005664390936001293" izz="0.007133629401297495" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.03881745897112089 -0.046357785814746644 0.06666453759968194" rpy="0.0 0.7366592151142688 -0.8736951909705971" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999985" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body14" />
    <child link="leg5_body15" />
    <axis xyz="0.0 0.821006480968455 0.5709188718266319" />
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
  <joint name="leg5_passive_sph1" type="revolute">
    <origin xyz="0.07763491794224178 -0.09271557162949329 0.13332907519936388" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body15" />
    <child link="leg5_body16" />
    <axis xyz="0.4313050996791214 -0.5150865090527409 0.7407170844409111" />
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
  <joint name="leg5_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body16" />
    <child link="leg5_body17" />
    <axis xyz="-0.7667064706034796 -0.6419978099142984 0.0" />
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
  <joint name="leg5_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body17" />
    <child link="leg5_body18" />
    <axis xyz="0.4755387459771694 -0.5679125815273905 -0.6718170888101583" />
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
    <origin xyz="0.04749901599174541 0.03665847077846967 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body18" />
    <child link="leg5_platform" />
  </joint>
  <link name="leg6_body1">
    <inertial>
      <origin xyz="-0.03930397692261105 -0.008989539795923727 0.07104253754520255" rpy="0.0 0.0 0.0" />
      <mass value="0.2248148835650085" />
      <inertia ixx="0.0010349882065292355" ixy="-7.02782300062966e-05" ixz="0.0005553948152158634" iyy="0.0013261840690888893" iyz="0.00012702897225039963" izz="0.0003383733917266278" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05533309338161087 -0.012655692475216071 0.10001540993664274" rpy="0.0 0.5162037221287102 -2.9167418860553647" />
      <geometry>
        <cylinder radius="0.009" length="0.23000000000000004" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.11078647609666002 -0.025338897325378265 0.20024824467749555" rpy="0.0 0.5162037221287102 -2.9167418860553647" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_actuated" type="revolute">
    <origin xyz="0.03344413330799057 -0.1462241086390249 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="0.22296088871993713 -0.9748273909268327 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="-8.282854181088621e-05 0.0001822777965752961 0.00014971385218855748" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.408715623314648e-08" ixy="-2.0404440029115274e-09" ixz="-1.2360598869849572e-09" iyy="8.363746957248286e-08" iyz="3.6881336453852145e-09" izz="4.5637508533288665e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003608680003148534 -8.253712483836568e-05 0.0006522744126302786" rpy="0.0 0.5162037221287102 -2.9167418860553647" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.331867718489442e-05 0.00024848152692871154 2.4073712078127215e-05" rpy="0.0 1.4743520352164887 1.624345355112639" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_crank_tx" type="prismatic">
    <origin xyz="-0.11066618676322174 -0.025311384950432142 0.20003081987328547" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body1" />
    <child link="leg6_body2" />
    <axis xyz="-0.48115733375313785 -0.11004949978448755 0.8696992168403714" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="-0.00018299399778401966 0.0001490889161572269 -8.23753109498565e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.457838661276148e-08" ixy="-1.5672989799345376e-10" ixz="1.722764343335836e-08" iyy="4.5821568616373904e-08" iyz="2.1928989804144393e-10" izz="5.296217910978261e-08" />
    </inertial>
    <visual>
      <origin xyz="-3.995603155468326e-05 0.0007454445807861346 7.222113623438164e-05" rpy="0.0 1.4743520352164887 1.624345355112639" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00021875348934135379 0.0 -0.00012102442274591607" rpy="0.0 2.0761280061178438 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_crank_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="-0.05327470873957768 0.9939261077148461 0.09629484831250885" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <inertial>
      <origin xyz="-0.0006562604680240613 0.0 -0.0003630732682377482" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.495917242618926e-09" ixy="-2.3829635415075293e-25" ixz="1.0765261326688918e-09" iyy="2.5500798443040483e-09" iyz="-1.3183642825714372e-25" izz="3.145663275541762e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006562604680240613 0.0 -0.0003630732682377482" rpy="0.0 2.0761280061178438 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_crank_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="-0.8750139573654151 0.0 -0.4840976909836643" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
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
  <joint name="leg6_virtual_crank_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body4" />
    <child link="leg6_body5" />
    <axis xyz="-0.48115733375313785 -0.11004949978448755 0.8696992168403714" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg6_virtual_crank_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body5" />
    <child link="leg6_body6" />
    <axis xyz="-0.05327470873957768 0.9939261077148461 0.09629484831250885" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body7">
    <inertial>
      <origin xyz="-0.0012938212482076121 -0.00029592062967254 0.0023386016326936094" rpy="0.0 0.0 0.0" />
      <mass value="6.758295275685811" />
      <inertia ixx="0.09594167050106459" ixy="-0.006018934794767446" ixz="0.047566439533788626" iyy="0.12088095695002021" iyz="0.010879316410686162" izz="0.03628053294836532" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.05533309338161086 -0.012655692475216071 0.10001540993664274" rpy="0.0 0.5162037221287102 -2.9167418860553647" />
      <geometry>
        <cylinder radius="0.009" length="0.23000000000000004" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_crank_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_body7" />
    <axis xyz="-0.8750139573654151 0.0 -0.4840976909836643" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body8">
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
  <joint name="leg6_passive_hooke1" type="revolute">
    <origin xyz="-0.11066618676322172 -0.025311384950432142 0.20003081987328547" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body7" />
    <child link="leg6_body8" />
    <axis xyz="0.22296088871993713 -0.9748273909268327 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body9">
    <inertial>
      <origin xyz="0.029595085495419508 0.022601742401805534 0.046054660823763936" rpy="0.0 0.0 0.0" />
      <mass value="0.19046156789800403" />
      <inertia ixx="0.0005328712422465941" ixy="-0.0001319651227860509" ixz="-0.00026890001940701834" iyy="0.0006048868437711077" iyz="-0.00020535872320485713" izz="0.00028721729422661013" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.044972645314070324 0.03434557216175989 0.06998459006335728" rpy="0.0 0.6799461847805606 0.6522110862534783" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999994" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.09007021464290195 0.06878654869063577 0.14016358176577945" rpy="0.0 0.6799461847805606 0.6522110862534783" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_hooke2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body8" />
    <child link="leg6_body9" />
    <axis xyz="-0.7851616492267826 -0.17958085783163477 0.5926819552541929" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body10">
    <inertial>
      <origin xyz="3.36932280898256e-05 0.00024210669008990093 5.243202260641543e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.574057776195502e-08" ixy="-7.283272907489152e-09" ixz="3.6371581914113743e-09" iyy="7.855824841408146e-08" iyz="-1.1333931219534306e-08" izz="4.906330816288153e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0003747720442839195 0.0002862131013479992 0.0005832049171946442" rpy="0.0 0.6799461847805606 0.6522110862534783" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-5.157647595869788e-05 0.00023108008727537634 -8.026120104064173e-05" rpy="0.0 1.897628811431214 1.7903943728999745" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tx" type="prismatic">
    <origin xyz="0.08994529062814065 0.06869114432351978 0.13996918012671455" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body9" />
    <child link="leg6_body10" />
    <axis xyz="0.499696059045226 0.3816174684639989 0.7776065562595256" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body11">
    <inertial>
      <origin xyz="-0.00019920065936991136 0.00013864805236522582 5.996511387400297e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.23264489385748e-08" ixy="-4.91037336276689e-10" ixz="-1.834525349921364e-08" iyy="4.5494722097530625e-08" iyz="-7.108343078826483e-10" izz="5.554096330281259e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00015472942787609365 0.000693240261826129 -0.00024078360312192518" rpy="0.0 1.897628811431214 1.7903943728999745" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0002103184672433658 0.0 0.00013515229312298501" rpy="0.0 0.9996352784919127 3.141592653589793" />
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
    <axis xyz="-0.2063059038347915 0.9243203491015054 -0.3210448041625669" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body12">
    <inertial>
      <origin xyz="-0.0006309554017300974 0.0 0.00040545687936895504" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.348749400107798e-09" ixy="-2.2027349142388536e-25" ixz="-1.1558391339743167e-09" iyy="2.5500798443040483e-09" iyz="1.4154946957508954e-25" izz="3.29283111805289e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006309554017300974 0.0 0.00040545687936895504" rpy="0.0 0.9996352784919127 3.141592653589793" />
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
    <axis xyz="-0.8412738689734631 0.0 0.5406091724919401" />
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
    <axis xyz="0.499696059045226 0.3816174684639989 0.7776065562595256" />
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
    <axis xyz="-0.2063059038347915 0.9243203491015054 -0.3210448041625669" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body15">
    <inertial>
      <origin xyz="0.003788515846675132 0.0028932864297676114 0.005895533309781535" rpy="0.0 0.0 0.0" />
      <mass value="1.4680825833043087" />
      <inertia ixx="0.011572188139381524" ixy="-0.0028310976735927704" ixz="-0.005768813784279144" iyy="0.013117166067140373" iyz="-0.004405638332636077" izz="0.006302081113635106" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.044972645314070324 0.03434557216175989 0.06998459006335728" rpy="0.0 0.6799461847805606 0.6522110862534783" />
      <geometry>
        <cylinder radius="0.009" length="0.17999999999999994" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body14" />
    <child link="leg6_body15" />
    <axis xyz="-0.8412738689734631 0.0 0.5406091724919401" />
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
  <joint name="leg6_passive_sph1" type="revolute">
    <origin xyz="0.08994529062814065 0.06869114432351978 0.13996918012671455" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body15" />
    <child link="leg6_body16" />
    <axis xyz="0.49969605904522607 0.38161746846399897 0.7776065562595257" />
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
  <joint name="leg6_passive_sph2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body16" />
    <child link="leg6_body17" />
    <axis xyz="0.6069451348973403 -0.7947437343096512 0.0" />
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
  <joint name="leg6_passive_sph3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body17" />
    <child link="leg6_body18" />
    <axis xyz="0.6179979383453633 0.471964516185994 -0.6287511778614823" />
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
    <origin xyz="0.007997658962171588 0.05946458989284965 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body18" />
    <child link="leg6_platform" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 -0.04900243199131928" rpy="0.0 0.0 0.0" />
      <mass value="15.305362805928928" />
      <inertia ixx="0.07502554722189599" ixy="0.0" ixz="0.0" iyy="0.07502554722189599" iyz="0.0" izz="0.04854965305067207" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.060000000000000005" length="0.01" />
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
