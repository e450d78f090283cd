<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: only attribute 'name' is allowed on the object. -->
<ManipulationObject name="Box"
                    color="red">
    <Visualization><Primitives><Box width="1" height="1" depth="1"/></Primitives></Visualization>
</ManipulationObject>
