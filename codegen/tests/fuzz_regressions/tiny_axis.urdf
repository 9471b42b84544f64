<!-- Found by review: the axis 0 1e-200 0 has a direction, but its squared norm underflowed to zero (refused
     as a zero axis before, or divided by zero). This one must generate code. -->
<robot name="r">
  <link name="a"/>
  <link name="b"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 1e-200 0"/></joint>
</robot>
