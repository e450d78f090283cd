<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cereal box 60 (x) x 190 (y) x 290 (z) mm, frame at the box centre. Units: mm, kg.
     Grasps for DemoArm / Hand: the Transform is the object pose in the TCP frame
     (TCP z = approach direction, the hand closes along TCP y). -->
<ManipulationObject name="CerealBox">
    <Visualization>
        <Primitives>
            <Box width="60" height="190" depth="290"/>
        </Primitives>
        <UseAsCollisionModel/>
    </Visualization>
    <Physics>
        <Mass value="0.5" units="kg"/>
        <CoM location="VisualizationBBoxCenter"/>
        <Friction value="0.6"/>
    </Physics>
    <GraspSet name="DemoHandGrasps" RobotType="DemoArm" EndEffector="Hand">
        <!-- from above, closing across the 60 mm thickness; TCP 40 mm below the top face -->
        <Grasp name="TopGrasp" quality="0.8" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Matrix4x4>
                    <row1 c1="0" c2="1" c3="0" c4="0"/>
                    <row2 c1="1" c2="0" c3="0" c4="0"/>
                    <row3 c1="0" c2="0" c3="-1" c4="105"/>
                    <row4 c1="0" c2="0" c3="0" c4="1"/>
                </Matrix4x4>
            </Transform>
            <Configuration name="TopGrasp">
                <Node name="Thumb_Joint1" value="10" unit="degree"/>
                <Node name="Thumb_Joint2" value="10" unit="degree"/>
                <Node name="Index_Joint1" value="10" unit="degree"/>
                <Node name="Index_Joint2" value="10" unit="degree"/>
                <Node name="Index_Joint3" value="5" unit="degree"/>
                <Node name="Middle_Joint1" value="10" unit="degree"/>
                <Node name="Middle_Joint2" value="10" unit="degree"/>
                <Node name="Middle_Joint3" value="5" unit="degree"/>
            </Configuration>
        </Grasp>
        <!-- from the +y end face, closing across the thickness; TCP 40 mm inside the end face -->
        <Grasp name="EndGrasp" quality="0.6" Creation="hand-made" Preshape="Grasp">
            <Transform>
                <Matrix4x4>
                    <row1 c1="0" c2="0" c3="-1" c4="0"/>
                    <row2 c1="1" c2="0" c3="0" c4="0"/>
                    <row3 c1="0" c2="-1" c3="0" c4="55"/>
                    <row4 c1="0" c2="0" c3="0" c4="1"/>
                </Matrix4x4>
            </Transform>
            <Configuration name="EndGrasp">
                <Node name="Thumb_Joint1" value="10" unit="degree"/>
                <Node name="Thumb_Joint2" value="10" unit="degree"/>
                <Node name="Index_Joint1" value="10" unit="degree"/>
                <Node name="Index_Joint2" value="10" unit="degree"/>
                <Node name="Index_Joint3" value="5" unit="degree"/>
                <Node name="Middle_Joint1" value="10" unit="degree"/>
                <Node name="Middle_Joint2" value="10" unit="degree"/>
                <Node name="Middle_Joint3" value="5" unit="degree"/>
            </Configuration>
        </Grasp>
    </GraspSet>
</ManipulationObject>
