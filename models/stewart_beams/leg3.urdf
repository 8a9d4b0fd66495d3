<?xml version="1.0"?>
<robot name="stewart_beams_leg3">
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
      <origin xyz="-0.00649741468820534 -0.04592037370357649 0.06481231412963717" rpy="0.0 0.0 0.0" />
      <mass value="0.10752163688764138" />
      <inertia ixx="0.0010893090367590664" ixy="-5.091589597167542e-05" ixz="7.186302675169949e-05" iyy="0.0007366660081754168" iyz="0.000507890784606769" izz="0.00037967292631525503" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.016808413997487934 -0.11879319531970112 0.16766548855250624" rpy="0.0 0.6210995558192126 -1.7113563362568869" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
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
      <origin xyz="0.009355259086567229 -0.00479274874478193 0.0067645167523329094" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.572714911478003e-05" ixy="-2.7242450338790532e-06" ixz="3.845017160392178e-06" iyy="1.4048487969400152e-05" iyz="5.377266906695939e-06" izz="1.026884253540726e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.0030572613640237715 -0.02160714546977068 0.030496465657518675" rpy="0.0 0.6210995558192126 -1.7113563362568869" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.012458389199214978 -0.0005891495635347432 0.0008315295260364673" rpy="0.0 1.504224804019901 -0.04725418137809735" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_tx" type="prismatic">
    <origin xyz="-0.015789326876146675 -0.11159081349644423 0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body2" />
    <child link="leg3_body3" />
    <axis xyz="-0.08152696970730058 -0.5761905458605514 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body4">
    <inertial>
      <origin xyz="0.007475033519528987 0.007806063146249445 0.006280067837108475" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="5.835229363949602e-06" ixy="3.737398228499993e-06" ixz="1.4426812376910592e-06" iyy="1.6581684499172386e-05" iyz="-5.298626368092164e-07" izz="1.762756575646545e-05" />
    </inertial>
    <visual>
      <origin xyz="0.037375167597644934 -0.0017674486906042296 0.002494588578109402" rpy="0.0 1.504224804019901 -0.04725418137809735" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.010199441105462864 0.007226437651858242" rpy="0.0 0.9543796926108788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body3" />
    <child link="leg3_body4" />
    <axis xyz="0.9966711359371981 -0.047131965082779455 0.06652236208291738" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body5">
    <inertial>
      <origin xyz="0.0 0.030598323316388593 0.021679312955574726" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="6.684759388124704e-07" ixy="-1.6873685695240672e-23" ixz="-1.1955227386763298e-23" iyy="3.9290773895290623e-07" iyz="-1.9524367997510782e-07" izz="5.301432335523962e-07" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.030598323316388593 0.021679312955574726" rpy="0.0 0.9543796926108788 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body4" />
    <child link="leg3_body5" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486593" />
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
  <joint name="leg3_virtual_cylinder_rx" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body5" />
    <child link="leg3_body6" />
    <axis xyz="-0.08152696970730058 -0.5761905458605514 0.813239084200498" />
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
  <joint name="leg3_virtual_cylinder_ry" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body6" />
    <child link="leg3_body7" />
    <axis xyz="0.9966711359371981 -0.047131965082779455 0.06652236208291738" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body8">
    <inertial>
      <origin xyz="0.0004958991613098886 0.003504759338814828 -0.004946640127154593" rpy="0.0 0.0 0.0" />
      <mass value="3.211613669405231" />
      <inertia ixx="0.038460879628196526" ixy="-0.0017212616477132138" ixz="0.00242939988535409" iyy="0.026539437240692625" iyz="0.01716974457754665" izz="0.014470937048794302" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.00307014689258407 0.02169821373541972 -0.030625000000000013" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.014" length="0.31202386226857715" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_cylinder_rz" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body7" />
    <child link="leg3_body8" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486593" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body9">
    <inertial>
      <origin xyz="-0.041491877682794366 -0.29324317752347034 0.41388532812710654" rpy="0.0 0.0 0.0" />
      <mass value="0.17125059366412043" />
      <inertia ixx="0.0019388420119941106" ixy="-9.134377281731306e-05" ixz="0.00012892319509065348" iyy="0.0013061958791150286" iyz="0.0009111626057005031" izz="0.000665745694659323" />
    </inertial>
    <visual>
      <origin xyz="-0.03815753995068782 -0.26967779928307356 0.380625" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.007" length="0.31202386226857715" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="-0.0518958070555917 -0.3667727808673549 0.5176654885525062" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_actuated_slide" type="prismatic">
    <origin xyz="0.015789326876146675 0.11159081349644423 -0.1575" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body8" />
    <child link="leg3_body9" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body10">
    <inertial>
      <origin xyz="0.009355259086567229 -0.004792748744781931 0.0067645167523329094" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="1.572714911478003e-05" ixy="-2.7242450338790536e-06" ixz="3.845017160392177e-06" iyy="1.4048487969400152e-05" iyz="5.377266906695939e-06" izz="1.026884253540726e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.00305726136402377 -0.021607145469770682 0.030496465657518675" rpy="0.0 0.6210995558192126 -1.7113563362568867" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.012458389199214978 -0.0005891495635347429 0.0008315295260364668" rpy="0.0 1.504224804019901 -0.04725418137809733" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tx" type="prismatic">
    <origin xyz="-0.05087671993425044 -0.359570399044098 0.5075" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body9" />
    <child link="leg3_body10" />
    <axis xyz="-0.08152696970730053 -0.5761905458605515 0.813239084200498" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body11">
    <inertial>
      <origin xyz="0.007475033519528987 0.007806063146249445 0.006280067837108475" rpy="0.0 0.0 0.0" />
      <mass value="0.05195408850874121" />
      <inertia ixx="5.835229363949602e-06" ixy="3.7373982284999925e-06" ixz="1.44268123769106e-06" iyy="1.6581684499172386e-05" iyz="-5.298626368092167e-07" izz="1.762756575646545e-05" />
    </inertial>
    <visual>
      <origin xyz="0.037375167597644934 -0.0017674486906042288 0.0024945885781094005" rpy="0.0 1.504224804019901 -0.04725418137809733" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
    <visual>
      <origin xyz="0.0 0.010199441105462864 0.007226437651858243" rpy="0.0 0.9543796926108787 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.014" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_ty" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body10" />
    <child link="leg3_body11" />
    <axis xyz="0.9966711359371981 -0.047131965082779434 0.06652236208291734" />
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body12">
    <inertial>
      <origin xyz="0.0 0.030598323316388593 0.02167931295557473" rpy="0.0 0.0 0.0" />
      <mass value="0.010390817701748243" />
      <inertia ixx="6.684759388124704e-07" ixy="-1.6873685695240663e-23" ixz="-1.19552273867633e-23" iyy="3.9290773895290634e-07" iyz="-1.9524367997510787e-07" izz="5.301432335523962e-07" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.030598323316388593 0.02167931295557473" rpy="0.0 0.9543796926108787 1.5707963267948966" />
      <geometry>
        <cylinder radius="0.007" length="0.025" />
      </geometry>
      <material name="link1" />
    </visual>
  </link>
  <joint name="leg3_virtual_rod_tz" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body11" />
    <child link="leg3_body12" />
    <axis xyz="0.0 0.815955288437029 0.5781150121486595" />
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
    <axis xyz="-0.08152696970730053 -0.5761905458605515 0.813239084200498" />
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
    <axis xyz="0.9966711359371981 -0.047131965082779434 0.06652236208291734" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />
  </joint>
  <link name="leg3_body15">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="2.447686483533087" />
      <inertia ixx="0.04455330910991792" ixy="-0.0020729304724939556" ixz="0.002925747552043801" iyy="0.03019621166690596" iyz="0.02067767372091265" izz="0.01566201122252739" />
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
    <axis xyz="0.0 0.815955288437029 0.5781150121486595" />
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
    <origin xyz="-0.019298066181957035 -0.13638877205120958 0.1925" rpy="0.0 0.0 0.0" />
    <parent link="leg3_body15" />
    <child link="leg3_body16" />
    <axis xyz="-0.08152696970730056 -0.5761905458605515 0.813239084200498" />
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
    <axis xyz="-0.9901376954810543 0.14009762306144588 0.0" />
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
    <parent link="leg3_body18" />
    <child link="leg3_platform" />
  </joint>
</robot>
