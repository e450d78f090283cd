<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.3 "Joints". iv/joint.iv replaced by the equivalent primitive
     (cylinder r = 40, h = 500, centred 250 mm along y). -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
        <Child name="joint_1"/>
    </RobotNode>

    <RobotNode name="joint_1">
        <Transform>
            <Translation x="0" y="500" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
        </Joint>
        <Visualization>
            <!-- was: <File type="Inventor">iv/joint.iv</File> -->
            <Primitives>
                <Cylinder radius="40" height="500">
                    <Transform>
                        <Translation x="0" y="250" z="0"/>
                    </Transform>
                </Cylinder>
            </Primitives>
        </Visualization>
    </RobotNode>

</Robot>
