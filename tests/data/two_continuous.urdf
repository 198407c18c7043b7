<?xml version="1.0"?>
<robot name="two_continuous">
  <link name="base"><collision><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
  <joint name="c1" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/></joint>
  <joint name="c2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0.05"/><axis xyz="0 0 1"/></joint>
</robot>
