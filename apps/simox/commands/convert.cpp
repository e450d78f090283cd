// simox convert IN OUT [--format simox|urdf] [--package NAME=DIR] [--data-path DIR]: a robot in
// any format the readers know (Simox XML, URDF, MJCF) written as Simox XML or URDF.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"

#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/atomic_file.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/io/urdf_writer.hpp>
#include <simox/model/robot_data.hpp>

#include <filesystem>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox convert IN OUT [--format simox|urdf] [--package NAME=DIR] [--data-path DIR]

Reads the robot IN (Simox XML, URDF or MJCF, told apart by content) and writes it to OUT as
Simox XML or URDF (--format; by default urdf when OUT ends in .urdf, else simox). Mesh files are
referenced, not copied: URDF output names a mesh below a --package folder package://NAME/...,
any other relative to OUT's folder. OUT is written atomically (a temporary file renamed), and not
at all when reading or writing fails (exit status 2). See docs/file-formats.md.
)";

} // namespace

int runConvert(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::vector<std::string> files;
    std::string format;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        if (a == "--format")
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("--format needs simox or urdf");
            format = options.rest[++i];
        }
        else if (a.rfind("--format=", 0) == 0)
            format = a.substr(9);
        else if (a.rfind("--", 0) == 0)
            throw UsageError("convert: unknown option '" + a + "'");
        else
            files.push_back(a);
    }
    if (files.size() != 2)
        throw UsageError("convert: expected IN and OUT (simox convert IN OUT)");
    const std::filesystem::path out = files[1];
    if (format.empty())
        format = out.extension() == ".urdf" ? "urdf" : "simox";
    if (format != "simox" && format != "urdf")
        throw UsageError("--format: expected simox or urdf, got '" + format + "'");

    VirtualRobot::RobotIO::LoadOptions load;
    load.description = VirtualRobot::RobotIO::eFull;
    const std::shared_ptr<const model::RobotModel> model = VirtualRobot::RobotIO::loadRobotModel(files[0], load);
    const model::RobotData data(*model);
    std::string text;
    if (format == "urdf")
    {
        io::UrdfWriteOptions o;
        for (const auto& [name, dir] : VirtualRobot::RuntimeEnvironment::getPackagePaths())
            o.packages.emplace_back(name, dir);
        o.relativeTo = std::filesystem::absolute(out).parent_path();
        text = io::writeUrdf(*model, o);
    }
    else
        text = io::writeRobot(*model, data);
    simox::writeFileAtomically(out.string(), text);
    std::cout << "wrote " << out.string() << " (" << format << ", " << model->numberOfNodes() << " nodes, "
              << model->numberOfJoints() << " joints)\n";
    return 0;
}

} // namespace simox::tool
