<?xml version="1.0" encoding="UTF-8" ?>
<!-- Biped: the project's own simple biped for the stability computations (manual 3.2.9),
     primitives only. Units: mm, degree (limits), kg. World: x forward, y left, z up.
     Standing straight (all joints 0) on the floor z = 0:
       Root (fixed, floor origin between the feet) - Pelvis at z = 880 (8 kg, CoM (-20, 0, 930) global)
       Torso: TorsoRoll (x), TorsoPitch (y) at z = 980; the torso body (16 kg) has its CoM 250 mm above,
              at (0, 0, 1230).
       Legs (L: y = +100, R: y = -100): HipYaw (z), HipRoll (x), HipPitch (y) at z = 880,
              Knee (y) at z = 480, AnklePitch (y), AnkleRoll (x) at z = 80.
              Thigh 6 kg (CoM 180 mm below the hip), shank 3 kg (CoM 180 mm below the knee),
              foot box 220 x 100 x 30 (1.2 kg, CoM at the box centre), its centre 30 mm in front of the
              ankle and 65 mm below it: the sole spans x in [-80, 140], y in [+-50, +-150], z = 0.
       LeftTCP / RightTCP: fixed nodes at the sole centres (30, +-100, 0), axes as the world's.
     Total mass 44.4 kg; standing CoM (-88/44.4, 0, 37356/44.4) = (-1.982, 0, 841.35). -->
<Robot Type="Biped" StandardName="Biped" RootNode="Root">

    <RobotNode name="Root">
        <Child name="Pelvis"/>
    </RobotNode>

    <RobotNode name="Pelvis">
        <Transform>
            <Translation x="0" y="0" z="880"/>
        </Transform>
        <Visualization>
            <Primitives>
                <Box width="160" height="300" depth="120">
                    <Transform>
                        <Translation x="0" y="0" z="20"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="8.0" units="kg"/>
            <CoM location="Custom" x="-20" y="0" z="50" units="mm"/>
        </Physics>
        <Child name="TorsoRoll"/>
        <Child name="LHipYaw"/>
        <Child name="RHipYaw"/>
    </RobotNode>

    <RobotNode name="TorsoRoll">
        <Transform>
            <Translation x="0" y="0" z="100"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Child name="TorsoPitch"/>
    </RobotNode>

    <RobotNode name="TorsoPitch">
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-30" hi="60" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Box width="200" height="320" depth="400">
                    <Transform>
                        <Translation x="0" y="0" z="250"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="16.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="250" units="mm"/>
        </Physics>
    </RobotNode>

    <RobotNode name="LHipYaw">
        <Transform>
            <Translation x="0" y="100" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Child name="LHipRoll"/>
    </RobotNode>

    <RobotNode name="LHipRoll">
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="-30" hi="30" units="degree"/>
        </Joint>
        <Child name="LHipPitch"/>
    </RobotNode>

    <RobotNode name="LHipPitch">
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-100" hi="30" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="60" height="400">
                    <Transform>
                        <Translation x="0" y="0" z="-200"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="6.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="-180" units="mm"/>
        </Physics>
        <Child name="LKnee"/>
    </RobotNode>

    <RobotNode name="LKnee">
        <Transform>
            <Translation x="0" y="0" z="-400"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="0" hi="130" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="50" height="400">
                    <Transform>
                        <Translation x="0" y="0" z="-200"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="3.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="-180" units="mm"/>
        </Physics>
        <Child name="LAnklePitch"/>
    </RobotNode>

    <RobotNode name="LAnklePitch">
        <Transform>
            <Translation x="0" y="0" z="-400"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Child name="LAnkleRoll"/>
    </RobotNode>

    <RobotNode name="LAnkleRoll">
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="-30" hi="30" units="degree"/>
        </Joint>
        <Child name="LeftFoot"/>
    </RobotNode>

    <RobotNode name="LeftFoot">
        <Visualization>
            <Primitives>
                <Box width="220" height="100" depth="30">
                    <Transform>
                        <Translation x="30" y="0" z="-65"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="1.2" units="kg"/>
            <CoM location="Custom" x="30" y="0" z="-65" units="mm"/>
        </Physics>
        <Child name="LeftTCP"/>
    </RobotNode>

    <RobotNode name="LeftTCP">
        <Transform>
            <Translation x="30" y="0" z="-80"/>
        </Transform>
    </RobotNode>

    <RobotNode name="RHipYaw">
        <Transform>
            <Translation x="0" y="-100" z="0"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Child name="RHipRoll"/>
    </RobotNode>

    <RobotNode name="RHipRoll">
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="-30" hi="30" units="degree"/>
        </Joint>
        <Child name="RHipPitch"/>
    </RobotNode>

    <RobotNode name="RHipPitch">
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-100" hi="30" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="60" height="400">
                    <Transform>
                        <Translation x="0" y="0" z="-200"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="6.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="-180" units="mm"/>
        </Physics>
        <Child name="RKnee"/>
    </RobotNode>

    <RobotNode name="RKnee">
        <Transform>
            <Translation x="0" y="0" z="-400"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="0" hi="130" units="degree"/>
        </Joint>
        <Visualization>
            <Primitives>
                <Cylinder radius="50" height="400">
                    <Transform>
                        <Translation x="0" y="0" z="-200"/>
                        <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                    </Transform>
                </Cylinder>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="3.0" units="kg"/>
            <CoM location="Custom" x="0" y="0" z="-180" units="mm"/>
        </Physics>
        <Child name="RAnklePitch"/>
    </RobotNode>

    <RobotNode name="RAnklePitch">
        <Transform>
            <Translation x="0" y="0" z="-400"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="1" z="0"/>
            <Limits lo="-45" hi="45" units="degree"/>
        </Joint>
        <Child name="RAnkleRoll"/>
    </RobotNode>

    <RobotNode name="RAnkleRoll">
        <Joint type="revolute">
            <Axis x="1" y="0" z="0"/>
            <Limits lo="-30" hi="30" units="degree"/>
        </Joint>
        <Child name="RightFoot"/>
    </RobotNode>

    <RobotNode name="RightFoot">
        <Visualization>
            <Primitives>
                <Box width="220" height="100" depth="30">
                    <Transform>
                        <Translation x="30" y="0" z="-65"/>
                    </Transform>
                </Box>
            </Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <Physics>
            <Mass value="1.2" units="kg"/>
            <CoM location="Custom" x="30" y="0" z="-65" units="mm"/>
        </Physics>
        <Child name="RightTCP"/>
    </RobotNode>

    <RobotNode name="RightTCP">
        <Transform>
            <Translation x="30" y="0" z="-80"/>
        </Transform>
    </RobotNode>

    <!-- node sets -->
    <RobotNodeSet name="LeftLeg" kinematicRoot="Pelvis" tcp="LeftTCP">
        <Node name="LHipYaw"/>
        <Node name="LHipRoll"/>
        <Node name="LHipPitch"/>
        <Node name="LKnee"/>
        <Node name="LAnklePitch"/>
        <Node name="LAnkleRoll"/>
    </RobotNodeSet>

    <RobotNodeSet name="RightLeg" kinematicRoot="Pelvis" tcp="RightTCP">
        <Node name="RHipYaw"/>
        <Node name="RHipRoll"/>
        <Node name="RHipPitch"/>
        <Node name="RKnee"/>
        <Node name="RAnklePitch"/>
        <Node name="RAnkleRoll"/>
    </RobotNodeSet>

    <RobotNodeSet name="Legs" kinematicRoot="Pelvis">
        <Node name="LHipYaw"/>
        <Node name="LHipRoll"/>
        <Node name="LHipPitch"/>
        <Node name="LKnee"/>
        <Node name="LAnklePitch"/>
        <Node name="LAnkleRoll"/>
        <Node name="RHipYaw"/>
        <Node name="RHipRoll"/>
        <Node name="RHipPitch"/>
        <Node name="RKnee"/>
        <Node name="RAnklePitch"/>
        <Node name="RAnkleRoll"/>
    </RobotNodeSet>

    <RobotNodeSet name="Torso" kinematicRoot="Pelvis" tcp="TorsoPitch">
        <Node name="TorsoRoll"/>
        <Node name="TorsoPitch"/>
    </RobotNodeSet>

    <RobotNodeSet name="Joints" kinematicRoot="Pelvis">
        <Node name="TorsoRoll"/>
        <Node name="TorsoPitch"/>
        <Node name="LHipYaw"/>
        <Node name="LHipRoll"/>
        <Node name="LHipPitch"/>
        <Node name="LKnee"/>
        <Node name="LAnklePitch"/>
        <Node name="LAnkleRoll"/>
        <Node name="RHipYaw"/>
        <Node name="RHipRoll"/>
        <Node name="RHipPitch"/>
        <Node name="RKnee"/>
        <Node name="RAnklePitch"/>
        <Node name="RAnkleRoll"/>
    </RobotNodeSet>

    <RobotNodeSet name="Bodies" kinematicRoot="Root">
        <Node name="Pelvis"/>
        <Node name="TorsoPitch"/>
        <Node name="LHipPitch"/>
        <Node name="LKnee"/>
        <Node name="LeftFoot"/>
        <Node name="RHipPitch"/>
        <Node name="RKnee"/>
        <Node name="RightFoot"/>
    </RobotNodeSet>

    <RobotNodeSet name="FeetColModel" kinematicRoot="Pelvis">
        <Node name="LeftFoot"/>
        <Node name="RightFoot"/>
    </RobotNodeSet>

</Robot>
