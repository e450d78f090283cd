#include <simox/geometry/mesh_post_processing.hpp>
#include <simox/geometry/obj_loader.hpp>
#include <simox/geometry/stl_loader.hpp>
#include <simox/plugins/assimp/assimp_mesh_loader.hpp>

#include <simox/core/exception.hpp>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>

namespace simox::assimp
{
namespace
{

bool contains(const std::string& head, const char* needle)
{
    return head.find(needle) != std::string::npos;
}

std::uint32_t littleEndian32(const std::string& bytes, std::size_t offset)
{
    std::uint32_t value = 0;
    for (int i = 3; i >= 0; --i)
        value = (value << 8) | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(i)]);
    return value;
}

geometry::Color color(const aiMaterial* material, const char* key, unsigned type, unsigned index,
                      geometry::Color fallback)
{
    aiColor4D c;
    if (material->Get(key, type, index, c) == AI_SUCCESS)
        return {c.r, c.g, c.b, c.a};
    return fallback;
}

geometry::Material toMaterial(const aiMaterial* material)
{
    geometry::Material m;
    m.diffuse = color(material, AI_MATKEY_COLOR_DIFFUSE, m.diffuse);
    m.ambient = color(material, AI_MATKEY_COLOR_AMBIENT, m.ambient);
    m.specular = color(material, AI_MATKEY_COLOR_SPECULAR, m.specular);
    float value = 0.0f;
    if (material->Get(AI_MATKEY_OPACITY, value) == AI_SUCCESS)
        m.transparency = 1.0f - value;
    if (material->Get(AI_MATKEY_SHININESS, value) == AI_SUCCESS)
        m.shininess = std::min(1.0f, value / 128.0f);
    return m;
}

/// Appends the node's meshes in root coordinates, then its children.
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             geometry::TriMesh& out, const std::filesystem::path& path)
{
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m)
    {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        const auto first = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        {
            const aiVector3D p = transform * mesh->mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3)
                continue; // points and lines left over
            geometry::TriMesh::Triangle t{};
            for (unsigned k = 0; k < 3; ++k)
            {
                if (face.mIndices[k] >= mesh->mNumVertices)
                    throw simox::Exception(
                        path.string() + ": mesh \"" + mesh->mName.C_Str() + "\" face " +
                        std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[k]) +
                        ", expected less than " + std::to_string(mesh->mNumVertices));
                t[k] = first + face.mIndices[k];
            }
            out.triangles.push_back(t);
            out.triangleMaterial.push_back(mesh->mMaterialIndex);
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        collect(scene, node->mChildren[c], transform, out, path);
}

} // namespace

std::vector<std::string> AssimpMeshLoader::formats() const
{
    return {"COLLADA (.dae)", "PLY", "3DS", "glTF 2 / GLB", "Wavefront OBJ", "STL", "OFF",
            "FBX", "DirectX (.x)", "AC3D", "ASE", "Blender"};
}

std::string AssimpMeshLoader::detectFormat(const geometry::MeshFileHeader& header)
{
    const std::string& head = header.head;
    if (header.startsWith("#Inventor") || header.startsWith("#VRML"))
        return ""; // Coin's
    if (geometry::StlLoader::isBinaryStl(header) || header.startsWith("solid"))
        return "stl";
    if (header.startsWith("ply"))
        return "ply";
    if ((header.startsWith("<?xml") || header.startsWith("<COLLADA")) && contains(head, "<COLLADA"))
        return "dae";
    if (head.compare(0, 4, "glTF") == 0)
        return "glb";
    if (header.startsWith("{") && contains(head, "\"asset\""))
        return "gltf";
    if (head.size() >= 6 && static_cast<unsigned char>(head[0]) == 0x4D &&
        static_cast<unsigned char>(head[1]) == 0x4D && littleEndian32(head, 2) == header.fileSize)
        return "3ds"; // main chunk 0x4D4D spanning the whole file
    if (header.startsWith("OFF") || header.startsWith("COFF") || header.startsWith("NOFF"))
        return "off";
    if (head.compare(0, 18, "Kaydara FBX Binary") == 0 || header.startsWith("; FBX"))
        return "fbx";
    if (head.compare(0, 4, "xof ") == 0)
        return "x";
    if (header.startsWith("AC3D"))
        return "ac";
    if (header.startsWith("*3DSMAX_ASCIIEXPORT"))
        return "ase";
    if (head.compare(0, 7, "BLENDER") == 0)
        return "blend";
    if (geometry::ObjLoader().canRead(header))
        return "obj";
    return "";
}

bool AssimpMeshLoader::doCanRead(const geometry::MeshFileHeader& header) const
{
    return !detectFormat(header).empty();
}

geometry::MeshLoadResult AssimpMeshLoader::doLoad(const std::filesystem::path& path,
                                                const geometry::MeshLoadOptions& options) const
{
    const geometry::MeshFileHeader header = geometry::MeshFileHeader::read(path);
    if (header.fileSize == 0)
        throw simox::Exception(path.string() + ": mesh file is empty");
    const std::string format = detectFormat(header);
    if (format.empty())
        throw simox::Exception(path.string() +
                                                  ": not a format the assimp loader recognises");
    if (format == "stl" && !geometry::StlLoader::isBinaryStl(header) &&
        !header.startsWith("solid"))
        throw simox::Exception(path.string() + ": binary STL size mismatch");

    Assimp::Importer importer; // one per call: importers are not thread-safe, calls are
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType |
                           aiProcess_ValidateDataStructure;
    const aiScene* scene = nullptr;
    if (header.lowerExtension() == "." + format)
        scene = importer.ReadFile(path.string(), flags);
    else
    {
        // The extension disagrees with the content: hand assimp the bytes and the real format.
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, format.c_str());
    }
    if (scene == nullptr || scene->mRootNode == nullptr)
        throw simox::Exception(path.string() + ": assimp could not read the " +
                                                  format + " file: " + importer.GetErrorString());

    geometry::MeshLoadResult result;
    result.loader = name();
    result.format = format == "dae" ? "collada" : format;
    result.unitScale = kUnitScale;
    for (unsigned m = 0; m < scene->mNumMaterials; ++m)
        result.mesh.materials.push_back(toMaterial(scene->mMaterials[m]));
    collect(scene, scene->mRootNode, aiMatrix4x4(), result.mesh, path);
    if (result.mesh.materials.empty())
        result.mesh.triangleMaterial.clear();
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        result.warnings.push_back({path.string(), 0, "assimp marked the scene incomplete"});

    geometry::finishLoadedMesh(result.mesh, kUnitScale, options, path.string());
    return result;
}

} // namespace simox::assimp
