<!-- Found by review: squares of 1e200 in the eigenvalue iteration overflowed, so the positive-semi-definite
     test ran on infinities. The tensor is now scaled before its eigenvalues are computed, and values beyond
     1e6 kg m^2 are refused. -->
<robot name="r">
  <link name="a"/>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1e200" ixy="1e200" ixz="0" iyy="1e200" iyz="0" izz="1e200"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
</robot>
