<!-- Found by the fuzz campaign: a joint 1e308 m from the previous one passed every check, and the derivation
     squared the distance to an infinite constant ("inf") in the generated code. Lengths, angles, masses and
     inertias are now refused beyond 1e6 (check::MAX_MAGNITUDE). -->
<robot name="scratch">
<link name="l0"></link>
<link name="l1"></link>
<link name="l2"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.9139252647159277"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j0" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1.3002602398818772"/></joint>
<joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1e308 0 0" rpy="-1.8672561634785516 -1.759596257316443 -0.29958769532648355"/><axis xyz="0 0 -1.474960779071257"/></joint>
</robot>
