<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the included manipulation object file does not exist. -->
<Scene name="Bad">
    <ManipulationObject name="Cup">
        <File>objects/no_such_cup.xml</File>
    </ManipulationObject>
</Scene>
