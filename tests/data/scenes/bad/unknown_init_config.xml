<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: initConfig must name a configuration of this robot. -->
<Scene name="Bad">
    <Robot name="Arm" initConfig="ready">
        <File>../robots/arm3.xml</File>
        <Configuration name="home"><Node name="Joint1" value="0" unit="radian"/></Configuration>
    </Robot>
</Scene>
