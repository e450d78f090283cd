// The descriptor that makes this library a mesh-loader plugin named "coin".
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/coin/coin_mesh_loader.hpp>

SIMOX_PLUGIN(simox::geometry::MeshLoader, simox::coin::CoinMeshLoader, "coin",
             "Open Inventor and VRML meshes (.iv, .wrl) through Coin3D");
