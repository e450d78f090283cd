<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: only manipulation objects carry grasp sets. -->
<Obstacle name="Wall">
    <GraspSet name="grasps" RobotType="Arm" EndEffector="Hand"/>
</Obstacle>
