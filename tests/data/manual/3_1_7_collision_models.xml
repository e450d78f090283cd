<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.7 "Collision Models": a finger modelled with DH parameters.
     Fixed PDF artefacts: units="" degree" is units="degree"; file names broken across lines are
     joined. Made loadable: the iv meshes of iv/LeftIndexFinger/ are replaced by boxes along the
     link (local x, the DH "a" direction), the col_*.iv collision meshes by slightly thinner boxes. -->
<Robot Type="DemoRobot" RootNode="root">

    <RobotNode name="root">
        <Child name="Finger_UJoint1"/>
    </RobotNode>

    <RobotNode name="Finger_UJoint1">
        <Joint type="revolute">
            <Limits unit="degree" lo="-25" hi="25"/>
        </Joint>
        <Visualization enable="true">
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/leftIndexFinger0.iv</File> -->
            <Primitives>
                <Box width="14.8" height="14" depth="14">
                    <Transform>
                        <Translation x="7.4" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </Visualization>
        <CollisionModel>
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/col_leftIndexFinger0.iv</File> -->
            <Primitives>
                <Box width="14.8" height="12" depth="12">
                    <Transform>
                        <Translation x="7.4" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </CollisionModel>
        <Child name="BaseToFinger"/>
    </RobotNode>

    <RobotNode name="BaseToFinger">
        <Transform>
            <DH a="14.8" d="0" theta="0" alpha="90" units="degree"/>
        </Transform>
        <Child name="Finger_UJoint2"/>
    </RobotNode>

    <RobotNode name="Finger_UJoint2">
        <Transform>
            <DH a="0" d="1.75" theta="0" alpha="0" units="degree"/>
        </Transform>
        <Joint type="revolute">
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization enable="true">
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/leftIndexFinger1.iv</File> -->
            <Primitives>
                <Box width="25.9" height="14" depth="14">
                    <Transform>
                        <Translation x="12.95" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </Visualization>
        <CollisionModel>
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/col_leftIndexFinger1.iv</File> -->
            <Primitives>
                <Box width="25.9" height="12" depth="12">
                    <Transform>
                        <Translation x="12.95" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </CollisionModel>
        <Child name="FingerJoint3"/>
    </RobotNode>

    <RobotNode name="FingerJoint3">
        <Transform>
            <DH a="25.9" d="0" theta="0" alpha="0" units="degree"/>
        </Transform>
        <Joint type="revolute">
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization enable="true">
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/leftIndexFinger2.iv</File> -->
            <Primitives>
                <Box width="22" height="12" depth="12">
                    <Transform>
                        <Translation x="11" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </Visualization>
        <CollisionModel>
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/col_leftIndexFinger2.iv</File> -->
            <Primitives>
                <Box width="22" height="10" depth="10">
                    <Transform>
                        <Translation x="11" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </CollisionModel>
        <Child name="FingerJoint4"/>
    </RobotNode>

    <RobotNode name="FingerJoint4">
        <Transform>
            <DH a="22" d="0" theta="0" alpha="0" units="degree"/>
        </Transform>
        <Joint type="revolute">
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization enable="true">
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/leftIndexFingerTip.iv</File> -->
            <Primitives>
                <Box width="18" height="12" depth="12">
                    <Transform>
                        <Translation x="9" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </Visualization>
        <CollisionModel>
            <!-- was: <File type="Inventor">iv/LeftIndexFinger/col_leftIndexFingerTip.iv</File> -->
            <Primitives>
                <Box width="18" height="10" depth="10">
                    <Transform>
                        <Translation x="9" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
        </CollisionModel>
    </RobotNode>

</Robot>
