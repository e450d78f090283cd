<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.4 "Kinematic Chains". Meshes replaced by equivalent primitives
     (doc/tutorial/iv of the Simox sources): joint.iv = cylinder r 40, h 500 centred at y = 250;
     joint2.iv = the same cylinder turned by 1.57 rad about x (along z); ball.iv = sphere r 70. -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
        <Child name="joint_1"/>
    </RobotNode>

    <RobotNode name="joint_1">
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
        <Child name="node_1"/>
    </RobotNode>

    <RobotNode name="node_1">
        <Transform>
            <Translation x="0" y="500" z="0"/>
        </Transform>
        <Visualization>
            <!-- was: <File type="Inventor">iv/ball.iv</File> (a sphere, radius 70) -->
            <Primitives>
                <Sphere radius="70"/>
            </Primitives>
        </Visualization>
        <Child name="joint_2"/>
    </RobotNode>

    <RobotNode name="joint_2">
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
        </Joint>
        <Visualization>
            <!-- was: <File type="Inventor">iv/joint2.iv</File> (rotation 1 0 0 1.57, then translation 0 250 0) -->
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
            <Translation x="0" y="0" z="500"/>
        </Transform>
        <Visualization>
            <!-- was: <File type="Inventor">iv/ball.iv</File> (a sphere, radius 70) -->
            <Primitives>
                <Sphere radius="70"/>
            </Primitives>
        </Visualization>
        <Child name="joint_3"/>
    </RobotNode>

    <RobotNode name="joint_3">
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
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
