// simox convert IN OUT [--format simox|urdf] [--package NAME=DIR] [--data-path DIR]: a robot in
// any format the readers know (Simox XML, URDF, MJCF) written as Simox XML or URDF.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"

#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/atomic_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/io/urdf_writer.hpp>
#include <simox/model/robot_data.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox convert IN OUT [--format simox|urdf] [--copy-meshes] [--package NAME=DIR]
                            [--data-path DIR]

Reads the robot IN (Simox XML, URDF or MJCF, told apart by content) and writes it to OUT as
Simox XML or URDF (--format; by default urdf when OUT ends in .urdf, else simox). Mesh files are
referenced, not copied: URDF output names a mesh below a --package folder package://NAME/...,
any other relative to OUT's folder. With --copy-meshes every mesh file is copied into the folder
OUT_STEM_meshes beside OUT (a file name used twice gets a number in front) and OUT refers to the
copies. OUT and each copy are written atomically (a temporary file renamed); nothing is written
when reading or converting fails (exit status 2). See docs/file-formats.md.
)";

// Where --copy-meshes puts each mesh file the model references: one name per source file.
std::map<std::string, std::filesystem::path> meshCopies(const model::RobotModel& model,
                                                        const std::filesystem::path& folder)
{
    std::map<std::string, std::filesystem::path> copies;
    std::set<std::string> taken;
    for (const model::Node& node : model.nodes())
        for (const model::GeometrySpec* spec : {&node.visualization, &node.collision})
            for (const model::MeshFileRef& file : spec->files)
            {
                if (file.path.empty() || copies.count(file.path))
                    continue;
                std::string name = std::filesystem::path(file.path).filename().string();
                for (int k = 1; taken.count(name); ++k)
                    name = std::to_string(k) + "_" + std::filesystem::path(file.path).filename().string();
                taken.insert(name);
                copies.emplace(file.path, folder / name);
            }
    return copies;
}

// Each copy through a temporary file and a rename, so that a copy is whole or absent.
void copyMeshes(const std::map<std::string, std::filesystem::path>& copies, const std::filesystem::path& folder)
{
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
        throw simox::Exception("convert: cannot create " + folder.string() + ": " + ec.message());
    for (const auto& [source, target] : copies)
    {
        const std::filesystem::path temporary = target.string() + ".tmp";
        std::filesystem::copy_file(source, temporary, std::filesystem::copy_options::overwrite_existing, ec);
        if (!ec)
            std::filesystem::rename(temporary, target, ec);
        if (ec)
        {
            std::filesystem::remove(temporary);
            throw simox::Exception("convert: cannot copy mesh " + source + " to " + target.string() + ": " + ec.message());
        }
    }
}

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
    bool copy = false;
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
        else if (a == "--copy-meshes")
            copy = true;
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
    const std::filesystem::path outFolder = std::filesystem::absolute(out).parent_path();
    const std::filesystem::path meshFolder = outFolder / (out.stem().string() + "_meshes");
    const std::map<std::string, std::filesystem::path> copies =
        copy ? meshCopies(*model, meshFolder) : std::map<std::string, std::filesystem::path>{};
    std::string text;
    if (format == "urdf")
    {
        io::UrdfWriteOptions o;
        for (const auto& [name, dir] : VirtualRobot::RuntimeEnvironment::getPackagePaths())
            o.packages.emplace_back(name, dir);
        o.relativeTo = outFolder;
        if (copy)
            o.meshFile = [&](const std::string& path) { return copies.at(path).string(); };
        text = io::writeUrdf(*model, o);
    }
    else
    {
        io::RobotWriteOptions o;
        if (copy) // relative to OUT, as the Simox reader resolves them
            o.meshFile = [&](const std::string& path) {
                return copies.at(path).lexically_relative(outFolder).generic_string();
            };
        text = io::writeRobot(*model, data, o);
    }
    if (copy)
        copyMeshes(copies, meshFolder);
    simox::writeFileAtomically(out.string(), text);
    std::cout << "wrote " << out.string() << " (" << format << ", " << model->numberOfNodes() << " nodes, "
              << model->numberOfJoints() << " joints)\n";
    if (copy)
        std::cout << "copied " << copies.size() << " mesh files into " << meshFolder.string() << "\n";
    return 0;
}

} // namespace simox::tool
