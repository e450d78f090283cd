<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: <Colour> is no child of an object. -->
<ManipulationObject name="Box">
    <Visualization><Primitives><Box width="1" height="1" depth="1"/></Primitives></Visualization>
    <Colour r="1" g="0" b="0"/>
</ManipulationObject>
