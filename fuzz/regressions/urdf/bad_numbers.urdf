<robot name="bad">
  <link name="base"><inertial><mass value="nan"/><inertia ixx="-1" ixy="0" ixz="0" iyy="1e400" iyz="0" izz="inf"/></inertial></link>
  <link name="tip"><inertial><mass value="-3"/><origin xyz="a b c"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 0 0"/><limit effort="-1" velocity="nan" lower="2" upper="-2"/></joint>
</robot>
