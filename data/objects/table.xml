<?xml version="1.0" encoding="UTF-8" ?>
<!-- Table: top 1200 (x) x 800 (y) x 40 mm, top surface at z = 750, four 50 x 50 x 710 mm legs.
     Frame on the floor below the centre of the top. Units: mm, kg.
     Primitive transforms accumulate (each is relative to the previous primitive):
     top centre (0,0,730); legs at (560,360,355), (-560,360,355), (-560,-360,355), (560,-360,355). -->
<Obstacle name="Table">
    <Visualization>
        <Primitives>
            <Box width="1200" height="800" depth="40">
                <Transform>
                    <Translation x="0" y="0" z="730"/>
                </Transform>
            </Box>
            <Box width="50" height="50" depth="710">
                <Transform>
                    <Translation x="560" y="360" z="-375"/>
                </Transform>
            </Box>
            <Box width="50" height="50" depth="710">
                <Transform>
                    <Translation x="-1120" y="0" z="0"/>
                </Transform>
            </Box>
            <Box width="50" height="50" depth="710">
                <Transform>
                    <Translation x="0" y="-720" z="0"/>
                </Transform>
            </Box>
            <Box width="50" height="50" depth="710">
                <Transform>
                    <Translation x="1120" y="0" z="0"/>
                </Transform>
            </Box>
        </Primitives>
        <UseAsCollisionModel/>
    </Visualization>
    <Physics>
        <Mass value="25" units="kg"/>
        <SimulationType value="Static"/>
    </Physics>
</Obstacle>
