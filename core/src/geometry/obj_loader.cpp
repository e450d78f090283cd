#include "read_file.hpp"
#include "text_scanner.hpp"

#include <simox/geometry/mesh_post_processing.hpp>
#include <simox/geometry/obj_loader.hpp>

#include <simox/core/exception.hpp>

#include <map>

namespace simox::geometry
{
namespace
{

bool isObjKeyword(std::string_view token)
{
    static constexpr std::string_view kKeywords[] = {
        "v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s", "mtllib", "usemtl", "cstype", "deg", "curv", "surf"};
    for (std::string_view k : kKeywords)
        if (token == k)
            return true;
    return false;
}

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& message)
{
    throw simox::Exception(path.string(), line, "OBJ: " + message);
}

Color readColor(detail::TextScanner& scanner, float alpha)
{
    Color c;
    double r = 0, g = 0, b = 0;
    if (detail::parseNumber(scanner.token(), r))
    {
        g = b = r;
        detail::parseNumber(scanner.token(), g);
        detail::parseNumber(scanner.token(), b);
    }
    c.r = static_cast<float>(r);
    c.g = static_cast<float>(g);
    c.b = static_cast<float>(b);
    c.a = alpha;
    return c;
}

/// Materials of an MTL file by name; what a viewer needs, the rest is ignored.
std::map<std::string, Material, std::less<>> readMaterialLibrary(const std::filesystem::path& path)
{
    std::map<std::string, Material, std::less<>> out;
    const std::string data = detail::readWholeFile(path);
    detail::TextScanner scanner(data);
    Material* current = nullptr;
    while (scanner.nextLine())
    {
        const std::string_view key = scanner.token();
        double value = 0;
        if (key == "newmtl")
            current = &out[std::string(scanner.rest())];
        else if (current == nullptr)
            continue;
        else if (key == "Kd")
            current->diffuse = readColor(scanner, 1.0f);
        else if (key == "Ka")
            current->ambient = readColor(scanner, 1.0f);
        else if (key == "Ks")
            current->specular = readColor(scanner, 1.0f);
        else if (key == "Ns" && detail::parseNumber(scanner.token(), value))
            current->shininess = static_cast<float>(std::min(1.0, value / 1000.0));
        else if (key == "d" && detail::parseNumber(scanner.token(), value))
            current->transparency = static_cast<float>(1.0 - value);
        else if (key == "Tr" && detail::parseNumber(scanner.token(), value))
            current->transparency = static_cast<float>(value);
    }
    for (auto& [name, material] : out)
        material.diffuse.a = 1.0f - material.transparency;
    return out;
}

} // namespace

std::vector<std::string> ObjLoader::formats() const
{
    return {"Wavefront OBJ"};
}

bool ObjLoader::doCanRead(const MeshFileHeader& header) const
{
    // Inventor and VRML start with '#', which is also an OBJ comment.
    if (header.startsWith("#Inventor") || header.startsWith("#VRML"))
        return false;
    // A head cut mid-file may end in a fragment of a line: judge only complete lines.
    std::string_view head = header.head;
    if (head.size() < header.fileSize)
        head = head.substr(0, head.rfind('\n') == std::string_view::npos ? 0 : head.rfind('\n'));
    detail::TextScanner scanner(head);
    bool sawKeyword = false;
    while (scanner.nextLine())
    {
        const std::string_view token = scanner.token();
        if (token.empty() || token[0] == '#')
            continue;
        if (!isObjKeyword(token))
            return false;
        sawKeyword = true;
    }
    return sawKeyword;
}

MeshLoadResult ObjLoader::doLoad(const std::filesystem::path& path, const MeshLoadOptions& options) const
{
    const std::string data = detail::readWholeFile(path);
    if (data.empty())
        throw simox::Exception(path.string() + ": OBJ file is empty");
    MeshLoadResult result;
    result.loader = name();
    result.format = "obj";
    result.unitScale = kUnitScale;
    TriMesh& mesh = result.mesh;

    std::map<std::string, Material, std::less<>> library;
    std::map<std::string, std::uint32_t, std::less<>> materialIndex;
    bool usesMaterials = false;
    std::uint32_t currentMaterial = 0;
    std::vector<std::uint32_t> polygon;

    detail::TextScanner scanner(data);
    while (scanner.nextLine())
    {
        const std::string_view key = scanner.token();
        if (key.empty() || key[0] == '#')
            continue;
        if (key == "v")
        {
            Eigen::Vector3d p;
            for (int k = 0; k < 3; ++k)
                if (!detail::parseNumber(scanner.token(), p[k]))
                    fail(path, scanner.lineNumber(), "expected three numbers after 'v'");
            if (!p.allFinite())
                fail(path, scanner.lineNumber(), "non-finite vertex");
            mesh.vertices.push_back(p.cast<float>());
        }
        else if (key == "f")
        {
            polygon.clear();
            for (std::string_view corner = scanner.token(); !corner.empty(); corner = scanner.token())
            {
                // i, i/t, i//n, i/t/n: only the position index matters.
                const std::string_view position = corner.substr(0, corner.find('/'));
                long long index = 0;
                if (!detail::parseInteger(position, index) || index == 0)
                    fail(path, scanner.lineNumber(),
                         "bad vertex reference '" + std::string(corner) + "'");
                const auto count = static_cast<long long>(mesh.vertices.size());
                const long long resolved = index > 0 ? index - 1 : count + index;
                if (resolved < 0 || resolved >= count)
                    fail(path, scanner.lineNumber(),
                         "vertex index " + std::to_string(index) + " out of range (" +
                             std::to_string(count) + " vertices defined so far)");
                polygon.push_back(static_cast<std::uint32_t>(resolved));
            }
            if (polygon.size() < 3)
                fail(path, scanner.lineNumber(),
                     "a face needs at least 3 vertices, got " + std::to_string(polygon.size()));
            for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
            {
                mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
                mesh.triangleMaterial.push_back(currentMaterial);
            }
        }
        else if (key == "mtllib")
        {
            const std::string file(scanner.rest());
            const std::filesystem::path libraryPath = path.parent_path() / file;
            try
            {
                library.merge(readMaterialLibrary(libraryPath));
            }
            catch (const simox::Exception& e)
            {
                result.warnings.push_back(
                    {path.string(), scanner.lineNumber(),
                     "material library not read, using the default material: " +
                         std::string(e.what())});
            }
        }
        else if (key == "usemtl")
        {
            const std::string materialName(scanner.rest());
            if (!usesMaterials && !mesh.triangles.empty())
                mesh.materials.emplace_back(); // the faces before the first usemtl
            usesMaterials = true;
            auto [it, inserted] =
                materialIndex.emplace(materialName, static_cast<std::uint32_t>(mesh.materials.size()));
            if (inserted)
            {
                auto found = library.find(materialName);
                mesh.materials.push_back(found != library.end() ? found->second : Material{});
            }
            currentMaterial = it->second;
        }
        // vt, vn, g, o, s, l, p and others: not needed for triangles.
    }
    if (!usesMaterials)
        mesh.triangleMaterial.clear();
    if (mesh.triangles.empty())
        throw simox::Exception(path.string() + ": OBJ file has no faces");
    finishLoadedMesh(mesh, kUnitScale, options, path.string());
    return result;
}

} // namespace simox::geometry
