<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.2 "Visualizations". Made loadable without Coin3D: the mesh iv/joint.iv
     (a cylinder r = 40, h = 500, moved by 250 mm along y, as the manual describes it) is replaced
     by the equivalent primitive. -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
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
