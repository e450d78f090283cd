<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the trajectory's node set must exist in the robot. -->
<Scene name="Bad">
    <Robot name="Arm">
        <File>../robots/arm3.xml</File>
    </Robot>
    <Trajectory Robot="TestArm3" RobotNodeSet="Legs">
        <Point><c value="0"/></Point>
    </Trajectory>
</Scene>
