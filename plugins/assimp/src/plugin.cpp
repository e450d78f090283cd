// The descriptor that makes this library a mesh-loader plugin named "assimp".
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/assimp/assimp_mesh_loader.hpp>

SIMOX_PLUGIN(simox::geometry::MeshLoader, simox::assimp::AssimpMeshLoader, "assimp",
             "COLLADA, PLY, 3DS, glTF, OBJ, STL and more through the Open Asset Import Library");
