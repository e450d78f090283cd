<?xml version="1.0" encoding="UTF-8" ?>
<!-- DemoScene: the DemoArm standing on a table, with a cereal box, a cup and a ball on the top.
     File paths use path="relative": they are resolved against this file's folder (data/scenes),
     so the scene loads from any working directory, with or without data/ as a data path.
     The table frame is the world origin; its top surface is at z = 750. Units: mm, degree. -->
<Scene name="DemoScene">

    <Robot name="DemoArm" initConfig="home">
        <File path="relative">../robots/demo_arm/demo_arm.xml</File>
        <!-- arm up, forearm forward, hand pointing down; hand open -->
        <Configuration name="home">
            <Node name="Joint1" value="0" unit="degree"/>
            <Node name="Joint2" value="0" unit="degree"/>
            <Node name="Joint3" value="0" unit="degree"/>
            <Node name="Joint4" value="90" unit="degree"/>
            <Node name="Joint5" value="0" unit="degree"/>
            <Node name="Joint6" value="90" unit="degree"/>
            <Node name="Joint7" value="0" unit="degree"/>
            <Node name="Thumb_Joint1" value="0" unit="degree"/>
            <Node name="Thumb_Joint2" value="0" unit="degree"/>
            <Node name="Index_Joint1" value="0" unit="degree"/>
            <Node name="Index_Joint2" value="0" unit="degree"/>
            <Node name="Index_Joint3" value="0" unit="degree"/>
            <Node name="Middle_Joint1" value="0" unit="degree"/>
            <Node name="Middle_Joint2" value="0" unit="degree"/>
            <Node name="Middle_Joint3" value="0" unit="degree"/>
        </Configuration>
        <!-- hand pointing down 104 mm above the table top, above the cup -->
        <Configuration name="ready">
            <Node name="Joint1" value="-15" unit="degree"/>
            <Node name="Joint2" value="45" unit="degree"/>
            <Node name="Joint3" value="0" unit="degree"/>
            <Node name="Joint4" value="90" unit="degree"/>
            <Node name="Joint5" value="0" unit="degree"/>
            <Node name="Joint6" value="45" unit="degree"/>
            <Node name="Joint7" value="0" unit="degree"/>
        </Configuration>
        <!-- robot base on the table top, 150 mm from the short edge at x = -600 -->
        <GlobalPose>
            <Transform>
                <Translation x="-450" y="0" z="750"/>
            </Transform>
        </GlobalPose>
    </Robot>

    <Obstacle name="Table">
        <File path="relative">../objects/table.xml</File>
        <GlobalPose>
            <Transform>
                <Translation x="0" y="0" z="0"/>
            </Transform>
        </GlobalPose>
    </Obstacle>

    <!-- objects stand on the top: z = 750 + half height -->
    <ManipulationObject name="CerealBox">
        <File path="relative">../objects/cereal_box.xml</File>
        <GlobalPose>
            <Transform>
                <Translation x="150" y="250" z="895"/>
                <rollpitchyaw roll="0" pitch="0" yaw="20" units="degree"/>
            </Transform>
        </GlobalPose>
    </ManipulationObject>

    <ManipulationObject name="Cup">
        <File path="relative">../objects/cup.xml</File>
        <GlobalPose>
            <Transform>
                <Translation x="100" y="-150" z="810"/>
            </Transform>
        </GlobalPose>
    </ManipulationObject>

    <ManipulationObject name="Ball">
        <File path="relative">../objects/ball.xml</File>
        <GlobalPose>
            <Transform>
                <Translation x="300" y="0" z="780"/>
            </Transform>
        </GlobalPose>
    </ManipulationObject>

    <SceneObjectSet name="Obstacles">
        <SceneObject name="Table"/>
    </SceneObjectSet>

    <SceneObjectSet name="Objects">
        <SceneObject name="CerealBox"/>
        <SceneObject name="Cup"/>
        <SceneObject name="Ball"/>
    </SceneObjectSet>

    <!-- home to ready, linear in joint space (rad); node-set order Joint1..Joint7 -->
    <Trajectory name="HomeToReady" Robot="DemoArm" RobotNodeSet="Arm" dim="7">
        <Point id="0">
            <c value="0.000000"/>
            <c value="0.000000"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
        </Point>
        <Point id="1">
            <c value="-0.065450"/>
            <c value="0.196350"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
            <c value="1.374447"/>
            <c value="0.000000"/>
        </Point>
        <Point id="2">
            <c value="-0.130900"/>
            <c value="0.392699"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
            <c value="1.178097"/>
            <c value="0.000000"/>
        </Point>
        <Point id="3">
            <c value="-0.196350"/>
            <c value="0.589049"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
            <c value="0.981748"/>
            <c value="0.000000"/>
        </Point>
        <Point id="4">
            <c value="-0.261799"/>
            <c value="0.785398"/>
            <c value="0.000000"/>
            <c value="1.570796"/>
            <c value="0.000000"/>
            <c value="0.785398"/>
            <c value="0.000000"/>
        </Point>
    </Trajectory>

</Scene>
