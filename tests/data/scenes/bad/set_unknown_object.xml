<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: a SceneObjectSet member must be an obstacle or manipulation object of the scene. -->
<Scene name="Bad">
    <Obstacle name="Floor">
        <Visualization><Primitives><Box width="10" height="10" depth="1"/></Primitives></Visualization>
    </Obstacle>
    <SceneObjectSet name="Environment">
        <SceneObject name="Floor"/>
        <SceneObject name="Ceiling"/>
    </SceneObjectSet>
</Scene>
