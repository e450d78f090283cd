<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cup (a plain cylinder) r = 33 mm, h = 120 mm, axis along the object z, frame at its centre.
     Cylinders are along the local y axis, so the primitive is rolled by 90 degree. Units: mm, kg.
     Grasps: object pose in the TCP frame of DemoArm / Hand. -->
<ManipulationObject name="Cup">
    <Visualization>
        <Primitives>
            <Cylinder radius="33" height="120">
                <Transform>
                    <rollpitchyaw roll="90" pitch="0" yaw="0" units="degree"/>
                </Transform>
            </Cylinder>
        </Primitives>
        <UseAsCollisionModel/>
    </Visualization>
    <Physics>
        <Mass value="0.25" units="kg"/>
        <CoM location="Custom" x="0" y="0" z="-10" units="mm"/>
    </Physics>
    <GraspSet name="DemoHandGrasps" RobotType="DemoArm" EndEffector="Hand">
        <!-- horizontal approach along the object x; cup axis 10 mm in front of the TCP -->
        <Grasp name="SideGrasp" quality="0.9" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Translation x="0" y="0" z="10"/>
                <rollpitchyaw roll="0" pitch="-90" yaw="0" units="degree"/>
            </Transform>
            <Configuration name="SideGrasp">
                <Node name="Thumb_Joint1" value="20" unit="degree"/>
                <Node name="Thumb_Joint2" value="40" unit="degree"/>
                <Node name="Index_Joint1" value="20" unit="degree"/>
                <Node name="Index_Joint2" value="40" unit="degree"/>
                <Node name="Index_Joint3" value="30" unit="degree"/>
                <Node name="Middle_Joint1" value="20" unit="degree"/>
                <Node name="Middle_Joint2" value="40" unit="degree"/>
                <Node name="Middle_Joint3" value="30" unit="degree"/>
            </Configuration>
        </Grasp>
        <!-- the same grasp from another azimuth: object turned by 45 degree about its own axis -->
        <Grasp name="SideGrasp45" quality="0.9" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Translation x="0" y="0" z="10"/>
                <rollpitchyaw roll="0" pitch="-90" yaw="0" units="degree"/>
                <rollpitchyaw roll="0" pitch="0" yaw="45" units="degree"/>
            </Transform>
            <Configuration name="SideGrasp45">
                <Node name="Thumb_Joint1" value="20" unit="degree"/>
                <Node name="Thumb_Joint2" value="40" unit="degree"/>
                <Node name="Index_Joint1" value="20" unit="degree"/>
                <Node name="Index_Joint2" value="40" unit="degree"/>
                <Node name="Index_Joint3" value="30" unit="degree"/>
                <Node name="Middle_Joint1" value="20" unit="degree"/>
                <Node name="Middle_Joint2" value="40" unit="degree"/>
                <Node name="Middle_Joint3" value="30" unit="degree"/>
            </Configuration>
        </Grasp>
        <!-- from above around the rim; TCP 25 mm below the top face -->
        <Grasp name="TopGrasp" quality="0.5" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Translation x="0" y="0" z="35"/>
                <rollpitchyaw roll="0" pitch="180" yaw="0" units="degree"/>
            </Transform>
            <Configuration name="TopGrasp">
                <Node name="Thumb_Joint1" value="5" unit="degree"/>
                <Node name="Thumb_Joint2" value="15" unit="degree"/>
                <Node name="Index_Joint1" value="5" unit="degree"/>
                <Node name="Index_Joint2" value="15" unit="degree"/>
                <Node name="Index_Joint3" value="10" unit="degree"/>
                <Node name="Middle_Joint1" value="5" unit="degree"/>
                <Node name="Middle_Joint2" value="15" unit="degree"/>
                <Node name="Middle_Joint3" value="10" unit="degree"/>
            </Configuration>
        </Grasp>
    </GraspSet>
</ManipulationObject>
