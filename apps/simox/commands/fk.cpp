// simox fk ROBOT [--set NODE=VALUE ...] [--json]: global pose of every node after setting joints.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "option_values.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/model/kinematics.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <iomanip>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox fk ROBOT [--set NODE=VALUE ...] [--data-path DIR] [--json]

Loads the robot (structure only), sets the given joint values (radians or millimetres, clamped
to the joint limits as Simox does) and prints the global pose of every node: position in mm and
roll/pitch/yaw in rad as a table, or with --json {"nodes": [{"name", "joint_value", "pose":
[16 numbers, row-major 4x4, mm]}]}.
)";

} // namespace

int runFk(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file;
    std::vector<std::pair<std::string, double>> assignments;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        if (a == "--set")
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("--set needs NODE=VALUE");
            assignments.push_back(parseJointAssignment(options.rest[++i]));
        }
        else if (a.rfind("--set=", 0) == 0)
            assignments.push_back(parseJointAssignment(a.substr(6)));
        else if (a.rfind("--", 0) == 0)
            throw UsageError("fk: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("fk: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("fk: which robot? (simox fk ROBOT)");

    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eStructure);
    const model::RobotModel& model = robot->model();
    for (const auto& [name, value] : assignments)
    {
        const model::NodeIndex node = model.findNode(name);
        if (node == model::kNoIndex)
            throw UsageError("fk: the robot has no node '" + name + "'");
        if (model.node(node).jointIndex == model::kNoIndex)
            throw UsageError("fk: node '" + name + "' is fixed; it has no joint value");
        if (model::isMultiDof(model.node(node).joint.type))
            throw UsageError("fk: node '" + name + "' has a " + model::toString(model.node(node).joint.type) +
                             " joint with " + std::to_string(model.node(node).joint.nq()) +
                             " values; --set takes revolute and prismatic joints");
        model::setJointValue(model, robot->data(), node, value);
    }

    const model::RobotData& data = robot->data();
    if (options.json)
    {
        nlohmann::json nodes = nlohmann::json::array();
        for (model::NodeIndex i = 0; i < static_cast<model::NodeIndex>(model.numberOfNodes()); ++i)
        {
            const Eigen::Matrix4d m = data.globalPose(i).matrix();
            nlohmann::json pose = nlohmann::json::array();
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    pose.push_back(m(r, c));
            nlohmann::json entry{{"name", model.node(i).name}, {"pose", pose}};
            const model::Node& node = model.node(i);
            if (node.jointIndex != model::kNoIndex && model::isMultiDof(node.joint.type))
            {
                nlohmann::json values = nlohmann::json::array(); // joint_configuration.hpp's layout
                for (int k = 0; k < node.joint.nq(); ++k)
                    values.push_back(data.q[node.jointIndex + k]);
                entry["joint_values"] = values;
            }
            else if (node.jointIndex != model::kNoIndex)
                entry["joint_value"] = model::jointValue(model, data, i);
            nodes.push_back(entry);
        }
        std::cout << jsonText(nlohmann::json{{"nodes", nodes}}) << '\n';
        return 0;
    }
    std::cout << std::left << std::setw(32) << "node" << std::right << std::setw(12) << "q" << std::setw(12) << "x"
              << std::setw(12) << "y" << std::setw(12) << "z" << std::setw(10) << "roll" << std::setw(10) << "pitch"
              << std::setw(10) << "yaw" << '\n'
              << std::fixed;
    for (model::NodeIndex i = 0; i < static_cast<model::NodeIndex>(model.numberOfNodes()); ++i)
    {
        const Pose& p = data.globalPose(i);
        const Eigen::Vector3d rpy = math::rotationToRpy(p.linear());
        std::cout << std::left << std::setw(32) << model.node(i).name << std::right << std::setprecision(4)
                  << std::setw(12);
        if (model.node(i).jointIndex != model::kNoIndex && model::isMultiDof(model.node(i).joint.type))
            std::cout << model::toString(model.node(i).joint.type);
        else if (model.node(i).jointIndex != model::kNoIndex)
            std::cout << model::jointValue(model, data, i);
        else
            std::cout << "-";
        std::cout << std::setprecision(3) << std::setw(12) << p.translation().x() << std::setw(12)
                  << p.translation().y() << std::setw(12) << p.translation().z() << std::setprecision(4)
                  << std::setw(10) << rpy.x() << std::setw(10) << rpy.y() << std::setw(10) << rpy.z() << '\n';
    }
    return 0;
}

} // namespace simox::tool
