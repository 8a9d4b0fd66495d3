<?xml version="1.0"?>
<robot name="stewart_beams_leg4">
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
</robot>
