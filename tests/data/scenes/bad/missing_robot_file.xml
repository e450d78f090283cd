<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the robot file does not exist. -->
<Scene name="Bad">
    <Robot name="Arm">
        <File>robots/no_such_robot.xml</File>
    </Robot>
</Scene>
