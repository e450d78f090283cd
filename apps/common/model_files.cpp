#include "model_files.hpp"

#include <VirtualRobot/RuntimeEnvironment.h>
#include <simox/core/exception.hpp>
#include <simox/core/input_file.hpp>

#include <simox/xml/xml_document.hpp>

#include <filesystem>

namespace simox::tool
{

ModelFileKind detectModelFileKind(const std::string& file)
{
    std::string resolved = file;
    // A folder, a FIFO or a device given by its path is refused as what it is (not searched for).
    if (const std::string why = whyNotARegularFile(file); !why.empty() && std::filesystem::exists(file))
        throw simox::Exception(file, 0, why);
    if (!VirtualRobot::RuntimeEnvironment::getDataFileAbsolute(resolved))
        throw simox::Exception(file, 0, "no such file (also searched the data paths)");
    const xml::Document document = xml::Document::parseFile(resolved);
    for (const auto& e : document.documentNode().children())
    {
        if (e->is("robot") || e->is("model") || e->name() == "mujoco") // Simox XML, URDF, MJCF
            return ModelFileKind::Robot;
        if (e->name() == "ManipulationObject")
            return ModelFileKind::ManipulationObject;
        if (e->name() == "Obstacle")
            return ModelFileKind::Obstacle;
        if (e->name() == "Scene")
            return ModelFileKind::Scene;
    }
    throw simox::Exception(
        resolved, document.root().line(),
        "not a Simox, URDF or MJCF file: expected a <Robot>, <robot>, <mujoco>, <ManipulationObject>, <Obstacle> or <Scene> element, got <" +
            document.root().name() + ">");
}

namespace
{
// --package NAME=DIR: package://NAME/... in URDF files resolves below DIR.
void takePackage(const std::string& text)
{
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw UsageError("--package: expected NAME=DIR, got '" + text + "'");
    const std::string dir = text.substr(eq + 1);
    if (!VirtualRobot::RuntimeEnvironment::addPackagePath(text.substr(0, eq), dir))
        throw UsageError("--package: '" + dir + "' is not a folder");
}
} // namespace

void takeDataPaths(std::vector<std::string>& rest)
{
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < rest.size(); ++i)
    {
        std::string dir;
        if (rest[i] == "--data-path")
        {
            if (i + 1 >= rest.size())
                throw UsageError("--data-path needs a folder");
            dir = rest[++i];
        }
        else if (rest[i].rfind("--data-path=", 0) == 0)
            dir = rest[i].substr(12);
        else if (rest[i] == "--package" || rest[i].rfind("--package=", 0) == 0)
        {
            if (rest[i] == "--package" && i + 1 >= rest.size())
                throw UsageError("--package needs NAME=DIR");
            takePackage(rest[i] == "--package" ? rest[++i] : rest[i].substr(10));
            continue;
        }
        else
        {
            kept.push_back(rest[i]);
            continue;
        }
        if (!std::filesystem::is_directory(dir))
            throw UsageError("--data-path: '" + dir + "' is not a folder");
        VirtualRobot::RuntimeEnvironment::addDataPath(dir);
    }
    rest = std::move(kept);
}

} // namespace simox::tool
