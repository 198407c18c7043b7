<robot name="broken">
  <link name="a"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
</robot>
