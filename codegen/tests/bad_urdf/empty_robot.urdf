<?xml version="1.0"?>
<!-- A <robot> with no links at all. -->
<robot name="arm">
</robot>
