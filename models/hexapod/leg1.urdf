<?xml version="1.0"?>
<robot name="hexapod_leg1">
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
    <origin xyz="0.4431634888554936 -0.07814167995011866 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg1_body1" />
    <axis xyz="0.2320916489791151 -0.9726939222973254 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-0.0009803345494428055 -0.00023391475665232914 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.741252182309425e-05" ixy="-1.2131958944233308e-06" ixz="9.696877631594285e-06" iyy="3.220753730830474e-05" iyz="2.3137435814855205e-06" izz="1.400363798087341e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.07876688002359844 -0.01879433463143305 0.15022006250265812" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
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
    <axis xyz="0.8562138354444344 0.2042986764815914 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="-7.946135010650794e-05 0.00018226396372407564 0.00015154451942198308" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.40327249259882e-08" ixy="-1.9587270712550736e-09" ixz="-1.2003843864938162e-09" iyy="8.363678782576606e-08" iyz="3.735581541143069e-09" izz="4.569262158716373e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003461648821559946 -8.259738904144971e-05 0.0006601875079744102" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.2785467094136289e-05 0.000248479301915457 2.4383772283876335e-05" rpy="0.0 1.4731059284689572 1.6222058457188169" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_tx" type="prismatic">
    <origin xyz="-0.07865149172954644 -0.018766802168419236 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-0.4615531762079928 -0.11012985205526628 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
    <inertial>
      <origin xyz="-0.0001847987117662589 0.0001490875811492742 -7.824531472612113e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.533908193022441e-08" ixy="-1.5186840230585317e-10" ixz="1.672630602796618e-08" iyy="4.582152530828382e-08" iyz="2.2291643231726313e-10" izz="5.220152710040978e-08" />
    </inertial>
    <visual>
      <origin xyz="-3.835640128240887e-05 0.000745437905746371 7.3151316851629e-05" rpy="0.0 1.4731059284689572 1.6222058457188169" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022140928938722146 -1.734723475976807e-21 -0.00011609447262055867" rpy="0.0 2.053728365662815 -3.141592653589793" />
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
    <axis xyz="-0.051141868376545156 0.993917207661828 0.09753508913550533" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body5">
    <inertial>
      <origin xyz="-0.0006642278681616644 -5.2041704279304214e-21 -0.00034828341786167605" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.543451340545942e-09" ixy="2.4411760223842066e-25" ixz="1.0452109450038862e-09" iyy="2.5500798443040483e-09" iyz="1.2800142382327893e-25" izz="3.0981291776147453e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006642278681616644 -5.2041704279304214e-21 -0.00034828341786167605" rpy="0.0 2.053728365662815 -3.141592653589793" />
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
    <axis xyz="-0.8856371575488858 -6.938893903907228e-18 -0.46437789048223466" />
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
    <axis xyz="-0.4615531762079928 -0.11012985205526628 0.8802500106325468" />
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
    <axis xyz="-0.051141868376545156 0.993917207661828 0.09753508913550533" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body8">
    <inertial>
      <origin xyz="0.0 -2.336855814040102e-18 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.019351511623744166" ixy="-0.0011831862627173758" ixz="0.009457015522136538" iyy="0.02402791753452651" iyz="0.002256510785807951" izz="0.006274310131869753" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 -1.0408340855860843e-17 0.0" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body7" />
    <child link="leg1_body8" />
    <axis xyz="-0.8856371575488858 -6.938893903907228e-18 -0.46437789048223466" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body9">
    <inertial>
      <origin xyz="-0.23595514837513692 -0.056300567132317 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.0010811794992452775" ixy="-6.960461607792838e-05" ixz="0.0005563383850903936" iyy="0.001356283638214064" iyz="0.00013274627323777864" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="-0.23595447518863932 -0.056300406505257736 0.44999999999999996" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.23606986348269132 -0.056327938968271554 0.4502200625026581" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.07865149172954644 0.018766802168419236 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body8" />
    <child link="leg1_body9" />
    <axis xyz="-0.4615531762079928 -0.11012985205526629 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body10">
    <inertial>
      <origin xyz="-7.946135010650796e-05 0.00018226396372407564 0.00015154451942198308" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.40327249259882e-08" ixy="-1.9587270712550736e-09" ixz="-1.2003843864938168e-09" iyy="8.363678782576606e-08" iyz="3.735581541143077e-09" izz="4.5692621587163735e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003461648821559946 -8.259738904144974e-05 0.0006601875079744102" rpy="0.0 0.49440750206805767 -2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-1.2785467094136294e-05 0.000248479301915457 2.4383772283876345e-05" rpy="0.0 1.473105928468957 1.6222058457188169" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.23595447518863932 -0.056300406505257736 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body9" />
    <child link="leg1_body10" />
    <axis xyz="-0.4615531762079928 -0.11012985205526632 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body11">
    <inertial>
      <origin xyz="-0.00018479871176625893 0.0001490875811492742 -7.824531472612112e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.533908193022441e-08" ixy="-1.51868402305861e-10" ixz="1.672630602796618e-08" iyy="4.582152530828382e-08" iyz="2.229164323172596e-10" izz="5.220152710040978e-08" />
    </inertial>
    <visual>
      <origin xyz="-3.835640128240888e-05 0.000745437905746371 7.315131685162903e-05" rpy="0.0 1.473105928468957 1.6222058457188169" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022140928938722146 0.0 -0.00011609447262055867" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="-0.05114186837654517 0.993917207661828 0.09753508913550538" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body12">
    <inertial>
      <origin xyz="-0.0006642278681616644 0.0 -0.00034828341786167605" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.543451340545942e-09" ixy="-2.4411760223842066e-25" ixz="1.0452109450038862e-09" iyy="2.5500798443040483e-09" iyz="-1.2800142382327893e-25" izz="3.0981291776147453e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006642278681616644 0.0 -0.00034828341786167605" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="-0.8856371575488858 0.0 -0.46437789048223466" />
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
    <axis xyz="-0.4615531762079928 -0.11012985205526632 0.8802500106325468" />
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
    <axis xyz="-0.05114186837654517 0.993917207661828 0.09753508913550538" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.015001732589194702" ixy="-0.0009058179775498219" ixz="0.007240055893013018" iyy="0.018581872654866445" iyz="0.0017275285394419415" izz="0.004990152349769032" />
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
    <axis xyz="-0.8856371575488858 0.0 -0.46437789048223466" />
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
    <origin xyz="-0.07865149172954644 -0.01876680216841925 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body15" />
    <child link="leg1_body16" />
    <axis xyz="-0.4615531762079928 -0.11012985205526629 0.8802500106325468" />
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
    <axis xyz="0.2320916489791151 -0.9726939222973254 0.0" />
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
    <axis xyz="0.8562138354444344 0.2042986764815914 0.47451018827987385" />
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
    <origin xyz="-0.12855752193730785 0.15320888862379564 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body18" />
    <child link="leg1_platform" />
  </joint>
</robot>
