// Fuzz harness: the built-in Wavefront OBJ reader. The input is written to a scratch file (its
// folder also holds the material library seed.mtl, so `mtllib` lines find a file). A mesh it
// returns must pass TriMesh validation.

#include "fuzz_support.hpp"

#include <simox/geometry/obj_loader.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::geometry::ObjLoader loader;
    static const bool materials = [] {
        simox::fuzz::ScratchDir::write("seed.mtl", "newmtl red\nKd 1 0 0\nKa 0.1 0 0\nKs 1 1 1\nNs 100\nd 0.5\n"
                                                   "newmtl green\nKd 0 1 0\nTr 0.25\n");
        return true;
    }();
    (void)materials;
    const std::filesystem::path file = simox::fuzz::ScratchDir::write("input.obj", simox::fuzz::asString(data, size));
    simox::fuzz::checkMeshLoader("fuzz_obj", loader, file);
    return 0;
}
