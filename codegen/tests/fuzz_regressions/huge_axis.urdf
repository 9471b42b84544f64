<!-- Found by review while writing the fuzz test: the axis 1e200 0 0 is a valid direction, but its Euclidean
     norm overflowed to infinity and the normalised axis became 0 0 0: a joint that silently does not move.
     Check and chain now scale by the largest component first. This one must generate code. -->
<robot name="r">
  <link name="a"/>
  <link name="b"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="1e200 0 0"/></joint>
</robot>
