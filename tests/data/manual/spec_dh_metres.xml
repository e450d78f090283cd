<?xml version="1.0" encoding="UTF-8" ?>
<!-- Spec 3.5 / 4: DH lengths in metres. a = 1 m gives a local translation x = 1000 mm;
     the second DH mixes metres and degrees (a = 0.1 m, d = 0.25 m, theta = 90 degree). -->
<Robot Type="SpecDHMetres" RootNode="root">

    <RobotNode name="root">
        <Child name="joint1"/>
    </RobotNode>

    <RobotNode name="joint1">
        <Transform>
            <DH a="1" d="0" theta="0" alpha="0" unitsLength="m"/>
        </Transform>
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-180" hi="180" units="degree"/>
        </Joint>
        <Child name="end"/>
    </RobotNode>

    <RobotNode name="end">
        <Transform>
            <DH a="0.1" d="0.25" theta="90" alpha="0" unitsLength="m" unitsAngle="degree"/>
        </Transform>
    </RobotNode>

</Robot>
