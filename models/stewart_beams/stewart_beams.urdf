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
    <axis xyz="0.19035897758523093 -0.9817145510038575 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-0.000862015441091865 -0.00016714876830656693 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.3949825101948506e-05" ixy="-7.625238037627081e-07" ixz="9.949335693125155e-06" iyy="3.7734436881541463e-05" iyz="1.9292220618089893e-06" izz="1.27099937966812e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.06926030186895248 -0.013429891853529668 0.1752319097630618" rpy="0.0 0.3827554670614617 -2.950064856099088" />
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
    <axis xyz="0.9106767556705369 0.17658442155391602 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="-6.022390821210889e-05 0.00018882967897051743 0.00015236939725401166" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.3760781957186204e-08" ixy="-1.0085661668480153e-09" ixz="-9.044176739957934e-10" iyy="8.390982053152044e-08" iyz="2.5517211269680144e-09" izz="4.569153185021137e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00027498656296794967 -5.3321162371209414e-05 0.0006957292891854252" rpy="0.0 0.3827554670614617 -2.950064856099088" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-6.533244523148703e-06 0.00024936738930594914 1.652942427115827e-05" rpy="0.0 1.5046303618958672 1.5969896087074045" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_tx" type="prismatic">
    <origin xyz="-0.0691686396812965 -0.013412118132739265 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-0.3666487506239329 -0.07109488316161254 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="-0.00018991841564542869 0.0001496204335835695 -6.359812303043913e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.86110648892386e-08" ixy="-9.27259176407789e-11" ixz="1.3908735778519477e-08" iyy="4.5838842026878414e-08" iyz="1.500108476468616e-10" izz="4.8912227422801006e-08" />
    </inertial>
    <visual>
      <origin xyz="-1.9599733569446107e-05 0.0007481021679178474 4.958827281347481e-05" rpy="0.0 1.5046303618958672 1.5969896087074045" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023249808616442435 -8.673617379884036e-22 -9.189472199141763e-05" rpy="0.0 1.9472006360541372 -3.141592653589793" />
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
    <axis xyz="-0.02613297809259481 0.9974695572237966 0.06611769708463308" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body5">
    <inertial>
      <origin xyz="-0.000697494258493273 -2.6020852139652107e-21 -0.0002756841659742529" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.748118532802746e-09" ixy="2.691821044271976e-25" ixz="8.68773406001805e-10" iyy="2.5500798443040483e-09" iyz="1.0639405708444545e-25" izz="2.893461985357943e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.000697494258493273 -2.6020852139652107e-21 -0.0002756841659742529" rpy="0.0 1.9472006360541372 -3.141592653589793" />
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
    <axis xyz="-0.9299923446576973 -3.469446951953614e-18 -0.3675788879656705" />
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
    <axis xyz="-0.3666487506239329 -0.07109488316161254 0.9276390522472336" />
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
    <axis xyz="-0.02613297809259481 0.9974695572237966 0.06611769708463308" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body8">
    <inertial>
      <origin xyz="5.3536499701867285e-18 -1.3384124925466821e-18 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.03386598072317499" ixy="-0.0009590168875885973" ixz="0.012513158150488764" iyy="0.038625840797950894" iyz="0.0024263590566663404" izz="0.007152903950003044" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="2.7755575615628914e-17 -6.938893903907228e-18 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 -2.950064856099088" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body7" />
    <child link="leg1_body8" />
    <axis xyz="-0.9299923446576973 -3.469446951953614e-18 -0.3675788879656705" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body9">
    <inertial>
      <origin xyz="-0.20750640236433487 -0.04023644811628052 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.001612489509940625" ixy="-4.84424269967322e-05" ixz="0.0006320720292296388" iyy="0.0018529223711040749" iyz="0.000122561680603941" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="-0.2075059190438894 -0.040236354398217815 0.525" rpy="0.0 0.3827554670614617 -2.950064856099088" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.20759758123154537 -0.04025412811900823 0.5252319097630617" rpy="0.0 0.3827554670614617 -2.9500648560990874" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.0691686396812965 0.013412118132739265 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body8" />
    <child link="leg1_body9" />
    <axis xyz="-0.3666487506239329 -0.07109488316161254 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body10">
    <inertial>
      <origin xyz="-6.0223908212108874e-05 0.00018882967897051743 0.00015236939725401166" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.3760781957186204e-08" ixy="-1.0085661668480151e-09" ixz="-9.044176739957934e-10" iyy="8.390982053152044e-08" iyz="2.5517211269680144e-09" izz="4.569153185021137e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0002749865629679496 -5.3321162371209414e-05 0.0006957292891854252" rpy="0.0 0.3827554670614617 -2.9500648560990874" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-6.533244523148702e-06 0.00024936738930594914 1.652942427115827e-05" rpy="0.0 1.5046303618958672 1.5969896087074045" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.20750591904388938 -0.04023635439821782 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body9" />
    <child link="leg1_body10" />
    <axis xyz="-0.3666487506239328 -0.07109488316161254 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body11">
    <inertial>
      <origin xyz="-0.00018991841564542869 0.0001496204335835695 -6.359812303043912e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.861106488923858e-08" ixy="-9.27259176407789e-11" ixz="1.390873577851947e-08" iyy="4.5838842026878414e-08" iyz="1.500108476468616e-10" izz="4.891222742280099e-08" />
    </inertial>
    <visual>
      <origin xyz="-1.9599733569446107e-05 0.0007481021679178474 4.958827281347481e-05" rpy="0.0 1.5046303618958672 1.5969896087074045" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023249808616442435 -8.673617379884036e-22 -9.189472199141762e-05" rpy="0.0 1.947200636054137 -3.141592653589793" />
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
    <axis xyz="-0.026132978092594808 0.9974695572237966 0.06611769708463308" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body12">
    <inertial>
      <origin xyz="-0.000697494258493273 -2.6020852139652107e-21 -0.00027568416597425284" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.748118532802746e-09" ixy="2.6918210442719756e-25" ixz="8.687734060018047e-10" iyy="2.5500798443040483e-09" iyz="1.0639405708444538e-25" izz="2.8934619853579423e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.000697494258493273 -2.6020852139652107e-21 -0.00027568416597425284" rpy="0.0 1.947200636054137 -3.141592653589793" />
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
    <axis xyz="-0.9299923446576973 -3.469446951953614e-18 -0.36757888796567045" />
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
    <axis xyz="-0.3666487506239328 -0.07109488316161254 0.9276390522472336" />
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
    <axis xyz="-0.026132978092594808 0.9974695572237966 0.06611769708463308" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.01982053064286784" ixy="-0.0005796085532581162" ixz="0.007562675471264591" iyy="0.02269728458469774" iyz="0.001466437641213261" izz="0.0036757390526980698" />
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
    <axis xyz="-0.9299923446576973 -3.469446951953614e-18 -0.36757888796567045" />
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
    <origin xyz="-0.06916863968129647 -0.013412118132739265 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body15" />
    <child link="leg1_body16" />
    <axis xyz="-0.3666487506239329 -0.07109488316161254 0.9276390522472336" />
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
    <axis xyz="0.19035897758523093 -0.9817145510038575 0.0" />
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
    <axis xyz="0.9106767556705369 0.17658442155391602 0.3734779628650856" />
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
    <origin xyz="-0.16349186160502674 0.1472087333989488 0.0" rpy="0.0 0.0 0.0" />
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
    <axis xyz="-0.19035897758523104 -0.9817145510038575 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="-0.000862015441091865 0.00016714876830656712 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.3949825101948506e-05" ixy="7.625238037627089e-07" ixz="9.949335693125155e-06" iyy="3.773443688154146e-05" iyz="-1.929222061808992e-06" izz="1.27099937966812e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.06926030186895248 0.013429891853529682 0.1752319097630618" rpy="0.0 0.3827554670614617 2.9500648560990874" />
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
    <axis xyz="0.9106767556705369 -0.17658442155391613 0.3734779628650856" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
    <inertial>
      <origin xyz="-4.977071697507096e-05 0.00021015814391900118 0.00012592231842015842" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.375958722631592e-08" ixy="9.858811593768306e-10" ixz="-9.013949471753213e-10" iyy="8.391866290727748e-08" iyz="-2.49432696213048e-09" izz="4.568388420532461e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00027498656296794967 5.332116237120944e-05 0.0006957292891854252" rpy="0.0 0.3827554670614617 2.9500648560990874" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="6.533244523148707e-06 0.00024936738930594914 -1.6529424271158283e-05" rpy="0.0 1.6369622916939262 1.5446030448823889" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_tx" type="prismatic">
    <origin xyz="-0.0691686396812965 0.013412118132739279 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="-0.3666487506239329 0.07109488316161258 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
    <inertial>
      <origin xyz="-0.00018207852221765024 0.0001496204335835695 -8.343343215582907e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.860803449417684e-08" ixy="3.489234793123753e-11" ixz="1.3911970420604407e-08" iyy="4.5838842026878414e-08" iyz="-1.728695296167041e-10" izz="4.891525781786278e-08" />
    </inertial>
    <visual>
      <origin xyz="1.959973356944612e-05 0.0007481021679178474 -4.958827281347485e-05" rpy="0.0 1.6369622916939262 1.5446030448823889" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023249808616442435 8.673617379884036e-22 -9.189472199141763e-05" rpy="0.0 1.9472006360541372 3.141592653589793" />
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
    <axis xyz="0.02613297809259483 0.9974695572237966 -0.06611769708463312" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body5">
    <inertial>
      <origin xyz="-0.000697494258493273 2.6020852139652107e-21 -0.0002756841659742529" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.748118532802746e-09" ixy="-2.691821044271976e-25" ixz="8.68773406001805e-10" iyy="2.5500798443040483e-09" iyz="-1.0639405708444545e-25" izz="2.893461985357943e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.000697494258493273 2.6020852139652107e-21 -0.0002756841659742529" rpy="0.0 1.9472006360541372 3.141592653589793" />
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
    <axis xyz="-0.9299923446576973 3.469446951953614e-18 -0.3675788879656705" />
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
    <axis xyz="-0.3666487506239329 0.07109488316161258 0.9276390522472336" />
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
    <axis xyz="0.02613297809259483 0.9974695572237966 -0.06611769708463312" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body8">
    <inertial>
      <origin xyz="5.3536499701867285e-18 3.3460312313667053e-19 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.03386598072317499" ixy="0.0009590168875885981" ixz="0.012513158150488764" iyy="0.038625840797950894" iyz="-0.002426359056666343" izz="0.007152903950003044" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="2.7755575615628914e-17 1.734723475976807e-18 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 2.9500648560990874" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body7" />
    <child link="leg2_body8" />
    <axis xyz="-0.9299923446576973 3.469446951953614e-18 -0.3675788879656705" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body9">
    <inertial>
      <origin xyz="-0.20750640236433487 0.04023644811628055 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.0016124895099406253" ixy="4.844242699673236e-05" ixz="0.0006320720292296388" iyy="0.001852922371104075" iyz="-0.0001225616806039413" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="-0.2075059190438894 0.04023635439821784 0.525" rpy="0.0 0.3827554670614617 2.9500648560990874" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.20759758123154537 0.040254128119008255 0.5252319097630617" rpy="0.0 0.3827554670614617 2.9500648560990874" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.0691686396812965 -0.013412118132739279 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body8" />
    <child link="leg2_body9" />
    <axis xyz="-0.3666487506239329 0.07109488316161258 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body10">
    <inertial>
      <origin xyz="-4.9770716975070954e-05 0.00021015814391900118 0.00012592231842015842" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.375958722631592e-08" ixy="9.858811593768306e-10" ixz="-9.013949471753213e-10" iyy="8.391866290727748e-08" iyz="-2.49432696213048e-09" izz="4.568388420532461e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0002749865629679496 5.332116237120944e-05 0.0006957292891854252" rpy="0.0 0.3827554670614617 2.9500648560990874" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="6.533244523148706e-06 0.00024936738930594914 -1.6529424271158283e-05" rpy="0.0 1.6369622916939262 1.5446030448823889" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.20750591904388938 0.04023635439821785 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body9" />
    <child link="leg2_body10" />
    <axis xyz="-0.3666487506239328 0.07109488316161258 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body11">
    <inertial>
      <origin xyz="-0.00018207852221765024 0.0001496204335835695 -8.343343215582905e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.860803449417682e-08" ixy="3.489234793123753e-11" ixz="1.39119704206044e-08" iyy="4.5838842026878414e-08" iyz="-1.728695296167041e-10" izz="4.8915257817862765e-08" />
    </inertial>
    <visual>
      <origin xyz="1.959973356944612e-05 0.0007481021679178474 -4.958827281347485e-05" rpy="0.0 1.6369622916939262 1.5446030448823889" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00023249808616442435 8.673617379884036e-22 -9.189472199141762e-05" rpy="0.0 1.947200636054137 3.141592653589793" />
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
    <axis xyz="0.026132978092594825 0.9974695572237966 -0.06611769708463312" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body12">
    <inertial>
      <origin xyz="-0.000697494258493273 2.6020852139652107e-21 -0.00027568416597425284" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.748118532802746e-09" ixy="-2.6918210442719756e-25" ixz="8.687734060018047e-10" iyy="2.5500798443040483e-09" iyz="-1.0639405708444538e-25" izz="2.8934619853579423e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.000697494258493273 2.6020852139652107e-21 -0.00027568416597425284" rpy="0.0 1.947200636054137 3.141592653589793" />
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
    <axis xyz="-0.9299923446576973 3.469446951953614e-18 -0.36757888796567045" />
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
    <axis xyz="-0.3666487506239328 0.07109488316161258 0.9276390522472336" />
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
    <axis xyz="0.026132978092594825 0.9974695572237966 -0.06611769708463312" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.01982053064286784" ixy="0.0005796085532581165" ixz="0.00756267547126459" iyy="0.02269728458469774" iyz="-0.0014664376412132619" izz="0.0036757390526980698" />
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
    <axis xyz="-0.9299923446576973 3.469446951953614e-18 -0.36757888796567045" />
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
    <origin xyz="-0.06916863968129647 0.013412118132739265 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body15" />
    <child link="leg2_body16" />
    <axis xyz="-0.3666487506239329 0.07109488316161258 0.9276390522472336" />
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
    <axis xyz="-0.19035897758523104 -0.9817145510038575 0.0" />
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
    <axis xyz="0.9106767556705369 -0.17658442155391613 0.3734779628650856" />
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
    <origin xyz="-0.16349186160502674 -0.14720873339894883 0.0" rpy="0.0 0.0 0.0" />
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
    <axis xyz="0.94536922922679 0.32600156507468625 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <inertial>
      <origin xyz="0.00028625264098116617 -0.0008301016545932864 0.0021809407107924897" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.744864892169206e-05" ixy="1.257523070413311e-06" ixz="-3.303912531494599e-06" iyy="3.4235613061797894e-05" iyz="9.580988491930131e-06" izz="1.2709993796681195e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.02299952341924185 -0.06669612681905647 0.1752319097630618" rpy="0.0 0.3827554670614617 -1.238725348687303" />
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
    <axis xyz="-0.3024117828569968 0.8769614158236373 0.37347796286508556" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
    <inertial>
      <origin xyz="0.0002167752116842599 -4.42990655328589e-05 0.00011638771581296611" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.354802438059853e-08" ixy="1.6338205424082127e-09" ixz="-4.292565513332199e-09" iyy="4.3783871226257415e-08" iyz="-9.998514308314418e-10" izz="4.603023873206204e-08" />
    </inertial>
    <visual>
      <origin xyz="9.13158003111926e-05 -0.00026480593041521824 0.0006957292891854252" rpy="0.0 0.3827554670614617 -1.238725348687303" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024814006452752676 1.0827650687730918e-05 -2.8447677530148658e-05" rpy="0.0 1.6848340454251782 0.043607574927125886" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_tx" type="prismatic">
    <origin xyz="0.02296908481913812 -0.06660785817558473 0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.12175440041492347 -0.3530745738869576 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
    <inertial>
      <origin xyz="0.00014888403871651603 0.00019341502577564866 5.4075602813691264e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5814926862802636e-08" ixy="1.3414819689138352e-10" ixz="-2.65470143348066e-10" iyy="7.896410494525538e-08" iyz="1.3517411594199049e-08" izz="4.858310253085999e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007444201935825803 3.248295206319275e-05 -8.534303259044598e-05" rpy="0.0 1.6848340454251782 0.043607574927125886" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023364804420376268 8.893026166472559e-05" rpy="0.0 1.2071108632808096 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="0.9925602581101071 0.043310602750923674 -0.11379071012059463" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
    <inertial>
      <origin xyz="0.0 0.0007009441326112881 0.0002667907849941768" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.3592574557665523e-25" ixz="5.17355587644598e-26" iyy="4.769915729577942e-09" iyz="8.449057932536976e-10" izz="2.8716647885827464e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007009441326112881 0.0002667907849941768" rpy="0.0 1.2071108632808096 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body4" />
    <child link="leg4_body5" />
    <axis xyz="0.0 0.9345921768150507 0.35572104665890236" />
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
  <joint name="leg4_virtual_body_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body5" />
    <child link="leg4_body6" />
    <axis xyz="0.12175440041492347 -0.3530745738869576 0.9276390522472336" />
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
  <joint name="leg4_virtual_body_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
    <child link="leg4_body7" />
    <axis xyz="0.9925602581101071 0.043310602750923674 -0.11379071012059463" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body8">
    <inertial>
      <origin xyz="-6.692062462733411e-19 -2.6768249850933643e-18 5.3536499701867285e-18" rpy="0.0 0.0 0.0" />
      <mass value="3.2520633316552625" />
      <inertia ixx="0.03826640876656692" ixy="0.00158157142781332" ixz="-0.0041552904934688845" iyy="0.034225412754558954" iyz="0.01204989236822874" izz="0.007152903950003042" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-18 -1.3877787807814457e-17 2.7755575615628914e-17" rpy="0.0 0.3827554670614617 -1.2387253486873033" />
      <geometry>
        <cylinder radius="0.014" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body7" />
    <child link="leg4_body8" />
    <axis xyz="0.0 0.9345921768150507 0.35572104665890236" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body9">
    <inertial>
      <origin xyz="0.068907414955414 -0.1998240399535696 0.5250012228240768" rpy="0.0 0.0 0.0" />
      <mass value="0.1576502862109915" />
      <inertia ixx="0.0018347665282133555" ixy="7.98892693376959e-05" ixz="-0.00020989448568129197" iyy="0.0016306453528313447" iyz="0.0006086712746364181" izz="0.0002631428110557864" />
    </inertial>
    <visual>
      <origin xyz="0.06890725445741434 -0.19982357452675426 0.525" rpy="0.0 0.3827554670614617 -1.2387253486873033" />
      <geometry>
        <cylinder radius="0.007" length="0.3773019248727341" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.06893769305751808 -0.19991184317022595 0.5252319097630617" rpy="0.0 0.3827554670614617 -1.2387253486873033" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="-0.02296908481913812 0.06660785817558473 -0.175" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body8" />
    <child link="leg4_body9" />
    <axis xyz="0.12175440041492344 -0.3530745738869576 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body10">
    <inertial>
      <origin xyz="0.0002167752116842599 -4.429906553285892e-05 0.00011638771581296613" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.354802438059853e-08" ixy="1.6338205424082116e-09" ixz="-4.292565513332191e-09" iyy="4.3783871226257415e-08" iyz="-9.998514308314414e-10" izz="4.603023873206204e-08" />
    </inertial>
    <visual>
      <origin xyz="9.131580031119255e-05 -0.0002648059304152183 0.0006957292891854252" rpy="0.0 0.3827554670614617 -1.2387253486873033" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00024814006452752676 1.0827650687730913e-05 -2.844767753014864e-05" rpy="0.0 1.684834045425178 0.043607574927125865" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_tx" type="prismatic">
    <origin xyz="0.06890725445741436 -0.1998235745267542 0.5249999999999999" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body9" />
    <child link="leg4_body10" />
    <axis xyz="0.1217544004149234 -0.3530745738869577 0.9276390522472336" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body11">
    <inertial>
      <origin xyz="0.00014888403871651603 0.00019341502577564866 5.407560281369129e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5814926862802636e-08" ixy="1.3414819689138344e-10" ixz="-2.654701433480655e-10" iyy="7.896410494525538e-08" iyz="1.3517411594199049e-08" izz="4.858310253085999e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007444201935825803 3.248295206319274e-05 -8.534303259044593e-05" rpy="0.0 1.684834045425178 0.043607574927125865" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023364804420376268 8.89302616647256e-05" rpy="0.0 1.2071108632808096 1.5707963267948966" />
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
    <axis xyz="0.9925602581101071 0.04331060275092365 -0.11379071012059457" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body12">
    <inertial>
      <origin xyz="0.0 0.0007009441326112881 0.0002667907849941768" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.3592574557665523e-25" ixz="5.17355587644598e-26" iyy="4.769915729577942e-09" iyz="8.449057932536976e-10" izz="2.8716647885827464e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0007009441326112881 0.0002667907849941768" rpy="0.0 1.2071108632808096 1.5707963267948966" />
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
    <axis xyz="0.0 0.9345921768150507 0.3557210466589024" />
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
    <axis xyz="0.1217544004149234 -0.3530745738869577 0.9276390522472336" />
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
    <axis xyz="0.9925602581101071 0.04331060275092365 -0.11379071012059457" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.964144155202911" />
      <inertia ixx="0.022480051830612535" ixy="0.0009558667204017968" ixz="-0.002511365485275881" iyy="0.02003776339695304" iyz="0.007282687899299218" izz="0.0036757390526980698" />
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
    <axis xyz="0.0 0.9345921768150507 0.3557210466589024" />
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
    <origin xyz="0.02296908481913809 -0.06660785817558476 0.17500000000000004" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body15" />
    <child link="leg4_body16" />
    <axis xyz="0.12175440041492344 -0.3530745738869576 0.9276390522472336" />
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
    <axis xyz="0.94536922922679 0.32600156507468625 0.0" />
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
    <axis xyz="-0.3024117828569968 0.8769614158236373 0.37347796286508556" />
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
    <origin xyz="0.2092324335849338 -0.06798373876248845 0.0" rpy="0.0 0.0 0.0" />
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
