<robot name="orphan">
  <link name="tip"/>
  <joint name="j" type="prismatic"><parent link="nowhere"/><child link="tip"/><axis xyz="1 0 0"/></joint>
</robot>
