<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.5 "Denavit-Hartenberg Parameters". The DH tags sit inside <Transform> (a DH inside
     <Joint> is deprecated). Meshes replaced by equivalent primitives: joint2.iv = cylinder
     r 40, h 500 turned by 1.57 rad about x and centred 250 mm along z; ball.iv = sphere r 70.
     The DH line broken over two lines in the PDF is joined. -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
        <Child name="joint_1"/>
    </RobotNode>

    <RobotNode name="joint_1">
        <Joint type="revolute">
            <Limits lo="0" hi="120" units="degree"/>
        </Joint>
        <Visualization>
            <!-- was: <File type="Inventor">iv/joint2.iv</File> -->
            <Primitives>
                <Cylinder radius="40" height="500">
                    <Transform>
                        <rollpitchyaw roll="1.57" pitch="0" yaw="0" units="radian"/>
                        <Translation x="0" y="250" z="0"/>
                    </Transform>
                </Cylinder>
            </Primitives>
        </Visualization>
        <Child name="node_1"/>
    </RobotNode>

    <RobotNode name="node_1">
        <Transform>
            <DH a="0" d="500" alpha="-90" theta="0" units="degree"/>
        </Transform>
        <Visualization>
            <!-- was: <File type="Inventor">iv/ball.iv</File> -->
            <Primitives>
                <Sphere radius="70"/>
            </Primitives>
        </Visualization>
        <Child name="joint_2"/>
    </RobotNode>

    <RobotNode name="joint_2">
        <Joint type="revolute">
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Visualization>
            <!-- was: <File type="Inventor">iv/joint2.iv</File> -->
            <Primitives>
                <Cylinder radius="40" height="500">
                    <Transform>
                        <rollpitchyaw roll="1.57" pitch="0" yaw="0" units="radian"/>
                        <Translation x="0" y="250" z="0"/>
                    </Transform>
                </Cylinder>
            </Primitives>
        </Visualization>
        <Child name="node_2"/>
    </RobotNode>

    <RobotNode name="node_2">
        <Transform>
            <DH a="0" d="500" alpha="90" theta="0" units="degree"/>
        </Transform>
    </RobotNode>

</Robot>
