<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.8, second file (robot_howto7b.xml): imported by 3_1_8_multiple_files.xml and
     usable as an independent robot. Verbatim apart from indentation. -->
<Robot Type="robot2" RootNode="node1">

    <RobotNode name="node1">
        <Child name="node2"/>
        <Child name="node3"/>
    </RobotNode>

    <RobotNode name="node2">
        <Transform>
            <Translation x="0" y="500" z="0"/>
        </Transform>
        <Visualization enable="true">
            <CoordinateAxis type="Inventor" enable="true" scaling="1" text="TCP1"/>
        </Visualization>
    </RobotNode>

    <RobotNode name="node3">
        <Transform>
            <Translation x="0" y="-500" z="0"/>
        </Transform>
        <Visualization enable="true">
            <CoordinateAxis type="Inventor" enable="true" scaling="1" text="TCP2"/>
        </Visualization>
    </RobotNode>

</Robot>
