<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the root tag of an object file is case-sensitive. -->
<manipulationobject name="Box">
    <Visualization><Primitives><Box width="1" height="1" depth="1"/></Primitives></Visualization>
</manipulationobject>
