// Fuzz harness: the built-in STL reader (ASCII and binary). The loader reads a path, so the input
// is written to a scratch file first. A mesh it returns must pass TriMesh validation.

#include "fuzz_support.hpp"

#include <simox/geometry/stl_loader.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::geometry::StlLoader loader;
    const std::filesystem::path file = simox::fuzz::ScratchDir::write("input.stl", simox::fuzz::asString(data, size));
    simox::fuzz::checkMeshLoader("fuzz_stl", loader, file);
    return 0;
}
