<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.1 "Minimal Example": verbatim. -->
<Robot Type="DemoRobot" RootNode="root">
    <RobotNode name="root">
    </RobotNode>
</Robot>
