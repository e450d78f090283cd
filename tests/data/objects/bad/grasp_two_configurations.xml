<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: a Grasp has at most one <Configuration>. -->
<ManipulationObject name="Box">
    <GraspSet name="grasps" RobotType="Arm" EndEffector="Hand">
        <Grasp name="g1" quality="1">
            <Transform><Translation x="0" y="0" z="10"/></Transform>
            <Configuration name="first"><Node name="Finger" value="0.1" unit="radian"/></Configuration>
            <Configuration name="second"><Node name="Finger" value="0.2" unit="radian"/></Configuration>
        </Grasp>
    </GraspSet>
</ManipulationObject>
