<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.6 "Coordinate Systems" has text but no XML. This file shows what the text says:
     a RobotNode's GlobalPose = parent GlobalPose * Transform (here Translation then rollpitchyaw,
     right-multiplied in document order) * joint motion. Coordinate axes are enabled on every node. -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
        <Visualization>
            <CoordinateAxis enable="true" scaling="1" text="root"/>
        </Visualization>
        <Child name="joint_1"/>
    </RobotNode>

    <!-- fixed part: move 300 mm along x, then turn 90 degree about the (new) z; then the joint about y -->
    <RobotNode name="joint_1">
        <Transform>
            <Translation x="300" y="0" z="0"/>
            <rollpitchyaw roll="0" pitch="0" yaw="90" units="degree"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-90" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <CoordinateAxis enable="true" scaling="1" text="joint_1"/>
        </Visualization>
        <Child name="tcp"/>
    </RobotNode>

    <!-- 200 mm along the local x of joint_1 (after its rotation) -->
    <RobotNode name="tcp">
        <Transform>
            <Translation x="200" y="0" z="0"/>
        </Transform>
        <Visualization>
            <CoordinateAxis enable="true" scaling="1" text="tcp"/>
        </Visualization>
    </RobotNode>

</Robot>
