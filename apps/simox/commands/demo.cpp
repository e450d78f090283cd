// simox demo [--scene FILE]: the main job. Loads the demo scene (robot, table, objects, grasps)
// and prints its summary and the TCP pose at the scene's configurations and trajectory points.
// Later stages (planning, grasping, a picture) add to this command.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/Trajectory.h>
#include <simox/core/exception.hpp>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/math/pose.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox demo [--scene FILE] [--rns NAME]

The main job: loads the demo scene (default: scenes/demo_scene.xml of the project's data, which
an install keeps in PREFIX/share/simox and the build tree reads from the source tree), prints
what it holds, and the pose of the node set's TCP (default node set: Arm) at each configuration
and trajectory point of the scene, and where each grasp would put the TCP.
)";

void printPose(const std::string& label, const Eigen::Matrix4f& m)
{
    const Eigen::Vector3d rpy = math::rotationToRpy(m.block<3, 3>(0, 0).cast<double>());
    std::printf("  %-28s x %9.2f  y %9.2f  z %9.2f mm   roll %7.3f  pitch %7.3f  yaw %7.3f rad\n",
                label.c_str(), m(0, 3), m(1, 3), m(2, 3), rpy.x(), rpy.y(), rpy.z());
}

/// The project's data folder: ../share/simox beside this executable (an install), else, only for
/// the executable of the build tree, the source tree's data/.
std::filesystem::path projectDataDir()
{
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path binDir = error ? std::filesystem::path() : executable.parent_path();
    const std::filesystem::path installed = binDir / ".." / "share" / "simox";
    if (!binDir.empty() && std::filesystem::is_directory(installed / "scenes", error))
        return std::filesystem::weakly_canonical(installed, error);
    if (!binDir.empty() && std::filesystem::equivalent(binDir, SIMOX_TOOL_BUILD_BIN_DIR, error))
        return SIMOX_TOOL_PROJECT_DATA_DIR;
    throw simox::Exception(
        "demo: expected the project's data in " + installed.lexically_normal().string() +
        " (installed with simox), got no such folder; pass --scene FILE");
}

} // namespace

int runDemo(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string sceneFile;
    std::string rnsName = "Arm";
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        if ((a == "--scene" || a == "--rns") && i + 1 < options.rest.size())
            (a == "--scene" ? sceneFile : rnsName) = options.rest[++i];
        else
            throw UsageError("demo: unexpected argument '" + a + "'");
    }
    if (sceneFile.empty())
    {
        const std::filesystem::path data = projectDataDir();
        // Robots and objects the scene names resolve in the same data folder.
        VirtualRobot::RuntimeEnvironment::addDataPath(data.string(), true);
        sceneFile = (data / "scenes" / "demo_scene.xml").string();
    }

    const auto start = std::chrono::steady_clock::now();
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(sceneFile);
    const double loadMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("scene '%s' from %s (loaded in %.1f ms)\n", scene->getName().c_str(),
                sceneFile.c_str(), loadMs);
    std::printf("  %zu robot(s), %zu obstacle(s), %zu manipulation object(s), %zu object set(s), "
                "%zu trajectory(ies)\n",
                scene->getRobots().size(), scene->getObstacles().size(),
                scene->getManipulationObjects().size(), scene->getSceneObjectSets().size(),
                scene->getTrajectories().size());

    for (const VirtualRobot::RobotPtr& robot : scene->getRobots())
    {
        std::printf(
            "\nrobot '%s' (type %s): %zu nodes, %d joints, %zu node sets, %zu end effectors\n",
            robot->getName().c_str(), robot->getType().c_str(), robot->getNumberOfRobotNodes(),
            robot->model().nq(), robot->getRobotNodeSets().size(), robot->getEndEffectors().size());
        VirtualRobot::RobotNodeSetPtr rns = robot->getRobotNodeSet(rnsName);
        if (!rns)
            throw UsageError("demo: robot '" + robot->getName() + "' has no node set '" + rnsName +
                             "'");
        std::printf("TCP '%s' of node set '%s' (%u joints):\n", rns->getTCP()->getName().c_str(),
                    rnsName.c_str(), rns->getSize());
        printPose("as loaded", rns->getTCP()->getGlobalPose());
        for (const VirtualRobot::RobotConfigPtr& config : scene->getRobotConfigs(robot))
        {
            robot->setConfig(config);
            printPose("configuration '" + config->getName() + "'", rns->getTCP()->getGlobalPose());
        }
        for (const VirtualRobot::TrajectoryPtr& trajectory : scene->getTrajectories())
        {
            if (trajectory->getRobotNodeSet()->getName() != rnsName)
                continue;
            for (unsigned int p = 0; p < trajectory->getNumberOfPoints(); ++p)
            {
                rns->setJointValues(trajectory->getPoint(p));
                printPose("'" + trajectory->getName() + "' point " + std::to_string(p),
                          rns->getTCP()->getGlobalPose());
            }
        }
        for (const VirtualRobot::ManipulationObjectPtr& object : scene->getManipulationObjects())
            for (const VirtualRobot::GraspSetPtr& grasps : object->getGraspSets())
            {
                if (grasps->getRobotType() != robot->getType())
                    continue;
                for (const VirtualRobot::GraspPtr& g : grasps->getGrasps())
                    printPose("grasp " + object->getName() + "/" + g->getName(),
                              g->getTcpPoseGlobal(object->getGlobalPose()));
            }
    }
    return 0;
}

} // namespace simox::tool
