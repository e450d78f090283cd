<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: an object without <File> needs a name. -->
<Obstacle>
    <Visualization><Primitives><Box width="1" height="1" depth="1"/></Primitives></Visualization>
</Obstacle>
