<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: each trajectory point has exactly as many values as the node set has nodes. -->
<Scene name="Bad">
    <Robot name="Arm">
        <File>../robots/arm3.xml</File>
    </Robot>
    <Trajectory Robot="TestArm3" RobotNodeSet="Arm" name="Short">
        <Point><c value="0"/><c value="0"/><c value="0"/></Point>
        <Point><c value="0"/><c value="0"/></Point>
    </Trajectory>
</Scene>
