<?xml version="1.0"?>
<robot name="hexapod_leg4">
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
    <origin xyz="-0.2892544243589427 0.3447199994035401 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg4_body1" />
    <axis xyz="0.9584234713057681 0.28534969712652847 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <inertial>
      <origin xyz="0.00028759115314043096 -0.0009659520023512059 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.205944190133971e-05" ixy="1.4697046636543607e-06" ixz="-2.844678096387494e-06" iyy="2.756061723005929e-05" iyz="9.55461415709249e-06" izz="1.400363798087341e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.023107068773752577 -0.07761128639299379 0.15022006250265812" rpy="0.0 0.49440750206805767 -1.2814250513980046" />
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
    <axis xyz="-0.2511790739296207 0.8436522708073848 0.4745101882798739" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
    <inertial>
      <origin xyz="0.00021846836765625525 -5.578717436848564e-05 0.00010797853263307228" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.341459738709863e-08" ixy="2.341970347590608e-09" ixz="-4.532986738719898e-09" iyy="4.406506770286582e-08" iyz="-1.2808583846150304e-09" izz="4.588246924895355e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00010155100388183548 -0.00034108627636586275 0.0006601875079744102" rpy="0.0 0.49440750206805767 -1.2814250513980046" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002476977085998602 1.5537601130858636e-05 -3.0073711202262177e-05" rpy="0.0 1.6913832054224223 0.06264599708346319" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_tx" type="prismatic">
    <origin xyz="0.023073218439125298 -0.0774975909675385 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.13540133850911396 -0.4547817018211503 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
    <inertial>
      <origin xyz="0.0001486186251599161 0.00018700890578204096 7.375753123430891e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5806336218638296e-08" ixy="1.7817667729262069e-10" ixz="-2.7758168224444414e-10" iyy="7.554455554926295e-08" iyz="1.6578385864276872e-08" izz="5.2011242571016746e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007430931257995806 4.661280339257591e-05 -9.022113360678653e-05" rpy="0.0 1.6913832054224223 0.06264599708346319" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.734723475976807e-21 0.00022210793137940728 0.0001147521974445828" rpy="0.0 1.0939171355507038 1.5707963267948966" />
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
    <axis xyz="0.9907908343994408 0.062150404523434545 -0.1202948448090487" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body5">
    <inertial>
      <origin xyz="-5.2041704279304214e-21 0.0006663237941382219 0.0003442565923337484" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2283031296128519e-25" ixz="6.346035568192283e-26" iyy="4.5560510851026916e-09" iyz="1.0363862580803935e-09" izz="3.0855294330579957e-09" />
    </inertial>
    <visual>
      <origin xyz="-5.2041704279304214e-21 0.0006663237941382219 0.0003442565923337484" rpy="0.0 1.0939171355507038 1.5707963267948966" />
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
    <axis xyz="-6.938893903907228e-18 0.8884317255176291 0.45900878977833115" />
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
    <axis xyz="0.13540133850911396 -0.4547817018211503 0.8802500106325468" />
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
    <axis xyz="0.9907908343994408 0.062150404523434545 -0.1202948448090487" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body8">
    <inertial>
      <origin xyz="-4.673711628080204e-18 -3.115807752053469e-18 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.023883485417752932" ixy="0.0014333500272139207" ixz="-0.002774312096644997" iyy="0.019495943740517732" iyz="0.009318271079057971" izz="0.006274310131869754" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-2.0816681711721685e-17 -1.3877787807814457e-17 0.0" rpy="0.0 0.49440750206805767 -1.2814250513980043" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body7" />
    <child link="leg4_body8" />
    <axis xyz="-6.938893903907228e-18 0.8884317255176291 0.45900878977833115" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body9">
    <inertial>
      <origin xyz="0.06921985280351078 -0.23249343621275362 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.0013477869692160164" ixy="8.432127847764274e-05" ixz="-0.0001632075476635702" iyy="0.0010896761682433254" iyz="0.0005481763112075799" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="0.06921965531737584 -0.23249277290261555 0.44999999999999996" rpy="0.0 0.49440750206805767 -1.2814250513980043" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.06925350565200311 -0.2326064683280708 0.4502200625026581" rpy="0.0 0.49440750206805767 -1.2814250513980043" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="-0.023073218439125298 0.0774975909675385 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body8" />
    <child link="leg4_body9" />
    <axis xyz="0.135401338509114 -0.4547817018211503 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body10">
    <inertial>
      <origin xyz="0.00021846836765625525 -5.5787174368485606e-05 0.00010797853263307227" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.341459738709863e-08" ixy="2.3419703475906094e-09" ixz="-4.5329867387199074e-09" iyy="4.406506770286582e-08" iyz="-1.280858384615031e-09" izz="4.588246924895356e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00010155100388183554 -0.00034108627636586264 0.0006601875079744102" rpy="0.0 0.49440750206805767 -1.2814250513980043" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002476977085998602 1.5537601130858643e-05 -3.0073711202262198e-05" rpy="0.0 1.6913832054224225 0.06264599708346322" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_virtual_rod_tx" type="prismatic">
    <origin xyz="0.06921965531737584 -0.23249277290261552 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body9" />
    <child link="leg4_body10" />
    <axis xyz="0.13540133850911404 -0.4547817018211502 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body11">
    <inertial>
      <origin xyz="0.0001486186251599161 0.000187008905782041 7.375753123430888e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5806336218638296e-08" ixy="1.781766772926208e-10" ixz="-2.775816822444447e-10" iyy="7.554455554926297e-08" iyz="1.657838586427687e-08" izz="5.201124257101673e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007430931257995806 4.661280339257593e-05 -9.022113360678659e-05" rpy="0.0 1.6913832054224225 0.06264599708346322" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00022210793137940728 0.00011475219744458277" rpy="0.0 1.093917135550704 1.5707963267948966" />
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
    <axis xyz="0.9907908343994408 0.062150404523434566 -0.12029484480904878" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body12">
    <inertial>
      <origin xyz="0.0 0.0006663237941382219 0.00034425659233374827" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.228303129612852e-25" ixz="6.346035568192281e-26" iyy="4.556051085102692e-09" iyz="1.0363862580803932e-09" izz="3.0855294330579953e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006663237941382219 0.00034425659233374827" rpy="0.0 1.093917135550704 1.5707963267948966" />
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
    <axis xyz="0.0 0.8884317255176291 0.45900878977833104" />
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
    <axis xyz="0.13540133850911404 -0.4547817018211502 0.8802500106325468" />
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
    <axis xyz="0.9907908343994408 0.062150404523434566 -0.12029484480904878" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.01847129901821129" ixy="0.0010973371342142008" ixz="-0.002123944345587162" iyy="0.015112306225849845" iyz="0.007133836597889472" izz="0.00499015234976903" />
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
    <axis xyz="0.0 0.8884317255176291 0.45900878977833104" />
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
    <origin xyz="0.02307321843912527 -0.0774975909675385 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body15" />
    <child link="leg4_body16" />
    <axis xyz="0.135401338509114 -0.4547817018211503 0.8802500106325468" />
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
    <axis xyz="0.9584234713057681 0.28534969712652847 0.0" />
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
    <axis xyz="-0.2511790739296207 0.8436522708073848 0.4745101882798739" />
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
    <origin xyz="0.1969615506024416 -0.03472963553338606 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body18" />
    <child link="leg4_platform" />
  </joint>
</robot>
