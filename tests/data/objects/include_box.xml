<?xml version="1.0" encoding="UTF-8"?>
<!-- Loads box_with_grasps.xml, renames it and moves it: only <GlobalPose> applies on top of <File>. -->
<ManipulationObject name="RenamedBox">
    <File>box_with_grasps.xml</File>
    <GlobalPose>
        <Transform><Translation x="1" y="2" z="3"/></Transform>
    </GlobalPose>
</ManipulationObject>
