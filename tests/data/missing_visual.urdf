<?xml version="1.0"?>
<robot name="missing_visual">
  <link name="base"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="arm">
    <visual><geometry><mesh filename="meshes/no_such_visual.stl"/></geometry></visual>
    <collision><origin xyz="0.2 0 0"/><geometry><cylinder radius="0.02" length="0.4"/></geometry></collision>
  </link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
</robot>
