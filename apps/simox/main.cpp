#include "command_line.hpp"
#include "commands.hpp"

#include <simox/core/exception.hpp>
#include <cstring>
#include <exception>
#include <iostream>

namespace
{

using simox::tool::Command;

// One line per command.
const Command kCommands[] = {
    {"plugins", "list the plugins found, loaded and refused, and the backend each kind uses",
     simox::tool::runPlugins},
    {"config", "show the effective configuration and where each value came from",
     simox::tool::runConfig},
    {"mesh", "mesh file: triangle/vertex counts, box in mm, loader used", simox::tool::runMesh},
    {"demo", "the main job: the demo scene, its configurations and grasps", simox::tool::runDemo},
    {"info", "summary of a robot, object, obstacle or scene file", simox::tool::runInfo},
    {"fk", "global pose of every node of a robot after setting joint values", simox::tool::runFk},
    {"ik", "inverse kinematics of a node set for a TCP pose (ik-solver plugins)", simox::tool::runIk},
    {"render", "PNG picture of a robot, object or scene, offscreen (visualization plugins)",
     simox::tool::runRender},
    {"collide", "colliding pairs and minimum distance of a robot or a scene (collision world)",
     simox::tool::runCollide},
    {"plan", "collision-free motion of a robot in a scene (planner plugins), shortcut, written",
     simox::tool::runPlan},
    {"convert", "a robot (Simox XML, URDF, MJCF) written as Simox XML or URDF", simox::tool::runConvert},
    {"grasp", "grasps of a hand on an object: plan them into the object's file, or evaluate them",
     simox::tool::runGrasp},
    {"simulate", "a scene on a physics engine (bullet, ode): joint motors, trajectory, final state",
     simox::tool::runSimulate},
    {"reach", "reachability/manipulability maps: build (all cores, mpirun), query a pose, info",
     simox::tool::runReach},
};

void printHelp(std::ostream& out)
{
    out << "usage: simox <command> [options]   (simox <command> --help for its "
           "options)\n\ncommands:\n";
    for (const Command& command : kCommands)
    {
        out << "  " << command.name;
        for (std::size_t i = std::strlen(command.name); i < 10; ++i)
            out << ' ';
        out << command.help << '\n';
    }
}

} // namespace

int main(int argc, char** argv)
{
    constexpr int kErrorStatus = 2;
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
    {
        printHelp(argc < 2 ? std::cerr : std::cout);
        return argc < 2 ? kErrorStatus : 0;
    }
    for (const Command& command : kCommands)
    {
        if (std::strcmp(argv[1], command.name) != 0)
            continue;
        try
        {
            simox::tool::prepareToolConfig(argc - 1, argv + 1);
            return command.run(argc - 1, argv + 1);
        }
        catch (const simox::tool::UsageError& e)
        {
            std::cerr << "simox: " << e.what() << '\n';
        }
        catch (const simox::Exception& e)
        {
            // what() already starts with FILE:LINE when the error is in a file.
            std::cerr << (e.file().empty() ? "simox: " : "") << e.what() << '\n';
        }
        catch (const std::exception& e)
        {
            std::cerr << "simox: " << e.what() << '\n';
        }
        return kErrorStatus;
    }
    std::cerr << "simox: unknown command '" << argv[1] << "'\n\n";
    printHelp(std::cerr);
    return kErrorStatus;
}
