<?xml version="1.0" encoding="UTF-8" ?>
<!-- Spec 3.6.1 / 4: a limitless revolute joint, range [-180, 180] degree. Values outside the
     range wrap (3/2 pi is set as -1/2 pi). C-space distance from -0.75 pi to 0.75 pi is 0.5 pi,
     interpolating at 0.6 between them gives 0.95 pi. The child is 100 mm along x. -->
<Robot Type="SpecLimitless" RootNode="root">

    <RobotNode name="root">
        <Child name="wheel"/>
    </RobotNode>

    <RobotNode name="wheel">
        <Joint type="revolute">
            <Axis x="0" y="0" z="1"/>
            <Limits lo="-180" hi="180" units="degree" limitless="true"/>
        </Joint>
        <Child name="rim"/>
    </RobotNode>

    <RobotNode name="rim">
        <Transform>
            <Translation x="100" y="0" z="0"/>
        </Transform>
    </RobotNode>

</Robot>
