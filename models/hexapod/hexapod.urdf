<?xml version="1.0"?>
<robot name="hexapod">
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
      <mass value="17.176657833502198" />
      <inertia ixx="0.869711441636328" ixy="0.0" ixz="0.0" iyy="0.869711441636328" iyz="0.0" izz="1.7391366056420976" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.005" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.45" length="0.01" />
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
    <origin xyz="0.4431634888554936 0.07814167995011866 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg2_body1" />
    <axis xyz="-0.23209164897911502 -0.9726939222973254 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="-0.0009803345494428055 0.00023391475665232914 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.741252182309425e-05" ixy="1.2131958944233308e-06" ixz="9.696877631594285e-06" iyy="3.220753730830474e-05" iyz="-2.3137435814855205e-06" izz="1.400363798087341e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.07876688002359844 0.01879433463143305 0.15022006250265812" rpy="0.0 0.49440750206805767 2.9073651533883864" />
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
    <axis xyz="0.8562138354444344 -0.20429867648159133 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body3">
    <inertial>
      <origin xyz="-5.9004602755889884e-05 0.00021530291934065553 0.00011253048376778096" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.40297816613971e-08" ixy="1.9304777589736224e-09" ixz="-1.1947711466307579e-09" iyy="8.365043636702698e-08" iyz="-3.6817059343486353e-09" izz="4.568191631049392e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.0003461648821559946 8.259738904144971e-05 0.0006601875079744102" rpy="0.0 0.49440750206805767 2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="1.2785467094136289e-05 0.000248479301915457 -2.4383772283876335e-05" rpy="0.0 1.6684867251208362 1.5193868078709765" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_tx" type="prismatic">
    <origin xyz="-0.07865149172954644 0.018766802168419236 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="-0.4615531762079928 0.11012985205526628 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
    <inertial>
      <origin xyz="-0.00016945615125329538 0.0001490875811492742 -0.00010750584146677272" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.533343433722593e-08" ixy="9.698929795118445e-11" ixz="1.6730210785836794e-08" iyy="4.582152530828382e-08" iyz="-2.5169192179910424e-10" izz="5.220717469340826e-08" />
    </inertial>
    <visual>
      <origin xyz="3.835640128240887e-05 0.000745437905746371 -7.3151316851629e-05" rpy="0.0 1.6684867251208362 1.5193868078709765" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022140928938722146 1.734723475976807e-21 -0.00011609447262055867" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="0.051141868376545156 0.993917207661828 -0.09753508913550533" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body5">
    <inertial>
      <origin xyz="-0.0006642278681616644 5.2041704279304214e-21 -0.00034828341786167605" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.543451340545942e-09" ixy="-2.4411760223842066e-25" ixz="1.0452109450038862e-09" iyy="2.5500798443040483e-09" iyz="-1.2800142382327893e-25" izz="3.0981291776147453e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006642278681616644 5.2041704279304214e-21 -0.00034828341786167605" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="-0.8856371575488858 6.938893903907228e-18 -0.46437789048223466" />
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
    <axis xyz="-0.4615531762079928 0.11012985205526628 0.8802500106325468" />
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
    <axis xyz="0.051141868376545156 0.993917207661828 -0.09753508913550533" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body8">
    <inertial>
      <origin xyz="0.0 7.789519380133672e-19 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.019351511623744166" ixy="0.0011831862627173758" ixz="0.009457015522136538" iyy="0.02402791753452651" iyz="-0.002256510785807951" izz="0.006274310131869753" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 3.469446951953614e-18 0.0" rpy="0.0 0.49440750206805767 2.9073651533883864" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body7" />
    <child link="leg2_body8" />
    <axis xyz="-0.8856371575488858 6.938893903907228e-18 -0.46437789048223466" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body9">
    <inertial>
      <origin xyz="-0.23595514837513692 0.056300567132316987 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.0010811794992452775" ixy="6.960461607792838e-05" ixz="0.0005563383850903936" iyy="0.001356283638214064" iyz="-0.00013274627323777864" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="-0.23595447518863932 0.05630040650525772 0.44999999999999996" rpy="0.0 0.49440750206805767 2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.23606986348269132 0.056327938968271526 0.4502200625026581" rpy="0.0 0.49440750206805767 2.9073651533883864" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.07865149172954644 -0.018766802168419236 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body8" />
    <child link="leg2_body9" />
    <axis xyz="-0.4615531762079928 0.11012985205526625 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body10">
    <inertial>
      <origin xyz="-5.900460275588988e-05 0.0002153029193406555 0.00011253048376778096" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.40297816613971e-08" ixy="1.9304777589736224e-09" ixz="-1.1947711466307579e-09" iyy="8.365043636702698e-08" iyz="-3.6817059343486353e-09" izz="4.568191631049392e-08" />
    </inertial>
    <visual>
      <origin xyz="-0.00034616488215599456 8.259738904144969e-05 0.0006601875079744102" rpy="0.0 0.49440750206805767 2.9073651533883864" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="1.2785467094136282e-05 0.000248479301915457 -2.4383772283876328e-05" rpy="0.0 1.6684867251208362 1.5193868078709765" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.23595447518863932 0.05630040650525771 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body9" />
    <child link="leg2_body10" />
    <axis xyz="-0.46155317620799274 0.11012985205526624 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body11">
    <inertial>
      <origin xyz="-0.00016945615125329538 0.0001490875811492742 -0.0001075058414667727" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="7.533343433722593e-08" ixy="9.698929795118445e-11" ixz="1.6730210785836794e-08" iyy="4.582152530828382e-08" iyz="-2.5169192179910424e-10" izz="5.220717469340826e-08" />
    </inertial>
    <visual>
      <origin xyz="3.835640128240884e-05 0.000745437905746371 -7.315131685162898e-05" rpy="0.0 1.6684867251208362 1.5193868078709765" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.00022140928938722146 0.0 -0.00011609447262055865" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="0.05114186837654513 0.993917207661828 -0.0975350891355053" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body12">
    <inertial>
      <origin xyz="-0.0006642278681616644 0.0 -0.00034828341786167594" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="4.543451340545942e-09" ixy="-2.4411760223842066e-25" ixz="1.0452109450038862e-09" iyy="2.5500798443040483e-09" iyz="-1.2800142382327893e-25" izz="3.0981291776147453e-09" />
    </inertial>
    <visual>
      <origin xyz="-0.0006642278681616644 0.0 -0.00034828341786167594" rpy="0.0 2.053728365662815 3.141592653589793" />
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
    <axis xyz="-0.8856371575488858 0.0 -0.4643778904822346" />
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
    <axis xyz="-0.46155317620799274 0.11012985205526624 0.8802500106325468" />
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
    <axis xyz="0.05114186837654513 0.993917207661828 -0.0975350891355053" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.015001732589194702" ixy="0.0009058179775498212" ixz="0.007240055893013018" iyy="0.018581872654866445" iyz="-0.0017275285394419402" izz="0.004990152349769031" />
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
    <axis xyz="-0.8856371575488858 0.0 -0.4643778904822346" />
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
    <origin xyz="-0.07865149172954641 0.01876680216841925 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body15" />
    <child link="leg2_body16" />
    <axis xyz="-0.4615531762079928 0.11012985205526625 0.8802500106325468" />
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
    <axis xyz="-0.23209164897911502 -0.9726939222973254 0.0" />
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
    <axis xyz="0.8562138354444344 -0.20429867648159133 0.47451018827987385" />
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
    <origin xyz="-0.12855752193730788 -0.1532088886237956 0.0" rpy="0.0 0.0 0.0" />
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
    <origin xyz="-0.15390906449655092 0.4228616793536588 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg3_body1" />
    <axis xyz="0.7263318223266532 0.6873442251707969 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="0.0006927433963023749 -0.0007320372456988772 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.9958124972664535e-05" ixy="2.682900558077692e-06" ixz="-6.852199535206794e-06" iyy="2.9661934158734467e-05" iyz="7.2408705756069754e-06" izz="1.4003637980873413e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.05565981124984589 -0.05881695176156078 0.15022006250265812" rpy="0.0 0.49440750206805767 -0.812970050995191" />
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
    <axis xyz="-0.6050347615148136 0.6393535943257935 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="0.00023798625481097598 -2.7915535718527237e-05 7.12970222841938e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="4.291409356276453e-09" ixz="-1.0960373878906948e-08" iyy="4.426708401326363e-08" iyz="-2.206098170775e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00024461387827415915 -0.000258488887324413 0.0006601875079744102" rpy="0.0 0.49440750206805767 -0.812970050995191" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518025 2.9727802182944208e-05 -7.592559913836029e-05" rpy="0.0 1.8793725282611933 0.12513248741315355" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_tx" type="prismatic">
    <origin xyz="0.05557827329042117 -0.058730788799119304 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="0.32615183769887884 -0.34465184976588403 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00020407042979708043 2.7362340181495373e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="3.026055274211436e-10" ixz="-6.920375914062161e-10" iyy="7.873851488021963e-08" iyz="1.3722973850804816e-08" izz="4.9032800330410045e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355408 8.918340654883262e-05 -0.00022777679741508086" rpy="0.0 1.8793725282611933 0.12513248741315355" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0002327921856091424 9.114712458063944e-05" rpy="0.0 1.1976054815292145 1.5707963267948966" />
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
    <axis xyz="0.9453173957807209 0.11891120873177682 -0.30370239655344117" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
    <inertial>
      <origin xyz="0.0 0.0006983765568274272 0.0002734413737419183" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="5.283099548536158e-26" iyy="4.753682886713627e-09" iyz="8.62795632539024e-10" izz="2.887897631447061e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006983765568274272 0.0002734413737419183" rpy="0.0 1.1976054815292145 1.5707963267948966" />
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
    <axis xyz="0.0 0.9311687424365696 0.36458849832255774" />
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
    <axis xyz="0.32615183769887884 -0.34465184976588403 0.8802500106325468" />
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
    <axis xyz="0.9453173957807209 0.11891120873177682 -0.30370239655344117" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body8">
    <inertial>
      <origin xyz="0.0 4.673711628080204e-18 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.021834146695908906" ixy="0.0026165362899312965" ixz="-0.0066827034254915395" iyy="0.021545282462361766" iyz="0.007061760293250023" izz="0.006274310131869754" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 2.0816681711721685e-17 0.0" rpy="0.0 0.49440750206805767 -0.8129700509951912" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="0.0 0.9311687424365696 0.36458849832255774" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="0.16673529557162617 -0.17619286908043663 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.001227228237727719" ixy="0.00015392589455557102" ixz="-0.00039313083742682336" iyy="0.0012102348997316227" iyz="0.0004154300379698013" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="0.1667348198712635 -0.17619236639735786 0.44999999999999996" rpy="0.0 0.49440750206805767 -0.8129700509951912" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.16681635783068824 -0.17627852935979932 0.4502200625026581" rpy="0.0 0.49440750206805767 -0.8129700509951912" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="-0.05557827329042117 0.058730788799119304 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="0.32615183769887884 -0.3446518497658841 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="0.00023798625481097604 -2.7915535718527247e-05 7.12970222841938e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="4.291409356276454e-09" ixz="-1.0960373878906948e-08" iyy="4.4267084013263625e-08" iyz="-2.206098170775e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0002446138782741592 -0.00025848888732441313 0.0006601875079744102" rpy="0.0 0.49440750206805767 -0.8129700509951912" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518025 2.972780218294422e-05 -7.592559913836029e-05" rpy="0.0 1.8793725282611933 0.1251324874131536" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="0.1667348198712635 -0.17619236639735786 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="0.3261518376988789 -0.34465184976588414 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00020407042979708043 2.736234018149541e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="3.026055274211437e-10" ixz="-6.920375914062161e-10" iyy="7.873851488021962e-08" iyz="1.3722973850804821e-08" izz="4.903280033041006e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355408 8.918340654883266e-05 -0.00022777679741508086" rpy="0.0 1.8793725282611933 0.1251324874131536" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-21 0.0002327921856091424 9.114712458063948e-05" rpy="0.0 1.1976054815292143 1.5707963267948966" />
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
    <axis xyz="0.9453173957807209 0.11891120873177688 -0.30370239655344117" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 0.0002734413737419184" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="5.283099548536162e-26" iyy="4.753682886713626e-09" iyz="8.627956325390244e-10" izz="2.8878976314470614e-09" />
    </inertial>
    <visual>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 0.0002734413737419184" rpy="0.0 1.1976054815292143 1.5707963267948966" />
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
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 0.3645884983225579" />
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
    <axis xyz="0.3261518376988789 -0.34465184976588414 0.8802500106325468" />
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
    <axis xyz="0.9453173957807209 0.11891120873177688 -0.30370239655344117" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.01690237625868572" ixy="0.002003155111764023" ixz="-0.005116111547425858" iyy="0.016681228985375423" iyz="0.005406308058447535" izz="0.004990152349769034" />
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
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 0.3645884983225579" />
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
    <origin xyz="0.05557827329042118 -0.05873078879911928 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="0.32615183769887884 -0.3446518497658841 0.8802500106325468" />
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
    <axis xyz="0.7263318223266532 0.6873442251707969 0.0" />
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
    <axis xyz="-0.6050347615148136 0.6393535943257935 0.47451018827987385" />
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
    <origin xyz="-0.06840402866513377 -0.18793852415718168 0.0" rpy="0.0 0.0 0.0" />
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
    <origin xyz="-0.2892544243589428 -0.3447199994035401 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg5_body1" />
    <axis xyz="-0.958423471305768 0.2853496971265287 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
    <inertial>
      <origin xyz="0.00028759115314043096 0.0009659520023512059 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="3.205944190133971e-05" ixy="-1.4697046636543607e-06" ixz="-2.844678096387494e-06" iyy="2.756061723005929e-05" iyz="-9.55461415709249e-06" izz="1.400363798087341e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.023107068773752577 0.07761128639299379 0.15022006250265812" rpy="0.0 0.49440750206805767 1.2814250513980041" />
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
    <axis xyz="-0.2511790739296209 -0.8436522708073847 0.4745101882798738" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
    <inertial>
      <origin xyz="0.00021846836765625528 5.57871743684856e-05 0.00010797853263307227" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.341459738709863e-08" ixy="-2.3419703475906107e-09" ixz="-4.5329867387199074e-09" iyy="4.406506770286582e-08" iyz="1.2808583846150312e-09" izz="4.588246924895356e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0001015510038818356 0.00034108627636586264 0.0006601875079744102" rpy="0.0 0.49440750206805767 1.2814250513980041" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002476977085998602 -1.5537601130858653e-05 -3.0073711202262218e-05" rpy="0.0 1.6913832054224225 -0.06264599708346326" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_tx" type="prismatic">
    <origin xyz="0.023073218439125298 0.0774975909675385 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.13540133850911412 0.4547817018211502 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
    <inertial>
      <origin xyz="0.0001486186251599161 0.00016836378442501064 -0.00010984598467702353" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5806336218638296e-08" ixy="-1.2329757293794842e-10" ixz="-3.059350047907331e-10" iyy="7.55376706278101e-08" iyz="-1.658327034918301e-08" izz="5.201812749246961e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007430931257995806 -4.6612803392575956e-05 -9.022113360678666e-05" rpy="0.0 1.6913832054224225 -0.06264599708346326" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0002221079313794073 -0.00011475219744458277" rpy="0.0 2.0476755180390893 1.5707963267948966" />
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
    <axis xyz="0.9907908343994408 -0.06215040452343461 -0.12029484480904887" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body5">
    <inertial>
      <origin xyz="0.0 0.0006663237941382219 -0.00034425659233374827" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2283031296128523e-25" ixz="-6.346035568192283e-26" iyy="4.556051085102693e-09" iyz="-1.0363862580803932e-09" izz="3.085529433057996e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006663237941382219 -0.00034425659233374827" rpy="0.0 2.0476755180390893 1.5707963267948966" />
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
    <axis xyz="0.0 0.8884317255176292 -0.45900878977833104" />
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
    <axis xyz="0.13540133850911412 0.4547817018211502 0.8802500106325468" />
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
    <axis xyz="0.9907908343994408 -0.06215040452343461 -0.12029484480904887" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body8">
    <inertial>
      <origin xyz="-1.5579038760267345e-18 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.023883485417752932" ixy="-0.0014333500272139222" ixz="-0.002774312096645" iyy="0.019495943740517732" iyz="-0.009318271079057971" izz="0.006274310131869753" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-6.938893903907228e-18 0.0 0.0" rpy="0.0 0.49440750206805767 1.2814250513980041" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body7" />
    <child link="leg5_body8" />
    <axis xyz="0.0 0.8884317255176292 -0.45900878977833104" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body9">
    <inertial>
      <origin xyz="0.06921985280351081 0.23249343621275356 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.0013477869692160164" ixy="-8.432127847764277e-05" ixz="-0.00016320754766357038" iyy="0.0010896761682433252" iyz="-0.0005481763112075799" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="0.06921965531737587 0.2324927729026155 0.44999999999999996" rpy="0.0 0.49440750206805767 1.2814250513980041" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.06925350565200317 0.23260646832807078 0.4502200625026581" rpy="0.0 0.49440750206805767 1.2814250513980043" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_slide" type="prismatic">
    <origin xyz="-0.023073218439125298 -0.0774975909675385 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body8" />
    <child link="leg5_body9" />
    <axis xyz="0.1354013385091141 0.4547817018211502 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body10">
    <inertial>
      <origin xyz="0.00021846836765625525 5.5787174368485606e-05 0.00010797853263307227" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.341459738709863e-08" ixy="-2.3419703475906094e-09" ixz="-4.5329867387199074e-09" iyy="4.406506770286582e-08" iyz="1.280858384615031e-09" izz="4.588246924895356e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00010155100388183554 0.00034108627636586264 0.0006601875079744102" rpy="0.0 0.49440750206805767 1.2814250513980043" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0002476977085998602 -1.5537601130858643e-05 -3.0073711202262198e-05" rpy="0.0 1.6913832054224225 -0.06264599708346322" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_virtual_rod_tx" type="prismatic">
    <origin xyz="0.0692196553173759 0.2324927729026155 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body9" />
    <child link="leg5_body10" />
    <axis xyz="0.13540133850911404 0.4547817018211502 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body11">
    <inertial>
      <origin xyz="0.0001486186251599161 0.0001683637844250106 -0.00010984598467702353" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.5806336218638296e-08" ixy="-1.2329757293794837e-10" ixz="-3.059350047907331e-10" iyy="7.55376706278101e-08" iyz="-1.658327034918301e-08" izz="5.201812749246961e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007430931257995806 -4.661280339257593e-05 -9.022113360678659e-05" rpy="0.0 1.6913832054224225 -0.06264599708346322" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00022210793137940728 -0.00011475219744458277" rpy="0.0 2.0476755180390893 1.5707963267948966" />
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
    <axis xyz="0.9907908343994408 -0.062150404523434566 -0.12029484480904878" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body12">
    <inertial>
      <origin xyz="0.0 0.0006663237941382219 -0.00034425659233374827" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.2283031296128523e-25" ixz="-6.346035568192283e-26" iyy="4.556051085102693e-09" iyz="-1.0363862580803932e-09" izz="3.085529433057996e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006663237941382219 -0.00034425659233374827" rpy="0.0 2.0476755180390893 1.5707963267948966" />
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
    <axis xyz="0.0 0.8884317255176291 -0.45900878977833104" />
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
    <axis xyz="0.13540133850911404 0.4547817018211502 0.8802500106325468" />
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
    <axis xyz="0.9907908343994408 -0.062150404523434566 -0.12029484480904878" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.01847129901821129" ixy="-0.0010973371342142008" ixz="-0.002123944345587162" iyy="0.015112306225849845" iyz="-0.007133836597889472" izz="0.00499015234976903" />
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
    <axis xyz="0.0 0.8884317255176291 -0.45900878977833104" />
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
    <origin xyz="0.02307321843912527 0.0774975909675385 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body15" />
    <child link="leg5_body16" />
    <axis xyz="0.1354013385091141 0.4547817018211502 0.8802500106325468" />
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
    <axis xyz="-0.958423471305768 0.2853496971265287 0.0" />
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
    <axis xyz="-0.2511790739296209 -0.8436522708073847 0.4745101882798738" />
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
    <origin xyz="0.1969615506024416 0.034729635533386094 0.0" rpy="0.0 0.0 0.0" />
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
    <origin xyz="-0.15390906449655084 -0.4228616793536588 0.0" rpy="0.0 0.0 0.0" />
    <parent link="base" />
    <child link="leg6_body1" />
    <axis xyz="-0.7263318223266533 0.6873442251707969 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="0.0006927433963023747 0.0007320372456988772 0.0018696426371933583" rpy="0.0 0.0 0.0" />
      <mass value="0.06678963149678827" />
      <inertia ixx="2.9958124972664535e-05" ixy="-2.682900558077691e-06" ixz="-6.852199535206793e-06" iyy="2.9661934158734467e-05" iyz="-7.2408705756069754e-06" izz="1.4003637980873413e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.05565981124984588 0.05881695176156078 0.15022006250265812" rpy="0.0 0.49440750206805767 0.8129700509951912" />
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
    <axis xyz="-0.6050347615148136 -0.6393535943257936 0.47451018827987385" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="0.00023798625481097604 2.7915535718527244e-05 7.129702228419381e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="-4.2914093562764504e-09" ixz="-1.0960373878906948e-08" iyy="4.426708401326362e-08" iyz="2.206098170774999e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0002446138782741591 0.000258488887324413 0.0006601875079744102" rpy="0.0 0.49440750206805767 0.8129700509951912" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518028 -2.97278021829442e-05 -7.592559913836028e-05" rpy="0.0 1.8793725282611933 -0.1251324874131535" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_tx" type="prismatic">
    <origin xyz="0.05557827329042116 0.058730788799119304 0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.3261518376988788 0.34465184976588403 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00016839706717754739 -0.00011847305914752771" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="-2.477264230664706e-10" ixz="-7.135248786551435e-10" iyy="7.872470842608675e-08" iyz="-1.3737901996924915e-08" izz="4.904660678454294e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355409 -8.91834065488326e-05 -0.00022777679741508083" rpy="0.0 1.8793725282611933 -0.1251324874131535" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.00023279218560914243 -9.114712458063945e-05" rpy="0.0 1.9439871720605788 1.5707963267948966" />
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
    <axis xyz="0.945317395780721 -0.1189112087317768 -0.3037023965534411" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body5">
    <inertial>
      <origin xyz="0.0 0.0006983765568274273 -0.00027344137374191835" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="-5.28309954853616e-26" iyy="4.753682886713627e-09" iyz="-8.627956325390244e-10" izz="2.8878976314470614e-09" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0006983765568274273 -0.00027344137374191835" rpy="0.0 1.9439871720605788 1.5707963267948966" />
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
    <axis xyz="0.0 0.9311687424365697 -0.3645884983225578" />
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
    <axis xyz="0.3261518376988788 0.34465184976588403 0.8802500106325468" />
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
    <axis xyz="0.945317395780721 -0.1189112087317768 -0.3037023965534411" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body8">
    <inertial>
      <origin xyz="0.0 -4.673711628080204e-18 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.5236813207786932" />
      <inertia ixx="0.02183414669590891" ixy="-0.002616536289931296" ixz="-0.006682703425491539" iyy="0.021545282462361766" iyz="-0.007061760293250025" izz="0.006274310131869755" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 -2.0816681711721685e-17 0.0" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.014" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_body_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body7" />
    <child link="leg6_body8" />
    <axis xyz="0.0 0.9311687424365697 -0.3645884983225578" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body9">
    <inertial>
      <origin xyz="0.16673529557162614 0.17619286908043663 0.45000128386598165" rpy="0.0 0.0 0.0" />
      <mass value="0.14248399011349822" />
      <inertia ixx="0.001227228237727719" ixy="-0.00015392589455557102" ixz="-0.0003931308374268233" iyy="0.0012102348997316227" iyz="-0.0004154300379698014" izz="0.0003118724020472978" />
    </inertial>
    <visual>
      <origin xyz="0.16673481987126348 0.17619236639735786 0.44999999999999996" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.007" length="0.3408122651250186" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.1668163578306882 0.17627852935979932 0.4502200625026581" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="-0.05557827329042116 -0.058730788799119304 -0.15" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body8" />
    <child link="leg6_body9" />
    <axis xyz="0.3261518376988788 0.3446518497658841 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body10">
    <inertial>
      <origin xyz="0.00023798625481097598 2.791553571852725e-05 7.12970222841938e-05" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="8.005730535460434e-08" ixy="-4.291409356276454e-09" ixz="-1.096037387890695e-08" iyy="4.4267084013263625e-08" iyz="2.206098170775e-09" izz="4.9037744971050016e-08" />
    </inertial>
    <visual>
      <origin xyz="0.00024461387827415915 0.00025848888732441313 0.0006601875079744102" rpy="0.0 0.49440750206805767 0.8129700509951913" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00023632934894518025 -2.9727802182944215e-05 -7.592559913836029e-05" rpy="0.0 1.8793725282611933 -0.12513248741315358" />
      <geometry>
        <cylinder radius="0.014" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_virtual_rod_tx" type="prismatic">
    <origin xyz="0.16673481987126348 0.17619236639735786 0.44999999999999996" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body9" />
    <child link="leg6_body10" />
    <axis xyz="0.32615183769887884 0.34465184976588414 0.8802500106325468" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body11">
    <inertial>
      <origin xyz="0.00014179760936710816 0.00016839706717754739 -0.00011847305914752774" rpy="0.0 0.0 0.0" />
      <mass value="0.0010390817701748244" />
      <inertia ixx="4.559081912828832e-08" ixy="-2.4772642306647083e-10" ixz="-7.135248786551435e-10" iyy="7.872470842608674e-08" iyz="-1.373790199692492e-08" izz="4.9046606784542955e-08" />
    </inertial>
    <visual>
      <origin xyz="0.0007089880468355408 -8.918340654883265e-05 -0.00022777679741508086" rpy="0.0 1.8793725282611933 -0.12513248741315358" />
      <geometry>
        <cylinder radius="0.007" length="0.0005" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-3.469446951953614e-21 0.0002327921856091424 -9.114712458063946e-05" rpy="0.0 1.943987172060579 1.5707963267948966" />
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
    <axis xyz="0.9453173957807209 -0.11891120873177685 -0.30370239655344117" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body12">
    <inertial>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 -0.0002734413737419184" rpy="0.0 0.0 0.0" />
      <mass value="0.00020781635403496485" />
      <inertia ixx="2.5500798443040483e-09" ixy="1.34931770623913e-25" ixz="-5.283099548536164e-26" iyy="4.753682886713626e-09" iyz="-8.627956325390247e-10" izz="2.887897631447062e-09" />
    </inertial>
    <visual>
      <origin xyz="-1.0408340855860843e-20 0.0006983765568274272 -0.0002734413737419184" rpy="0.0 1.943987172060579 1.5707963267948966" />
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
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 -0.36458849832255785" />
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
    <axis xyz="0.32615183769887884 0.34465184976588414 0.8802500106325468" />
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
    <axis xyz="0.9453173957807209 -0.11891120873177685 -0.30370239655344117" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.9570704219892596" />
      <inertia ixx="0.01690237625868572" ixy="-0.0020031551117640233" ixz="-0.005116111547425858" iyy="0.016681228985375423" iyz="-0.005406308058447535" izz="0.0049901523497690335" />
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
    <axis xyz="-1.3877787807814457e-17 0.9311687424365696 -0.36458849832255785" />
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
    <origin xyz="0.055578273290421164 0.05873078879911928 0.15000000000000002" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body15" />
    <child link="leg6_body16" />
    <axis xyz="0.3261518376988788 0.3446518497658841 0.8802500106325468" />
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
    <axis xyz="-0.7263318223266533 0.6873442251707969 0.0" />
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
    <axis xyz="-0.6050347615148136 -0.6393535943257936 0.47451018827987385" />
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
    <origin xyz="-0.0684040286651338 0.18793852415718168 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body18" />
    <child link="leg6_platform" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 -0.04609046814465814" rpy="0.0 0.0 0.0" />
      <mass value="43.39292006587698" />
      <inertia ixx="0.5417765387033359" ixy="0.0" ixz="0.0" iyy="0.5417765387033359" iyz="0.0" izz="0.8678584013175397" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.2" length="0.01" />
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
