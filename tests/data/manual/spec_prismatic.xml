<?xml version="1.0" encoding="UTF-8" ?>
<!-- Spec section 4 reference values: a prismatic joint. Translation (100,0,0), direction z,
     limits -300..500 mm, child at (0,200,0). The position sensor hangs 50 mm along y on the
     moving frame (spec 3.11: sensor at (100,50,0), at q = 333 it is at (100,50,333)). -->
<Robot Type="SpecPrismatic" RootNode="root">

    <RobotNode name="root">
        <Child name="slider"/>
    </RobotNode>

    <RobotNode name="slider">
        <Transform>
            <Translation x="100" y="0" z="0"/>
        </Transform>
        <Joint type="prismatic">
            <TranslationDirection x="0" y="0" z="1"/>
            <Limits lo="-300" hi="500" units="mm"/>
        </Joint>
        <Sensor type="position" name="slider_sensor">
            <Transform>
                <Translation x="0" y="50" z="0"/>
            </Transform>
        </Sensor>
        <Child name="child"/>
    </RobotNode>

    <RobotNode name="child">
        <Transform>
            <Translation x="0" y="200" z="0"/>
        </Transform>
    </RobotNode>

</Robot>
