<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: a GraspSet needs name, RobotType and EndEffector. -->
<ManipulationObject name="Box">
    <GraspSet name="grasps" EndEffector="Hand">
        <Grasp name="g1" quality="1"><Transform><Translation x="0" y="0" z="10"/></Transform></Grasp>
    </GraspSet>
</ManipulationObject>
