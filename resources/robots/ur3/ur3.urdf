<?xml version="1.0"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- UR3 (CB3) for the SnapID viewer. Every joint frame is the standard DH frame of
     core/cell/Ur3Kinematics.h (docs/protocols.md §5.1): joint i+1 sits at Tz(d_i) Tx(a_i)
     Rx(alpha_i) in the frame of link i and turns about its z axis, so tool0 (the flange) is exactly
     the DH flange pose. Geometry is simple (cylinders) and only suggests the real arm; base.stl is
     a lathe profile of the base housing (it exercises the mesh loader). Units: metres, radians. -->
<robot name="ur3">
  <material name="ur_grey"><color rgba="0.80 0.81 0.83 1.0"/></material>
  <material name="ur_blue"><color rgba="0.36 0.58 0.78 1.0"/></material>
  <material name="ur_dark"><color rgba="0.22 0.23 0.25 1.0"/></material>

  <link name="base_link">
    <visual>
      <geometry><mesh filename="meshes/base.stl"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.14159"/>
  </joint>
  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0.121" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1519" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.046" length="0.11"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.1519" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.14159"/>
  </joint>
  <link name="upper_arm_link">
    <visual>
      <origin xyz="-0.121825 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.24365"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.24365 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.24365 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="28" velocity="3.14159"/>
  </joint>
  <link name="forearm_link">
    <visual>
      <origin xyz="-0.106625 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.21325"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.21325 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="12" velocity="6.28319"/>
  </joint>
  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 0.041175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.14235"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.11235" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="12" velocity="6.28319"/>
  </joint>
  <link name="wrist_2_link">
    <visual>
      <origin xyz="0 0 0.026675" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.11735"/></geometry>
      <material name="ur_grey"/>
    </visual>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.08535" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="12" velocity="6.28319"/>
  </joint>
  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 0.02495" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.1139"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0789" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0315" length="0.006"/></geometry>
      <material name="ur_dark"/>
    </visual>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0 0.0819" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
