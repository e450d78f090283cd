<?xml version="1.0" encoding="UTF-8" ?>
<!-- DemoArm: the project's own 7-DoF arm (LBR-iiwa-like proportions), primitives only.
     Units: mm, degree (limits), kg. At q = 0 the arm points straight up (+z).
     Shoulder (Joint2) at z = 340, elbow (Joint4) at z = 740, wrist (Joint6) at z = 1140,
     flange at z = 1266. Joint axes: z, y, z, y, z, y, z (all in the node frame).
     The hand (demo_hand.xml) is imported at the flange; it brings the nodes HandBase ... TCP, GCP,
     the node sets "Hand" and "HandColModel" and the end effector "Hand". -->
<Robot Type="DemoArm" StandardName="DemoArm" RootNode="Base">

    <!-- fixed base: a 150 mm pedestal cylinder (cylinders are along local y: roll 90 deg turns them to z) -->
    <RobotNode name="Base">
        <Visualization>
            <Primitives>
                <Cylinder radius="90" height="150">
                    <Transform>
                        <Translation x="0" y="0" z="75"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="5.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="75" units="mm"/>
        </Physics>
        <Child name="Joint1"/>
    </RobotNode>

    <RobotNode name="Joint1">
        <Transform>
            <Translation x="0" y="0" z="150"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-170" hi="170" units="degree"/>
            <MaxVelocity value="98" unitsAngle="degree" unitsTime="s"/>
            <MaxTorque value="176"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="70" height="190">
                    <Transform>
                        <Translation x="0" y="0" z="95"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="4.0" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Joint2"/>
    </RobotNode>

    <!-- shoulder: sphere at the joint, upper-arm segment 1 (200 mm) above it -->
    <RobotNode name="Joint2">
        <Transform>
            <Translation x="0" y="0" z="190"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-120" hi="120" units="degree"/>
            <MaxVelocity value="98" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Sphere radius="70"/>
                <Cylinder radius="60" height="200">
                    <Transform>
                        <Translation x="0" y="0" z="100"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="4.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="80" units="mm"/>
        </Physics>
        <Child name="Joint3"/>
    </RobotNode>

    <!-- upper-arm segment 2 (200 mm): Joint2 to Joint4 is 400 mm -->
    <RobotNode name="Joint3">
        <Transform>
            <Translation x="0" y="0" z="200"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-170" hi="170" units="degree"/>
            <MaxVelocity value="100" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="60" height="200">
                    <Transform>
                        <Translation x="0" y="0" z="100"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="3.5" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Joint4"/>
    </RobotNode>

    <!-- elbow: sphere at the joint, forearm segment 1 (200 mm) -->
    <RobotNode name="Joint4">
        <Transform>
            <Translation x="0" y="0" z="200"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-120" hi="120" units="degree"/>
            <MaxVelocity value="130" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Sphere radius="65"/>
                <Cylinder radius="55" height="200">
                    <Transform>
                        <Translation x="0" y="0" z="100"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="3.5" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="80" units="mm"/>
        </Physics>
        <Child name="Joint5"/>
    </RobotNode>

    <!-- forearm segment 2 (200 mm): Joint4 to Joint6 is 400 mm -->
    <RobotNode name="Joint5">
        <Transform>
            <Translation x="0" y="0" z="200"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-170" hi="170" units="degree"/>
            <MaxVelocity value="140" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="55" height="200">
                    <Transform>
                        <Translation x="0" y="0" z="100"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="2.2" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Joint6"/>
    </RobotNode>

    <!-- wrist: Joint6 to flange is 126 mm (60 to Joint7, 66 to the flange) -->
    <RobotNode name="Joint6">
        <Transform>
            <Translation x="0" y="0" z="200"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-120" hi="120" units="degree"/>
            <MaxVelocity value="180" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Sphere radius="55"/>
                <Cylinder radius="50" height="60">
                    <Transform>
                        <Translation x="0" y="0" z="30"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="2.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="20" units="mm"/>
        </Physics>
        <Child name="Joint7"/>
    </RobotNode>

    <RobotNode name="Joint7">
        <Transform>
            <Translation x="0" y="0" z="60"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-175" hi="175" units="degree"/>
            <MaxVelocity value="180" unitsAngle="degree" unitsTime="s"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="45" height="66">
                    <Transform>
                        <Translation x="0" y="0" z="33"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="0.5" units="kg"/>
            <CoM location="VisualizationBBoxCenter"/>
        </Physics>
        <Child name="Flange"/>
    </RobotNode>

    <!-- tool flange (fixed); the hand file is cloned under it (its root HandBase keeps its own Transform) -->
    <RobotNode name="Flange">
        <Transform>
            <Translation x="0" y="0" z="66"/>
        </Transform>
        <ChildFromRobot>
            <File importEEF="true">demo_hand.xml</File>
        </ChildFromRobot>
    </RobotNode>

    <!-- node sets; "Hand" and "HandColModel" come from demo_hand.xml -->
    <RobotNodeSet name="Arm" kinematicRoot="Base" tcp="TCP">
        <Node name="Joint1"/>
        <Node name="Joint2"/>
        <Node name="Joint3"/>
        <Node name="Joint4"/>
        <Node name="Joint5"/>
        <Node name="Joint6"/>
        <Node name="Joint7"/>
    </RobotNodeSet>

    <RobotNodeSet name="ArmHand" kinematicRoot="Base" tcp="TCP">
        <Node name="Joint1"/>
        <Node name="Joint2"/>
        <Node name="Joint3"/>
        <Node name="Joint4"/>
        <Node name="Joint5"/>
        <Node name="Joint6"/>
        <Node name="Joint7"/>
        <Node name="Thumb_Joint1"/>
        <Node name="Thumb_Joint2"/>
        <Node name="Index_Joint1"/>
        <Node name="Index_Joint2"/>
        <Node name="Index_Joint3"/>
        <Node name="Middle_Joint1"/>
        <Node name="Middle_Joint2"/>
        <Node name="Middle_Joint3"/>
    </RobotNodeSet>

    <RobotNodeSet name="ArmColModel" kinematicRoot="Base">
        <Node name="Base"/>
        <Node name="Joint1"/>
        <Node name="Joint2"/>
        <Node name="Joint3"/>
        <Node name="Joint4"/>
        <Node name="Joint5"/>
        <Node name="Joint6"/>
        <Node name="Joint7"/>
    </RobotNodeSet>

</Robot>
