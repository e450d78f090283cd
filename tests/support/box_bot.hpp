#pragma once
// BoxBot: a robot of four boxes whose collisions and distances are known by hand, for the
// collision world's tests and the `simox collide` command's.

#include <string>

namespace simox::test
{

/// BoxBot: Base, a 100 mm cube at the origin (the root, fixed); Upper, a 40 mm cube on a
/// z-axis joint at z = 70 (x, y in [-20, 20], z in [50, 90]); Side, a 40 mm cube on a z-axis
/// joint at (0, 35, 70) (y in [15, 55]); below Upper a frame without geometry (Joint, an x-axis
/// joint at Upper's origin) carrying Tip, a 28 mm cube 30 mm above (x, y in [-14, 14], z in
/// [86, 114]). At q = 0: Upper and Side overlap by 5 mm in y, Side and Tip are 1 mm apart (y 15
/// against 14), Base and Tip 36 mm (z 50 against 86). Side may name Upper in IgnoreCollision.
inline std::string boxBotXml(bool sideIgnoresUpper)
{
    auto joint = [](const char* axis)
    {
        return std::string("<Joint type=\"revolute\"><Axis ") + axis +
               "/><Limits lo=\"-90\" hi=\"90\" units=\"degree\"/></Joint>";
    };
    auto cube = [](const char* name, double size, double x, double y, double z,
                   const std::string& jointXml, const std::string& children,
                   const std::string& physics)
    {
        return std::string("<RobotNode name=\"") + name + "\"><Transform><Translation x=\"" +
               std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" z=\"" + std::to_string(z) +
               "\"/></Transform>" + jointXml + "<Visualization><Primitives><Box width=\"" +
               std::to_string(size) + "\" height=\"" + std::to_string(size) + "\" depth=\"" +
               std::to_string(size) + "\"/></Primitives><UseAsCollisionModel/></Visualization>" +
               physics + children + "</RobotNode>";
    };
    const std::string ignore =
        sideIgnoresUpper ? "<Physics><IgnoreCollision name=\"Upper\"/></Physics>" : "";
    const std::string zAxis = joint("x=\"0\" y=\"0\" z=\"1\"");
    return "<Robot Type=\"BoxBot\" RootNode=\"Base\">" +
           cube("Base", 100, 0, 0, 0, "", "<Child name=\"Upper\"/><Child name=\"Side\"/>", "") +
           cube("Upper", 40, 0, 0, 70, zAxis, "<Child name=\"Joint\"/>", "") +
           cube("Side", 40, 0, 35, 70, zAxis, "", ignore) + "<RobotNode name=\"Joint\">" +
           joint("x=\"1\" y=\"0\" z=\"0\"") + "<Child name=\"Tip\"/></RobotNode>" +
           cube("Tip", 28, 0, 0, 30, "", "", "") + "</Robot>";
}

} // namespace simox::test
