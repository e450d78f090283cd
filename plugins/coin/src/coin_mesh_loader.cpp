#include <simox/geometry/mesh_post_processing.hpp>
#include <simox/plugins/coin/coin_mesh_loader.hpp>
#include <simox/plugins/coin/coin_runtime.hpp>

#include <simox/core/exception.hpp>

#include <Inventor/SbLinear.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/misc/SoChildList.h>
#include <Inventor/nodes/SoFile.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <array>
#include <map>

namespace simox::coin
{
namespace
{

/// Collects Coin's error messages during one read instead of printing them.
class ErrorCapture
{
public:
    ErrorCapture()
    {
        oldReadHandler_ = SoReadError::getHandlerCallback();
        oldReadData_ = SoReadError::getHandlerData();
        oldDebugHandler_ = SoDebugError::getHandlerCallback();
        oldDebugData_ = SoDebugError::getHandlerData();
        SoReadError::setHandlerCallback(&ErrorCapture::onRead, this);
        SoDebugError::setHandlerCallback(&ErrorCapture::onDebug, this);
    }
    ~ErrorCapture()
    {
        SoReadError::setHandlerCallback(oldReadHandler_, oldReadData_);
        SoDebugError::setHandlerCallback(oldDebugHandler_, oldDebugData_);
    }
    ErrorCapture(const ErrorCapture&) = delete;
    ErrorCapture& operator=(const ErrorCapture&) = delete;

    std::vector<std::string> readErrors;
    std::vector<std::string> debugMessages;

private:
    static void onRead(const SoError* error, void* data)
    {
        static_cast<ErrorCapture*>(data)->readErrors.emplace_back(error->getDebugString().getString());
    }
    static void onDebug(const SoError* error, void* data)
    {
        static_cast<ErrorCapture*>(data)->debugMessages.emplace_back(
            error->getDebugString().getString());
    }

    SoErrorCB* oldReadHandler_ = nullptr;
    void* oldReadData_ = nullptr;
    SoErrorCB* oldDebugHandler_ = nullptr;
    void* oldDebugData_ = nullptr;
};

std::string joined(const std::vector<std::string>& messages)
{
    std::string out;
    for (const std::string& m : messages)
    {
        std::string line;
        for (char c : m) // Coin's messages span lines; keep each on one
            line += (c == '\n' || c == '\t') ? ' ' : c;
        while (!line.empty() && (line.back() == '\n' || line.back() == ' '))
            line.pop_back();
        out += (out.empty() ? "" : "; ") + line;
    }
    return out;
}

/// Gathers the triangles SoCallbackAction hands out, in world (file root) coordinates.
struct TriangleCollector
{
    geometry::TriMesh mesh;
    std::map<std::array<float, 14>, std::uint32_t> materialIndex;

    std::uint32_t material(SoCallbackAction* action, int index)
    {
        SbColor ambient, diffuse, specular, emission;
        float shininess = 0.0f, transparency = 0.0f;
        action->getMaterial(ambient, diffuse, specular, emission, shininess, transparency, index);
        const std::array<float, 14> key{ambient[0],  ambient[1],  ambient[2],  diffuse[0],
                                        diffuse[1],  diffuse[2],  specular[0], specular[1],
                                        specular[2], emission[0], emission[1], emission[2],
                                        shininess,   transparency};
        auto [it, inserted] =
            materialIndex.emplace(key, static_cast<std::uint32_t>(mesh.materials.size()));
        if (inserted)
        {
            geometry::Material m;
            m.ambient = {ambient[0], ambient[1], ambient[2], 1.0f};
            m.diffuse = {diffuse[0], diffuse[1], diffuse[2], 1.0f - transparency};
            m.specular = {specular[0], specular[1], specular[2], 1.0f};
            m.shininess = shininess;
            m.transparency = transparency;
            mesh.materials.push_back(m);
        }
        return it->second;
    }

    static void onTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1,
                           const SoPrimitiveVertex* v2, const SoPrimitiveVertex* v3)
    {
        auto* self = static_cast<TriangleCollector*>(data);
        // Includes every Transform, Units node and scale above the shape.
        const SbMatrix& model = action->getModelMatrix();
        const auto first = static_cast<std::uint32_t>(self->mesh.vertices.size());
        for (const SoPrimitiveVertex* v : {v1, v2, v3})
        {
            SbVec3f p;
            model.multVecMatrix(v->getPoint(), p);
            self->mesh.vertices.emplace_back(p[0], p[1], p[2]);
        }
        self->mesh.triangles.push_back({first, first + 1, first + 2});
        // With per-vertex materials the triangle takes its first corner's.
        self->mesh.triangleMaterial.push_back(self->material(action, v1->getMaterialIndex()));
    }
};

/// Every File node must have found its file: Coin only reports a missing include, it still
/// returns the rest of the scene.
void checkIncludes(SoNode* root, const std::filesystem::path& path,
                   const std::vector<std::string>& readErrors)
{
    SoSearchAction search;
    search.setType(SoFile::getClassTypeId());
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(TRUE);
    search.apply(root);
    const SoPathList& found = search.getPaths();
    for (int i = 0; i < found.getLength(); ++i)
    {
        auto* file = static_cast<SoFile*>(found[i]->getTail());
        const std::string name = file->name.getValue().getString();
        if (file->getChildren() != nullptr && file->getChildren()->getLength() > 0)
            continue;
        const std::filesystem::path resolved = path.parent_path() / name;
        if (name.empty() || !std::filesystem::exists(resolved))
            throw simox::Exception(
                path.string() + ": included file \"" + name + "\" not found (looked for " +
                resolved.string() + ")" +
                (readErrors.empty() ? std::string() : "; Coin: " + joined(readErrors)));
    }
}

} // namespace

CoinMeshLoader::CoinMeshLoader()
{
    initializeCoin();
}

std::vector<std::string> CoinMeshLoader::formats() const
{
    return {"Open Inventor 1.0", "Open Inventor 2.x", "VRML 1.0", "VRML 2.0 (VRML97)"};
}

bool CoinMeshLoader::doCanRead(const geometry::MeshFileHeader& header) const
{
    return header.startsWith("#Inventor V1.0") || header.startsWith("#Inventor V2.") ||
           header.startsWith("#VRML V1.0") || header.startsWith("#VRML V2.0");
}

geometry::MeshLoadResult CoinMeshLoader::doLoad(const std::filesystem::path& path,
                                              const geometry::MeshLoadOptions& options) const
{
    const geometry::MeshFileHeader header = geometry::MeshFileHeader::read(path);
    if (header.fileSize == 0)
        throw simox::Exception(path.string() + ": Inventor/VRML file is empty");
    if (!canRead(header))
        throw simox::Exception(
            path.string() + ": not an Open Inventor or VRML file (no #Inventor or #VRML header)");

    geometry::MeshLoadResult result;
    result.loader = name();
    result.format = header.startsWith("#VRML V2.0")   ? "vrml2"
                    : header.startsWith("#VRML V1.0") ? "vrml1"
                                                      : "inventor";
    result.unitScale = kUnitScale;
    {
        std::lock_guard<std::mutex> lock(coinMutex());
        ErrorCapture errors;
        SoInput input;
        const std::string directory = path.parent_path().string();
        // File includes are searched relative to the including file first.
        input.addDirectoryFirst(directory.empty() ? "." : directory.c_str());
        if (!input.openFile(path.string().c_str(), TRUE))
        {
            SoInput::removeDirectory(directory.empty() ? "." : directory.c_str());
            throw simox::Exception(path.string() + ": Coin cannot open the file" +
                                                      (errors.readErrors.empty()
                                                           ? std::string()
                                                           : ": " + joined(errors.readErrors)));
        }
        SoSeparator* root = SoDB::readAll(&input);
        input.closeFile();
        SoInput::removeDirectory(directory.empty() ? "." : directory.c_str());
        if (root == nullptr)
            throw simox::Exception(
                path.string() + ": Coin could not parse the file" +
                (errors.readErrors.empty() ? std::string() : ": " + joined(errors.readErrors)));
        root->ref();
        try
        {
            checkIncludes(root, path, errors.readErrors);
            TriangleCollector collector;
            SoCallbackAction action;
            action.addTriangleCallback(SoShape::getClassTypeId(), &TriangleCollector::onTriangle,
                                       &collector);
            action.apply(root);
            result.mesh = std::move(collector.mesh);
        }
        catch (...)
        {
            root->unref();
            throw;
        }
        root->unref();
        for (const std::string& message : errors.readErrors)
            result.warnings.push_back({path.string(), 0, "Coin: " + message});
        for (const std::string& message : errors.debugMessages)
            result.warnings.push_back({path.string(), 0, "Coin: " + message});
    }
    geometry::finishLoadedMesh(result.mesh, kUnitScale, options, path.string());
    return result;
}

} // namespace simox::coin
