<?xml version="1.0" encoding="UTF-8" ?>
<!-- Manual 3.1.10 "End Effector Definitions", completed into a loadable hand.
     Fixed PDF artefacts: the characters printed between the words of the names are underscores
     ("Left_Hand_Thumb_Joint1"); the stray quote after base="Left_Hand_Init" and the line break in
     unit="radian" are removed; the manual's snippet closes </Endeffector> twice across a page break:
     here one end effector holds all five actors. The "..." of the manual is filled with a small
     hand (boxes only) so that every referenced node exists: palm, a thumb with Joint1..Joint4 and
     four fingers with Joint2..Joint4. Frame: fingers point along +z, the palm faces -y.
     Units: mm, degree. -->
<Robot Type="iCub_Left_Hand" RootNode="root">

    <RobotNode name="root">
        <Child name="Left_Hand_Init"/>
    </RobotNode>

    <!-- wrist frame, base of the end effector -->
    <RobotNode name="Left_Hand_Init">
        <Transform>
            <Translation x="0" y="0" z="30"/>
        </Transform>
        <Child name="Left_Hand_Palm"/>
        <Child name="Left_Arm_TCP"/>
    </RobotNode>

    <!-- palm 70 x 20 x 80 mm centred 40 mm above the wrist -->
    <RobotNode name="Left_Hand_Palm">
        <Transform>
            <Translation x="0" y="0" z="40"/>
        </Transform>
        <Visualization>
            <Primitives>
                <Box width="70" height="20" depth="80">
                    <Transform>
                        <Translation x="0" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Thumb_Joint1"/>
        <Child name="Left_Hand_Index_Joint2"/>
        <Child name="Left_Hand_Middle_Joint2"/>
        <Child name="Left_Hand_Ring_Joint2"/>
        <Child name="Left_Hand_Pinky_Joint2"/>
    </RobotNode>

    <!-- TCP 30 mm in front of the palm centre, GCP further out between the fingertips -->
    <RobotNode name="Left_Arm_TCP">
        <Transform>
            <Translation x="0" y="-30" z="40"/>
        </Transform>
        <Child name="Left_Arm_GCP"/>
    </RobotNode>

    <RobotNode name="Left_Arm_GCP">
        <Transform>
            <Translation x="0" y="-20" z="20"/>
        </Transform>
    </RobotNode>

    <!-- thumb: Joint1 rolls it about its own axis (x, opposition), Joint2..4 flex it about -z -->
    <RobotNode name="Left_Hand_Thumb_Joint1">
        <Transform>
            <Translation x="35" y="-10" z="-20"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="15" height="12" depth="12">
                    <Transform>
                        <Translation x="7.5" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Thumb_Joint2"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Thumb_Joint2">
        <Transform>
            <Translation x="15" y="0" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="-1"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="12" depth="12">
                    <Transform>
                        <Translation x="10" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Thumb_Joint3"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Thumb_Joint3">
        <Transform>
            <Translation x="20" y="0" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="-1"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="18" height="12" depth="12">
                    <Transform>
                        <Translation x="9" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Thumb_Joint4"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Thumb_Joint4">
        <Transform>
            <Translation x="18" y="0" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="-1"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="16" height="12" depth="12">
                    <Transform>
                        <Translation x="8" y="0" z="0"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
    </RobotNode>

    <!-- index finger at x = 22.5 on the palm top; flexes about +x towards -y -->
    <RobotNode name="Left_Hand_Index_Joint2">
        <Transform>
            <Translation x="22.5" y="0" z="40"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="25">
                    <Transform>
                        <Translation x="0" y="0" z="12.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Index_Joint3"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Index_Joint3">
        <Transform>
            <Translation x="0" y="0" z="25"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="20">
                    <Transform>
                        <Translation x="0" y="0" z="10"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Index_Joint4"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Index_Joint4">
        <Transform>
            <Translation x="0" y="0" z="20"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="18">
                    <Transform>
                        <Translation x="0" y="0" z="9"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
    </RobotNode>

    <!-- middle finger at x = 7.5 on the palm top; flexes about +x towards -y -->
    <RobotNode name="Left_Hand_Middle_Joint2">
        <Transform>
            <Translation x="7.5" y="0" z="40"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="25">
                    <Transform>
                        <Translation x="0" y="0" z="12.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Middle_Joint3"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Middle_Joint3">
        <Transform>
            <Translation x="0" y="0" z="25"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="20">
                    <Transform>
                        <Translation x="0" y="0" z="10"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Middle_Joint4"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Middle_Joint4">
        <Transform>
            <Translation x="0" y="0" z="20"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="18">
                    <Transform>
                        <Translation x="0" y="0" z="9"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
    </RobotNode>

    <!-- ring finger at x = -7.5 on the palm top; flexes about +x towards -y -->
    <RobotNode name="Left_Hand_Ring_Joint2">
        <Transform>
            <Translation x="-7.5" y="0" z="40"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="25">
                    <Transform>
                        <Translation x="0" y="0" z="12.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Ring_Joint3"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Ring_Joint3">
        <Transform>
            <Translation x="0" y="0" z="25"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="20">
                    <Transform>
                        <Translation x="0" y="0" z="10"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Ring_Joint4"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Ring_Joint4">
        <Transform>
            <Translation x="0" y="0" z="20"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="18">
                    <Transform>
                        <Translation x="0" y="0" z="9"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
    </RobotNode>

    <!-- pinky finger at x = -22.5 on the palm top; flexes about +x towards -y -->
    <RobotNode name="Left_Hand_Pinky_Joint2">
        <Transform>
            <Translation x="-22.5" y="0" z="40"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="25">
                    <Transform>
                        <Translation x="0" y="0" z="12.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Pinky_Joint3"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Pinky_Joint3">
        <Transform>
            <Translation x="0" y="0" z="25"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="20">
                    <Transform>
                        <Translation x="0" y="0" z="10"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Child name="Left_Hand_Pinky_Joint4"/>
    </RobotNode>

    <RobotNode name="Left_Hand_Pinky_Joint4">
        <Transform>
            <Translation x="0" y="0" z="20"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits unit="degree" lo="0" hi="90"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="12" height="12" depth="18">
                    <Transform>
                        <Translation x="0" y="0" z="9"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
    </RobotNode>

    <Endeffector name="Left_Hand" base="Left_Hand_Init" tcp="Left_Arm_TCP" gcp="Left_Arm_GCP">
        <Preshape name="Grasp_Preshape">
            <Node name="Left_Hand_Thumb_Joint1" unit="radian" value="1.3"/>
        </Preshape>

        <Static>
            <Node name="Left_Hand_Palm"/>
            <Node name="Left_Hand_Thumb_Joint1"/>
        </Static>

        <Actor name="Left_Hand_Thumb">
            <Node name="Left_Hand_Thumb_Joint2" considerCollisions="Actors"/>
            <Node name="Left_Hand_Thumb_Joint3" considerCollisions="All"/>
            <Node name="Left_Hand_Thumb_Joint4" considerCollisions="All"/>
        </Actor>
        <Actor name="Left_Hand_Index">
            <Node name="Left_Hand_Index_Joint2" considerCollisions="Actors"/>
            <Node name="Left_Hand_Index_Joint3" considerCollisions="All"/>
            <Node name="Left_Hand_Index_Joint4" considerCollisions="All"/>
        </Actor>
        <Actor name="Left_Hand_Middle">
            <Node name="Left_Hand_Middle_Joint2" considerCollisions="Actors"/>
            <Node name="Left_Hand_Middle_Joint3" considerCollisions="All"/>
            <Node name="Left_Hand_Middle_Joint4" considerCollisions="All"/>
        </Actor>
        <Actor name="Left_Hand_Ring">
            <Node name="Left_Hand_Ring_Joint2" considerCollisions="Actors"/>
            <Node name="Left_Hand_Ring_Joint3" considerCollisions="All"/>
            <Node name="Left_Hand_Ring_Joint4" considerCollisions="All"/>
        </Actor>
        <Actor name="Left_Hand_Pinky">
            <Node name="Left_Hand_Pinky_Joint2" considerCollisions="Actors"/>
            <Node name="Left_Hand_Pinky_Joint3" considerCollisions="All"/>
            <Node name="Left_Hand_Pinky_Joint4" considerCollisions="All"/>
        </Actor>
    </Endeffector>

</Robot>
