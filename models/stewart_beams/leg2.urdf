<?xml version="1.0"?>
<robot name="stewart_beams_leg2">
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
      <origin xyz="-0.05976682063553858 -0.0023539114674203587 0.06442385013870629" rpy="0.0 0.0 0.0" />
      <mass value="0.10752163688764138" />
      <inertia ixx="0.0007218251171689574" ixy="-2.4007587638943296e-05" ixz="0.0006570600677425304" iyy="0.0013304425158794568" iyz="2.587825840150955e-05" izz="0.0006231298773452314" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.15461310579103812 -0.00608942484918785 0.1666605559914777" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.005281129253066197 0.009795590003044245 0.005692634741898354" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.2359830099086143e-05" ixy="-2.840660814625708e-06" ixz="5.926966645872578e-06" iyy="1.6215093268905812e-05" iyz="3.062005050131822e-06" izz="1.1469556251595485e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.02549509098039062 -0.0010041221263488418 0.02748166797443309" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022763882123508976 0.012495518035392516 0.00024537643376467045" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.00746765669484506 0.007497310821235509 -0.00665390366158999" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.719144242315179e-05" ixy="-2.6352296460532525e-06" ixz="-7.149861990922451e-07" iyy="5.763459291909928e-06" iyz="-2.886657718944235e-06" izz="1.708957790452572e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.0006829164637052693 0.037486554106177544 0.0007361293012940113" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.009163841752630008 0.0 -0.00850141190231099" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.027491525257890025 0.0 -0.02550423570693297" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="4.4602639887649883e-07" ixy="2.7242211705438887e-23" ixz="-2.063692518405307e-07" iyy="6.684759388124704e-07" iyz="2.5272944370893987e-23" izz="4.770245736288035e-07" />
    </inertial>
    <visual>
      <origin xyz="-0.027491525257890025 0.0 -0.02550423570693297" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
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
      <origin xyz="0.004598396631324574 0.000181107484840607 -0.004956703607530231" rpy="0.0 0.0 0.0" />
      <mass value="3.5566987759232047" />
      <inertia ixx="0.02935722739390324" ixy="-0.0009163428143067328" ixz="0.02507924913984668" iyy="0.05258747394586248" iyz="0.000987744228600882" izz="0.025590140288822838" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.02841119985878765 0.0011189728421157697 -0.030625000000000013" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.3462535465042599" />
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
      <origin xyz="-0.3813909412073291 -0.015021051823264442 0.4111089159390701" rpy="0.0 0.0 0.0" />
      <mass value="0.18547757001937581" />
      <inertia ixx="0.0013775541882000996" ixy="-4.6374992468463505e-05" ixz="0.0012692302180107376" iyy="0.0025532086398615123" iyz="4.998853098094036e-05" izz="0.0011869065032959318" />
    </inertial>
    <visual>
      <origin xyz="-0.3531106268163608 -0.013907233894867397 0.380625" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.3462535465042599" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.4793125327486113 -0.01887768590193948 0.5166605559914776" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.005281129253066197 0.009795590003044245 0.005692634741898354" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.2359830099086143e-05" ixy="-2.8406608146257076e-06" ixz="5.926966645872578e-06" iyy="1.6215093268905812e-05" iyz="3.0620050501318216e-06" izz="1.1469556251595485e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.02549509098039062 -0.0010041221263488416 0.02748166797443309" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022763882123508968 0.012495518035392516 0.0002453764337646704" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.00746765669484506 0.007497310821235509 -0.00665390366158999" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.719144242315179e-05" ixy="-2.6352296460532525e-06" ixz="-7.149861990922451e-07" iyy="5.763459291909928e-06" iyz="-2.886657718944235e-06" izz="1.708957790452572e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.000682916463705269 0.037486554106177544 0.0007361293012940112" rpy="0.0 1.5511649511590695 1.5890119495888801" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.009163841752630008 0.0 -0.00850141190231099" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="-0.027491525257890025 0.0 -0.02550423570693297" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="4.4602639887649883e-07" ixy="2.7242211705438887e-23" ixz="-2.063692518405307e-07" iyy="6.684759388124704e-07" iyz="2.5272944370893987e-23" izz="4.770245736288035e-07" />
    </inertial>
    <visual>
      <origin xyz="-0.027491525257890025 0.0 -0.02550423570693297" rpy="0.0 2.3187130236334887 3.141592653589793" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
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
</robot>
