<?xml version="1.0"?>
<robot name="stewart">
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
    <axis xyz="-0.616396948321556 -0.7874355860004507 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body2">
    <inertial>
      <origin xyz="-0.09028383602447378 0.07067331220184091 0.16022957288793693" rpy="0.0 0.0 0.0" />
      <mass value="0.7814746301199724" />
      <inertia ixx="0.010985514472558931" ixy="0.0022692161289555664" ixz="0.005144735966167115" iyy="0.012108075281601665" iyz="-0.004027249473919187" izz="0.00475387041191658" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.09860646208757637 0.07718818325735724 0.175" rpy="0.0 0.6210995558192126 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.014" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body1" />
    <child link="leg1_body2" />
    <axis xyz="0.640373394825889 -0.5012780897570038 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body3">
    <inertial>
      <origin xyz="-0.2958193862627291 0.2315645497720717 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.178879066009831" />
      <inertia ixx="0.0021839632734490036" ixy="0.0004534711417835544" ixz="0.0010281036094285587" iyy="0.0024082913686456374" iyz="-0.0008047895455537335" izz="0.0009386562657516663" />
    </inertial>
    <visual>
      <origin xyz="-0.2958193862627291 0.23156454977207172 0.5249999999999999" rpy="0.0 0.6210995558192126 2.4774338685295043" />
      <geometry>
        <cylinder radius="0.007" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg1_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body2" />
    <child link="leg1_body3" />
    <axis xyz="-0.4582321652820099 0.35869969979036237 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg1_body4">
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
    <origin xyz="-0.3944258483503055 0.30875273302942896 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body3" />
    <child link="leg1_body4" />
    <axis xyz="-0.4582321652820099 0.35869969979036237 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg1_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body4" />
    <child link="leg1_body5" />
    <axis xyz="0.616396948321556 0.7874355860004507 0.0" />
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
  <joint name="leg1_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body5" />
    <child link="leg1_body6" />
    <axis xyz="-0.640373394825889 0.5012780897570038 -0.5819297139077325" />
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
    <origin xyz="-0.04574057197990708 -0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg1_body6" />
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
    <axis xyz="0.039354409401159564 -0.9992253151620439 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body2">
    <inertial>
      <origin xyz="-0.149897717370611 -0.005903709652057477 0.16157774459691016" rpy="0.0 0.0 0.0" />
      <mass value="0.8599682927696575" />
      <inertia ixx="0.01004931270574964" ixy="-0.0003372605469913982" ixz="0.00923043336072578" iyy="0.018599219505407535" iyz="0.00036353988226290636" izz="0.00866283393624584" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.1623497134787866 -0.006394130526375816 0.175" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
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
      <origin xyz="-0.48704914043635983 -0.019182391579127447 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.19850248167225226" />
      <inertia ixx="0.0020326403721010566" ixy="-6.864323277106173e-05" ixz="0.001878686349204768" iyy="0.003772817952477123" iyz="7.399191213543733e-05" izz="0.0017504479076809235" />
    </inertial>
    <visual>
      <origin xyz="-0.48704914043635983 -0.019182391579127447 0.5249999999999999" rpy="0.0 0.7483031123085786 -3.102228078617095" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg2_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body2" />
    <child link="leg2_body3" />
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg2_body4">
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
    <origin xyz="-0.6493988539151464 -0.025576522105503263 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body3" />
    <child link="leg2_body4" />
    <axis xyz="-0.6798690928104165 -0.02677659003596911 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg2_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body4" />
    <child link="leg2_body5" />
    <axis xyz="-0.039354409401159564 0.9992253151620439 0.0" />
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
  <joint name="leg2_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg2_body5" />
    <child link="leg2_body6" />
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
    <parent link="leg2_body6" />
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
    <axis xyz="0.9901376954810543 -0.14009762306144588 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body2">
    <inertial>
      <origin xyz="-0.016062965724146075 -0.11352475164922342 0.16022957288793693" rpy="0.0 0.0 0.0" />
      <mass value="0.7814746301199724" />
      <inertia ixx="0.013792633893693888" ixy="-0.0006485249755158729" ixz="0.0009153323687079737" iyy="0.00930095586046671" iyz="0.006469096779423794" izz="0.004753870411916581" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.01754369652905187 -0.1239897927738269 0.175" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.014" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body1" />
    <child link="leg3_body2" />
    <axis xyz="0.11393286267715681 0.8052186727054041 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body3">
    <inertial>
      <origin xyz="-0.05263108958715561 -0.37196937832148075 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.178879066009831" />
      <inertia ixx="0.0027449268735141715" ixy="-0.00012959865628034807" ixz="0.0001829163864353873" iyy="0.001847327768580469" iyz="0.001292758616264473" izz="0.0009386562657516663" />
    </inertial>
    <visual>
      <origin xyz="-0.05263108958715561 -0.3719693783214807 0.5249999999999999" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.007" length="0.4303777410601064" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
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
    <origin xyz="-0.07017478611620748 -0.49595917109530757 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg3_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="-0.9901376954810543 0.14009762306144588 0.0" />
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
  <joint name="leg3_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="-0.11393286267715681 -0.8052186727054041 -0.5819297139077325" />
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
    <origin xyz="0.2092324335849338 0.06798373876248841 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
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
    <axis xyz="0.8456773023342623 0.5336945758733593 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body2">
    <inertial>
      <origin xyz="0.08006162122055466 -0.1268633763862203 0.16157774459691016" rpy="0.0 0.0 0.0" />
      <mass value="0.8599682927696575" />
      <inertia ixx="0.01616966660410428" ixy="0.0038708485177422203" ixz="-0.0049300514536913705" iyy="0.0124788656070529" iyz="0.007812019837196446" izz="0.00866283393624584" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.08671233621034832 -0.13740191090656617 0.175" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body1" />
    <child link="leg4_body2" />
    <axis xyz="-0.3911151235708681 0.6197499423003858 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body3">
    <inertial>
      <origin xyz="0.26013700863104494 -0.4122057327196985 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.19850248167225226" />
      <inertia ixx="0.0032783267740054793" ixy="0.000787840612236436" ixz="-0.0010034220501862583" iyy="0.0025271315505727013" iyz="0.0015899941480866538" izz="0.0017504479076809235" />
    </inertial>
    <visual>
      <origin xyz="0.26013700863104494 -0.4122057327196985 0.5249999999999999" rpy="0.0 0.7483031123085786 -1.0078329762238996" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg4_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body2" />
    <child link="leg4_body3" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg4_body4">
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
    <origin xyz="0.3468493448413933 -0.5496076436262647 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body3" />
    <child link="leg4_body4" />
    <axis xyz="0.3631237536030788 -0.5753956106037164 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg4_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body4" />
    <child link="leg4_body5" />
    <axis xyz="-0.8456773023342623 -0.5336945758733593 0.0" />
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
  <joint name="leg4_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body5" />
    <child link="leg4_body6" />
    <axis xyz="0.3911151235708681 -0.6197499423003858 -0.6803961854190639" />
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
    <origin xyz="-0.04574057197990707 0.21519247216143722 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg4_body6" />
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
    <axis xyz="-0.3737407471594986 0.9275332090618965 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body2">
    <inertial>
      <origin xyz="0.10634680174861982 0.04285143944738251 0.16022957288793693" rpy="0.0 0.0 0.0" />
      <mass value="0.7814746301199723" />
      <inertia ixx="0.009862236264988071" ixy="-0.0016206911534396935" ixz="-0.006060068334875085" iyy="0.013231353489172513" iyz="-0.0024418473055046064" izz="0.0047538704119165776" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.11615015861662821 0.04680160951646966 0.17499999999999996" rpy="0.0 0.6210995558192126 0.383038766136309" />
      <geometry>
        <cylinder radius="0.014" length="0.43037774106010634" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body1" />
    <child link="leg5_body2" />
    <axis xyz="-0.7543062575030458 -0.3039405829484006 0.5819297139077325" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body3">
    <inertial>
      <origin xyz="0.34845047584988464 0.14040482854940897 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.17887906600983097" />
      <inertia ixx="0.0019594918161787846" ixy="-0.00032387248550320633" ixz="-0.0012110199958639456" iyy="0.0026327628259158547" iyz="-0.00048796907071073977" izz="0.000938656265751666" />
    </inertial>
    <visual>
      <origin xyz="0.34845047584988464 0.14040482854940897 0.5249999999999999" rpy="0.0 0.6210995558192126 0.383038766136309" />
      <geometry>
        <cylinder radius="0.007" length="0.43037774106010634" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg5_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body2" />
    <child link="leg5_body3" />
    <axis xyz="0.5397591349893104 0.21749084607018918 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg5_body4">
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
    <origin xyz="0.4646006344665129 0.18720643806587867 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body3" />
    <child link="leg5_body4" />
    <axis xyz="0.5397591349893104 0.21749084607018918 0.813239084200498" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg5_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body4" />
    <child link="leg5_body5" />
    <axis xyz="0.3737407471594986 -0.9275332090618965 0.0" />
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
  <joint name="leg5_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body5" />
    <child link="leg5_body6" />
    <axis xyz="0.7543062575030458 0.3039405829484006 -0.5819297139077325" />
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
    <origin xyz="-0.16349186160502674 0.1472087333989488 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg5_body6" />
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
    <axis xyz="-0.8850317117354218 0.4655307392886847 0.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body2">
    <inertial>
      <origin xyz="0.06983609615005633 0.13276708603827778 0.16157774459691016" rpy="0.0 0.0 0.0" />
      <mass value="0.8599682927696575" />
      <inertia ixx="0.01675381900688185" ixy="-0.0035335879707508247" ixz="-0.004300381907034411" iyy="0.011894713204275332" iyz="-0.00817555971945935" izz="0.00866283393624584" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.07563737726843828 0.14379604143294197 0.175" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.014" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_passive_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body1" />
    <child link="leg6_body2" />
    <axis xyz="-0.3411616322406402 -0.6485906039668545 0.6803961854190639" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body3">
    <inertial>
      <origin xyz="0.22691213180531483 0.43138812429882584 0.5249999999999999" rpy="0.0 0.0 0.0" />
      <mass value="0.19850248167225226" />
      <inertia ixx="0.0033972203407607346" ixy="-0.0007191973794653747" ixz="-0.0008752642990185096" iyy="0.0024082379838174465" iyz="-0.0016639860602220907" izz="0.0017504479076809235" />
    </inertial>
    <visual>
      <origin xyz="0.22691213180531483 0.4313881242988259 0.5249999999999999" rpy="0.0 0.7483031123085786 1.086562126169296" />
      <geometry>
        <cylinder radius="0.007" length="0.4775910986265654" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg6_actuated_slide" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body2" />
    <child link="leg6_body3" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg6_body4">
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
    <origin xyz="0.3025495090737531 0.5751841657317679 0.7" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body3" />
    <child link="leg6_body4" />
    <axis xyz="0.3167453392073378 0.6021722006396855 0.7328444793182158" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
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
  <joint name="leg6_passive_s2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body4" />
    <child link="leg6_body5" />
    <axis xyz="0.8850317117354218 -0.4655307392886847 0.0" />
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
  <joint name="leg6_passive_s3" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body5" />
    <child link="leg6_body6" />
    <axis xyz="0.3411616322406402 0.6485906039668545 -0.6803961854190639" />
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
    <origin xyz="-0.16349186160502674 -0.14720873339894883 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg6_body6" />
    <child link="leg6_platform" />
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="4.105433279711143" />
      <inertia ixx="0.04970995462850244" ixy="0.0" ixz="0.0" iyy="0.04970995462850244" iyz="0.0" izz="0.09935148536900969" />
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
