<?xml version="1.0"?>
<!-- A Panda-like 7-axis arm: the joint frames of Franka Emika's published
     modified-DH table (Craig's convention; d1 0.333, d3 0.316, a4 0.0825,
     a5 -0.0825, d5 0.384, a7 0.088, flange 0.107 m) and its joint limits,
     written as URDF joints (joint i's origin is RotX(alpha_{i-1})
     TransX(a_{i-1}) TransZ(d_i), its axis z). The collision shapes are
     simple cylinders and spheres sized by eye from the link lengths, not
     Franka's meshes. Velocity and effort limits are informative only (this
     library does not use them). Sources and conventions: docs/robot.md. -->
<robot name="panda">
  <link name="link0">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.333"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="link1">
    <!-- the column above the base, and the joint-2 housing along y -->
    <collision>
      <origin xyz="0 0 -0.075"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
    </collision>
    <collision>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="link2">
    <!-- the upper arm runs along -y to joint 3 -->
    <collision>
      <origin xyz="0 -0.19 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="link3">
    <!-- the top of the upper arm, and the elbow housing around joint 4's axis (-y) -->
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="link4">
    <!-- the start of the forearm, which runs along +y and steps back by a5 -->
    <collision>
      <origin xyz="-0.04 0.09 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="link5">
    <!-- the forearm tube, below the wrist along -z -->
    <collision>
      <origin xyz="0 0 -0.17"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="link6">
    <!-- the joint-6 housing, and the arm out to joint 7 along +x -->
    <collision>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.055 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
    </collision>
  </link>

  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="link7">
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.107"/>
  </joint>
  <link name="flange"/>
</robot>
