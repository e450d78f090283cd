<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: a scene node set names a node the robot does not have. -->
<Scene name="Bad">
    <Robot name="Arm">
        <File>../robots/arm3.xml</File>
        <RobotNodeSet name="Extra">
            <Node name="Joint1"/>
            <Node name="Elbow"/>
        </RobotNodeSet>
    </Robot>
</Scene>
