#include <simox/io/scene_writer.hpp>

#include "xml_reading.hpp"
#include "xml_writing.hpp"

#include <simox/io/object_writer.hpp>

#include <sstream>

namespace simox::io
{
using namespace detail;

namespace
{
const std::string kIn1 = "    ", kIn2 = "        ", kIn3 = "            ";

std::string attribute(const std::string& name, const std::string& value)
{
    return xmlAttribute(name, value);
}

void writeRobot(std::ostringstream& out, const SceneRobotSpec& robot, const WarningSink& warnings)
{
    const simox::model::RobotModel& model = *robot.model;
    if (model.filename().empty())
    {
        if (warnings)
            warnings(simox::Warning{
                "", 0,
                "scene robot <" + robot.name +
                    "> was not loaded from a file and cannot be referenced: not written"});
        return;
    }
    out << kIn1 << "<Robot" << attribute("name", robot.name);
    if (!robot.initConfig.empty())
        out << attribute("initConfig", robot.initConfig);
    out << ">\n" << kIn2 << "<File>" << xmlEscape(model.filename()) << "</File>\n";
    for (const simox::model::ConfigurationSpec& c : robot.configurations)
        out << configurationXml(c, "Configuration", kIn2);
    for (const std::string& name : robot.sceneNodeSets)
    {
        const simox::model::NodeSetSpec* s = model.findNodeSet(name);
        if (!s)
            continue; // not a node set of this model: nothing to write
        out << kIn2 << "<RobotNodeSet" << attribute("name", s->name)
            << attribute("kinematicRoot", model.node(s->kinematicRoot).name);
        if (s->tcp != simox::model::kNoIndex)
            out << attribute("tcp", model.node(s->tcp).name);
        out << ">\n";
        for (simox::model::NodeIndex n : s->nodes)
            out << kIn3 << "<Node" << attribute("name", model.node(n).name) << "/>\n";
        out << kIn2 << "</RobotNodeSet>\n";
    }
    if (robot.globalPose.matrix() != Eigen::Matrix4d::Identity())
        out << kIn2 << "<GlobalPose>\n"
            << matrix4x4Xml(robot.globalPose, kIn3) << kIn2 << "</GlobalPose>\n";
    out << kIn1 << "</Robot>\n";
}

// The list an object is in decides its tag, whatever its kind says.
std::string objectXml(ObjectSpec object, ObjectKind kind)
{
    object.kind = kind;
    return writeObject(object, kIn1);
}
} // namespace

std::string writeScene(const SceneSpec& scene, const WarningSink& warnings)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<Scene" << attribute("name", scene.name) << ">\n";
    for (const SceneRobotSpec& robot : scene.robots)
        writeRobot(out, robot, warnings);
    for (const ObjectSpec& o : scene.obstacles)
        out << objectXml(o, ObjectKind::Obstacle);
    for (const ObjectSpec& o : scene.manipulationObjects)
        out << objectXml(o, ObjectKind::ManipulationObject);
    for (const SceneObjectSetSpec& set : scene.sceneObjectSets)
    {
        out << kIn1 << "<SceneObjectSet" << attribute("name", set.name) << ">\n";
        for (const std::string& member : set.members)
            out << kIn2 << "<SceneObject" << attribute("name", member) << "/>\n";
        out << kIn1 << "</SceneObjectSet>\n";
    }
    for (const TrajectorySpec& t : scene.trajectories)
    {
        out << kIn1 << "<Trajectory" << attribute("Robot", t.robotType)
            << attribute("RobotNodeSet", t.nodeSet) << attribute("name", t.name)
            << attribute("dim", std::to_string(t.dimension))
            << ">\n";
        for (std::size_t i = 0; i < t.points.size(); ++i)
        {
            out << kIn2 << "<Point" << attribute("id", std::to_string(i)) << ">";
            const Eigen::VectorXd& p = t.points[i];
            for (Eigen::Index k = 0; k < p.size(); ++k)
                out << "<c" << attribute("value", formatNumber(p[k])) << "/>";
            out << "</Point>\n";
        }
        out << kIn1 << "</Trajectory>\n";
    }
    out << "</Scene>\n";
    return out.str();
}

} // namespace simox::io
