<?xml version="1.0" encoding="UTF-8" ?>
<!-- DemoHand: three-finger hand of the DemoArm (a thumb with 2 joints, index and middle finger with
     3 joints each), primitives only. Units: mm, degree, kg. Usable alone or imported by demo_arm.xml
     via <ChildFromRobot> at the arm's Flange. Frame: z points out of the palm (approach direction),
     the thumb sits at y = -45 and the two fingers at y = +45 (70 mm clear gap when open);
     all finger joints close with 0..90 deg. -->
<Robot Type="DemoHand" StandardName="DemoHand" RootNode="HandBase">

    <!-- palm 90 x 110 x 70 mm on a 10 mm flange adapter; HandBase sits 10 mm above the flange -->
    <RobotNode name="HandBase">
        <Transform>
            <Translation x="0" y="0" z="10"/>
        </Transform>
        <Visualization>
            <Primitives>
                <Box width="90" height="110" depth="70">
                    <Transform>
                        <Translation x="0" y="0" z="35"/>
                    </Transform>
                </Box>
                <!-- transforms accumulate: relative to the box frame (z = 35), i.e. centred at z = -5 -->
                <Cylinder radius="40" height="10">
                    <Transform>
                        <Translation x="0" y="0" z="-40"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.8" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Thumb_Joint1"/>
        <Child name="Index_Joint1"/>
        <Child name="Middle_Joint1"/>
        <Child name="TCP"/>
    </RobotNode>

    <!-- thumb at y = -45, closes towards +y (axis -x); phalanges 55 + 45 mm -->
    <RobotNode name="Thumb_Joint1">
        <Transform>
            <Translation x="0" y="-45" z="70"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="-1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="55">
                    <Transform>
                        <Translation x="0" y="0" z="27.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.05" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Thumb_Joint2"/>
    </RobotNode>

    <RobotNode name="Thumb_Joint2">
        <Transform>
            <Translation x="0" y="0" z="55"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="-1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="45">
                    <Transform>
                        <Translation x="0" y="0" z="22.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.04" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Thumb_Tip"/>
    </RobotNode>

    <RobotNode name="Thumb_Tip">
        <Transform>
            <Translation x="0" y="0" z="45"/>
        </Transform>
    </RobotNode>

    <!-- index finger at x = 25, y = +45, closes towards -y (axis +x); phalanges 50 + 45 + 40 mm -->
    <RobotNode name="Index_Joint1">
        <Transform>
            <Translation x="25" y="45" z="70"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="50">
                    <Transform>
                        <Translation x="0" y="0" z="25"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.05" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Index_Joint2"/>
    </RobotNode>

    <RobotNode name="Index_Joint2">
        <Transform>
            <Translation x="0" y="0" z="50"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="45">
                    <Transform>
                        <Translation x="0" y="0" z="22.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.04" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Index_Joint3"/>
    </RobotNode>

    <RobotNode name="Index_Joint3">
        <Transform>
            <Translation x="0" y="0" z="45"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="18" height="18" depth="40">
                    <Transform>
                        <Translation x="0" y="0" z="20"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.03" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Index_Tip"/>
    </RobotNode>

    <RobotNode name="Index_Tip">
        <Transform>
            <Translation x="0" y="0" z="40"/>
        </Transform>
    </RobotNode>

    <!-- middle finger at x = -25, y = +45, closes towards -y (axis +x); phalanges 50 + 45 + 40 mm -->
    <RobotNode name="Middle_Joint1">
        <Transform>
            <Translation x="-25" y="45" z="70"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="50">
                    <Transform>
                        <Translation x="0" y="0" z="25"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.05" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Middle_Joint2"/>
    </RobotNode>

    <RobotNode name="Middle_Joint2">
        <Transform>
            <Translation x="0" y="0" z="50"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="20" height="20" depth="45">
                    <Transform>
                        <Translation x="0" y="0" z="22.5"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.04" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Middle_Joint3"/>
    </RobotNode>

    <RobotNode name="Middle_Joint3">
        <Transform>
            <Translation x="0" y="0" z="45"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="0" hi="90" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="18" height="18" depth="40">
                    <Transform>
                        <Translation x="0" y="0" z="20"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.03" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Middle_Tip"/>
    </RobotNode>

    <RobotNode name="Middle_Tip">
        <Transform>
            <Translation x="0" y="0" z="40"/>
        </Transform>
    </RobotNode>

    <!-- tool centre point: 30 mm in front of the palm surface; grasps are given in this frame -->
    <RobotNode name="TCP">
        <Transform>
            <Translation x="0" y="0" z="100"/>
        </Transform>
        <Visualization>
            <CoordinateAxis enable="true" scaling="0.2" text="TCP"/>
        </Visualization>
        <Sensor type="position" name="TCP_PositionSensor">
            <Transform>
                <Translation x="0" y="0" z="0"/>
            </Transform>
        </Sensor>
        <Child name="GCP"/>
    </RobotNode>

    <!-- grasp centre point: between the fingertips of the closed hand -->
    <RobotNode name="GCP">
        <Transform>
            <Translation x="0" y="0" z="40"/>
        </Transform>
    </RobotNode>

    <RobotNodeSet name="Hand" kinematicRoot="HandBase" tcp="TCP">
        <Node name="Thumb_Joint1"/>
        <Node name="Thumb_Joint2"/>
        <Node name="Index_Joint1"/>
        <Node name="Index_Joint2"/>
        <Node name="Index_Joint3"/>
        <Node name="Middle_Joint1"/>
        <Node name="Middle_Joint2"/>
        <Node name="Middle_Joint3"/>
    </RobotNodeSet>

    <RobotNodeSet name="HandColModel" kinematicRoot="HandBase">
        <Node name="HandBase"/>
        <Node name="Thumb_Joint1"/>
        <Node name="Thumb_Joint2"/>
        <Node name="Index_Joint1"/>
        <Node name="Index_Joint2"/>
        <Node name="Index_Joint3"/>
        <Node name="Middle_Joint1"/>
        <Node name="Middle_Joint2"/>
        <Node name="Middle_Joint3"/>
    </RobotNodeSet>

    <Endeffector name="Hand" base="HandBase" tcp="TCP" gcp="GCP">
        <Static>
            <Node name="HandBase"/>
        </Static>
        <Actor name="Thumb">
            <Node name="Thumb_Joint1" considerCollisions="Actors"/>
            <Node name="Thumb_Joint2" considerCollisions="All"/>
        </Actor>
        <Actor name="Index">
            <Node name="Index_Joint1" considerCollisions="Actors"/>
            <Node name="Index_Joint2" considerCollisions="All"/>
            <Node name="Index_Joint3" considerCollisions="All"/>
        </Actor>
        <Actor name="Middle">
            <Node name="Middle_Joint1" considerCollisions="Actors"/>
            <Node name="Middle_Joint2" considerCollisions="All"/>
            <Node name="Middle_Joint3" considerCollisions="All"/>
        </Actor>
        <Preshape name="Open">
            <Node name="Thumb_Joint1" value="0" unit="degree"/>
            <Node name="Thumb_Joint2" value="0" unit="degree"/>
            <Node name="Index_Joint1" value="0" unit="degree"/>
            <Node name="Index_Joint2" value="0" unit="degree"/>
            <Node name="Index_Joint3" value="0" unit="degree"/>
            <Node name="Middle_Joint1" value="0" unit="degree"/>
            <Node name="Middle_Joint2" value="0" unit="degree"/>
            <Node name="Middle_Joint3" value="0" unit="degree"/>
        </Preshape>
        <Preshape name="Grasp">
            <Node name="Thumb_Joint1" value="30" unit="degree"/>
            <Node name="Thumb_Joint2" value="30" unit="degree"/>
            <Node name="Index_Joint1" value="30" unit="degree"/>
            <Node name="Index_Joint2" value="30" unit="degree"/>
            <Node name="Index_Joint3" value="20" unit="degree"/>
            <Node name="Middle_Joint1" value="30" unit="degree"/>
            <Node name="Middle_Joint2" value="30" unit="degree"/>
            <Node name="Middle_Joint3" value="20" unit="degree"/>
        </Preshape>
    </Endeffector>

</Robot>
