<?xml version="1.0"?>
<robot name="rus6_beams_leg3">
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
</robot>
