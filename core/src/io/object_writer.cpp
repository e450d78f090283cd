#include <simox/io/object_writer.hpp>

#include "xml_reading.hpp"
#include "xml_writing.hpp"

#include <sstream>

namespace simox::io
{
using namespace detail;

namespace
{
std::string attribute(const std::string& name, const std::string& value)
{
    return xmlAttribute(name, value);
}
} // namespace

std::string writeGraspSet(const GraspSetSpec& set, const std::string& indent)
{
    std::ostringstream out;
    const std::string in1 = indent + kIndentStep;
    out << indent << "<GraspSet" << attribute("name", set.name)
        << attribute("RobotType", set.robotType) << attribute("EndEffector", set.endEffector)
        << ">\n";
    for (const GraspSpec& g : set.grasps)
    {
        out << in1 << "<Grasp" << attribute("name", g.name)
            << attribute("quality", formatNumber(g.quality)) << attribute("Creation", g.creation);
        if (!g.preshape.empty())
            out << attribute("Preshape", g.preshape);
        out << ">\n" << matrix4x4Xml(g.objectInTcp, in1 + kIndentStep);
        if (g.configuration)
            out << configurationXml(*g.configuration, "Configuration", in1 + kIndentStep);
        out << in1 << "</Grasp>\n";
    }
    out << indent << "</GraspSet>\n";
    return out.str();
}

std::string writeObject(const ObjectSpec& object, const std::string& indent)
{
    std::ostringstream out;
    const std::string tag = rootTagOf(object.kind);
    const std::string in1 = indent + kIndentStep;
    out << indent << "<" << tag << attribute("name", object.name) << ">\n";
    const bool sharedCollision =
        object.visualization.present && object.visualization.useAsCollisionModel;
    out << geometryXml(object.visualization, "Visualization", in1, sharedCollision);
    if (!sharedCollision)
        out << geometryXml(object.collision, "CollisionModel", in1, false);
    out << physicsXml(object.physics, in1);
    if (object.globalPose.matrix() != Eigen::Matrix4d::Identity())
        out << in1 << "<GlobalPose>\n"
            << matrix4x4Xml(object.globalPose, in1 + kIndentStep) << in1 << "</GlobalPose>\n";
    if (object.kind == ObjectKind::ManipulationObject)
        for (const GraspSetSpec& set : object.graspSets)
            out << writeGraspSet(set, in1);
    out << indent << "</" << tag << ">\n";
    return out.str();
}

std::string writeObjectDocument(const ObjectSpec& object)
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + writeObject(object, "");
}

} // namespace simox::io
