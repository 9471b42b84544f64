<?xml version="1.0"?>
<!DOCTYPE robot [ <!ENTITY a "aaaaaaaaaa"> <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"> ]>
<!-- A DTD with entities (the start of a "billion laughs"): refused, a URDF needs none. -->
<robot name="&b;">
  <link name="base"/>
</robot>
