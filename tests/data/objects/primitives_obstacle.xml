<?xml version="1.0" encoding="UTF-8"?>
<!-- An obstacle made of primitives with a separate collision model. -->
<Obstacle name="Shelf">
    <Visualization>
        <Primitives>
            <Box width="800" height="400" depth="20"/>
            <Box width="800" height="400" depth="20">
                <Transform><Translation x="0" y="0" z="300"/></Transform>
            </Box>
        </Primitives>
    </Visualization>
    <CollisionModel>
        <Primitives>
            <Box width="800" height="400" depth="320">
                <Transform><Translation x="0" y="0" z="150"/></Transform>
            </Box>
        </Primitives>
    </CollisionModel>
    <GlobalPose>
        <Transform><Translation x="1000" y="0" z="500"/></Transform>
    </GlobalPose>
</Obstacle>
