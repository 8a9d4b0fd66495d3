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
</robot>
