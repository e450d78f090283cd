<?xml version="1.0" encoding="UTF-8" ?>
<!-- Ball r = 30 mm, frame at its centre. Units: mm, kg.
     Grasps: object pose in the TCP frame of DemoArm / Hand. -->
<ManipulationObject name="Ball">
    <Visualization>
        <Primitives>
            <Sphere radius="30"/>
        </Primitives>
        <UseAsCollisionModel/>
    </Visualization>
    <Physics>
        <Mass value="0.06" units="kg"/>
        <CoM location="Custom" x="0" y="0" z="0"/>
    </Physics>
    <GraspSet name="DemoHandGrasps" RobotType="DemoArm" EndEffector="Hand">
        <!-- from above; ball centre 10 mm in front of the TCP (top of the ball 10 mm below the palm) -->
        <Grasp name="TopGrasp" quality="0.7" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Translation x="0" y="0" z="10"/>
                <rollpitchyaw roll="0" pitch="180" yaw="0" units="degree"/>
            </Transform>
            <Configuration name="TopGrasp">
                <Node name="Thumb_Joint1" value="25" unit="degree"/>
                <Node name="Thumb_Joint2" value="45" unit="degree"/>
                <Node name="Index_Joint1" value="25" unit="degree"/>
                <Node name="Index_Joint2" value="45" unit="degree"/>
                <Node name="Index_Joint3" value="30" unit="degree"/>
                <Node name="Middle_Joint1" value="25" unit="degree"/>
                <Node name="Middle_Joint2" value="45" unit="degree"/>
                <Node name="Middle_Joint3" value="30" unit="degree"/>
            </Configuration>
        </Grasp>
        <!-- horizontal approach along the object x -->
        <Grasp name="SideGrasp" quality="0.6" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Translation x="0" y="0" z="10"/>
                <rollpitchyaw roll="0" pitch="-90" yaw="0" units="degree"/>
            </Transform>
            <Configuration name="SideGrasp">
                <Node name="Thumb_Joint1" value="25" unit="degree"/>
                <Node name="Thumb_Joint2" value="45" unit="degree"/>
                <Node name="Index_Joint1" value="25" unit="degree"/>
                <Node name="Index_Joint2" value="45" unit="degree"/>
                <Node name="Index_Joint3" value="30" unit="degree"/>
                <Node name="Middle_Joint1" value="25" unit="degree"/>
                <Node name="Middle_Joint2" value="45" unit="degree"/>
                <Node name="Middle_Joint3" value="30" unit="degree"/>
            </Configuration>
        </Grasp>
    </GraspSet>
</ManipulationObject>
