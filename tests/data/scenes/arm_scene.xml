<?xml version="1.0" encoding="UTF-8"?>
<!-- Round-trip fixture: a robot with configurations, a scene node set and a trajectory, an
     inline obstacle, an included manipulation object and an object set. -->
<Scene name="ArmScene">
    <Robot name="LeftArm" initConfig="ready">
        <File>robots/arm3.xml</File>
        <Configuration name="home">
            <Node name="Joint1" value="0" unit="radian"/>
            <Node name="Joint2" value="0" unit="radian"/>
        </Configuration>
        <Configuration name="ready" tcp="TCP">
            <Node name="Joint1" value="45" unit="degree"/>
            <Node name="Joint2" value="-0.5" unit="radian"/>
            <Node name="Slider" value="75" unit="mm"/>
        </Configuration>
        <RobotNodeSet name="Shoulder" tcp="Joint2">
            <Node name="Joint1"/>
            <Node name="Joint2"/>
        </RobotNodeSet>
        <GlobalPose>
            <Transform>
                <Translation x="-500" y="250" z="10"/>
                <rollpitchyaw roll="0" pitch="0" yaw="90" units="degree"/>
            </Transform>
        </GlobalPose>
    </Robot>
    <Obstacle name="Floor">
        <Visualization>
            <Primitives><Box width="4000" height="4000" depth="10"/></Primitives>
            <UseAsCollisionModel/>
        </Visualization>
        <GlobalPose><Transform><Translation x="0" y="0" z="-5"/></Transform></GlobalPose>
    </Obstacle>
    <ManipulationObject name="Box">
        <File>../objects/box_with_grasps.xml</File>
        <GlobalPose><Transform><Translation x="400" y="0" z="20"/></Transform></GlobalPose>
    </ManipulationObject>
    <SceneObjectSet name="Environment">
        <SceneObject name="Floor"/>
        <SceneObject name="Box"/>
    </SceneObjectSet>
    <Trajectory Robot="TestArm3" RobotNodeSet="Shoulder" name="Wave" dim="2">
        <Point id="0"><c value="0"/><c value="0"/></Point>
        <Point id="1"><c value="0.25"/><c value="-0.125"/></Point>
        <Point id="2"><c value="0.5"/><c value="-0.25"/></Point>
    </Trajectory>
    <Trajectory Robot="TestArm3" RobotNodeSet="Arm" name="Reach">
        <Point><c value="0.1"/><c value="0.2"/><c value="30"/></Point>
        <Point><c value="0.2"/><c value="0.3"/><c value="60"/></Point>
    </Trajectory>
</Scene>
