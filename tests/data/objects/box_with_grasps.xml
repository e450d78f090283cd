<?xml version="1.0" encoding="UTF-8"?>
<!-- A manipulation object with a mesh file, physics and two grasp sets (round-trip fixture). -->
<ManipulationObject name="TestBox">
    <Visualization>
        <File>../meshes/box_10x20x30_ascii.stl</File>
        <UseAsCollisionModel/>
    </Visualization>
    <Physics>
        <Mass value="250" units="g"/>
        <CoM location="Custom" x="1" y="2" z="3" units="mm"/>
        <InertiaMatrix unitsWeight="kg" unitsLength="m">
            <row1 c1="0.01" c2="0" c3="0"/>
            <row2 c1="0" c2="0.02" c3="0"/>
            <row3 c1="0" c2="0" c3="0.03"/>
        </InertiaMatrix>
        <SimulationType value="dynamic"/>
        <Friction value="0.7"/>
        <IgnoreCollision name="Table"/>
    </Physics>
    <GlobalPose>
        <Transform>
            <Translation x="100" y="-50" z="700"/>
            <rollpitchyaw roll="10" pitch="20" yaw="30" units="degree"/>
        </Transform>
    </GlobalPose>
    <GraspSet name="Top grasps" RobotType="TestArm3" EndEffector="Gripper">
        <Grasp name="Top 1" quality="0.75" Creation="manual" Preshape="open">
            <Transform>
                <Translation x="0" y="0" z="120"/>
                <rollpitchyaw roll="180" pitch="0" yaw="45" units="degree"/>
            </Transform>
            <Configuration name="Top 1">
                <Node name="Finger1" value="30" unit="degree"/>
                <Node name="Finger2" value="0.25" unit="radian"/>
                <Node name="Slide" value="12.5" unit="mm"/>
            </Configuration>
        </Grasp>
        <Grasp name="Top 2" quality="0.5">
            <Transform>
                <Matrix4x4>
                    <row1 c1="0" c2="-1" c3="0" c4="10"/>
                    <row2 c1="1" c2="0" c3="0" c4="-20"/>
                    <row3 c1="0" c2="0" c3="1" c4="130"/>
                    <row4 c1="0" c2="0" c3="0" c4="1"/>
                </Matrix4x4>
            </Transform>
        </Grasp>
    </GraspSet>
    <GraspSet name="Side grasps" RobotType="TestArm3" EndEffector="Gripper">
        <Grasp name="Side 1" quality="0.25" Creation="planner">
            <Transform>
                <Translation x="-80" y="0" z="0"/>
                <rollpitchyaw roll="0" pitch="90" yaw="0" units="degree"/>
            </Transform>
        </Grasp>
    </GraspSet>
</ManipulationObject>
