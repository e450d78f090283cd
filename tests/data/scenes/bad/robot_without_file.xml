<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: a scene robot needs exactly one <File>. -->
<Scene name="Bad">
    <Robot name="Arm">
        <Configuration name="home"><Node name="Joint1" value="0" unit="radian"/></Configuration>
    </Robot>
</Scene>
