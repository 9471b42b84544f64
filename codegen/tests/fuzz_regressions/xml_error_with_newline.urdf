<?xml version="1.0"?>
<!-- Found by the fuzz campaign (a deleted '>'): roxmltree's message quoted the newline it found, so the
     diagnostic "malformed xml: expected '>' not '<newline>'" spanned two lines and the CLI's first line
     was cut. The message now escapes control characters. -->
<robot name="r">
  <link name="a">
    <inertial>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/
    </inertial>
  </link>
</robot>
