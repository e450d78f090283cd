<?xml version="1.0" encoding="UTF-8"?>
<!-- A three-joint arm for the scene tests: base, two revolute joints, one prismatic joint, TCP. -->
<Robot Type="TestArm3" RootNode="Base">
    <RobotNode name="Base">
        <Child name="Joint1"/>
    </RobotNode>
    <RobotNode name="Joint1">
        <Transform><Translation x="0" y="0" z="100"/></Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-180" hi="180" units="degree"/>
        </Joint>
        <Child name="Joint2"/>
    </RobotNode>
    <RobotNode name="Joint2">
        <Transform><Translation x="300" y="0" z="0"/></Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-90" hi="90" units="degree"/>
        </Joint>
        <Child name="Slider"/>
    </RobotNode>
    <RobotNode name="Slider">
        <Transform><Translation x="200" y="0" z="0"/></Transform>
        <Joint type="prismatic">
            <TranslationDirection x="1" y="0" z="0"/>
            <Limits lo="0" hi="150" units="mm"/>
        </Joint>
        <Child name="TCP"/>
    </RobotNode>
    <RobotNode name="TCP">
        <Transform><Translation x="50" y="0" z="0"/></Transform>
    </RobotNode>
    <RobotNodeSet name="Arm" kinematicRoot="Base" tcp="TCP">
        <Node name="Joint1"/>
        <Node name="Joint2"/>
        <Node name="Slider"/>
    </RobotNodeSet>
</Robot>
