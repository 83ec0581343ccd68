<?xml version="1.0"?>
<!-- A PA10-like 6-axis arm: the kinematics of the Mitsubishi PA10 model the
     seed paper planned with (shoulder 0.317 m above the base, upper arm
     0.450 m, forearm 0.480 m, wrist centre to flange 0.070 m), with simple
     cylinders as collision shapes. Zero is the arm standing straight up.
     Sources, conventions and the collision design: docs/robot.md.
     Velocity and effort limits are placeholders (URDF requires them; this
     library does not use them). -->
<robot name="pa10">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0892327760299634" upper="3.0892327760299634" effort="100" velocity="1"/>
  </joint>
  <link name="shoulder_link">
    <!-- column above the base, and the shoulder-pitch housing along y -->
    <collision>
      <origin xyz="0 0 0.2585"/>
      <geometry><cylinder radius="0.08" length="0.117"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.317" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.317"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5882496193148399" upper="1.5882496193148399" effort="100" velocity="1"/>
  </joint>
  <link name="upper_arm_link">
    <!-- the tube from the shoulder housing to the elbow, and the elbow housing -->
    <collision>
      <origin xyz="0 0 0.2225"/>
      <geometry><cylinder radius="0.06" length="0.285"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.45" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.45"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3911010752322315" upper="2.3911010752322315" effort="100" velocity="1"/>
  </joint>
  <link name="forearm_link">
    <collision>
      <origin xyz="0 0 0.16"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="forearm_roll" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.25"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.4505895925855405" upper="4.4505895925855405" effort="100" velocity="1"/>
  </joint>
  <link name="wrist_link">
    <!-- the forearm's upper tube, and the wrist-pitch housing along y around the wrist centre -->
    <collision>
      <origin xyz="0 0 0.07"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.23" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0 0 0.23"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="100" velocity="1"/>
  </joint>
  <link name="wrist_pitch_link"/>

  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="flange_plate_link"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.4505895925855405" upper="4.4505895925855405" effort="100" velocity="1"/>
  </joint>
  <link name="flange_plate_link">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="flange_plate_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <link name="flange"/>
</robot>
