<?xml version="1.0" encoding="UTF-8"?>
<!-- A planar two-link arm (300 mm and 200 mm, both joints +-180 degrees about z): its TCP reaches
     the annulus 100 <= r <= 500 mm in the plane z = 0, with orientation Rz(q1 + q2). Used by the
     tests of `simox reach` (tests/workspace). -->
<Robot Type="PlanarArm" RootNode="Base">
  <RobotNode name="Base"><Child name="Joint1"/></RobotNode>
  <RobotNode name="Joint1">
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-180" hi="180" units="degree"/></Joint>
    <Child name="Joint2"/>
  </RobotNode>
  <RobotNode name="Joint2">
    <Transform><Translation x="300" y="0" z="0"/></Transform>
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-180" hi="180" units="degree"/></Joint>
    <Child name="TCP"/>
  </RobotNode>
  <RobotNode name="TCP"><Transform><Translation x="200" y="0" z="0"/></Transform></RobotNode>
  <RobotNodeSet name="Arm" kinematicRoot="Base" tcp="TCP"><Node name="Joint1"/><Node name="Joint2"/></RobotNodeSet>
  <RobotNodeSet name="Backwards" tcp="TCP"><Node name="Joint2"/><Node name="Joint1"/></RobotNodeSet>
</Robot>
