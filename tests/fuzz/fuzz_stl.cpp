// Fuzz harness: the built-in STL reader (ASCII and binary). The loader reads a path, so the input
// is written to a scratch file first. A mesh it returns must pass TriMesh validation.

#include "fuzz_support.hpp"

#include <simox/geometry/stl_loader.hpp>
#include <simox/geometry/mesh_operations.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::geometry::StlLoader loader;
    const std::filesystem::path file = simox::fuzz::ScratchDir::write("input.stl", simox::fuzz::asString(data, size));
    simox::fuzz::runGuarded("fuzz_stl", file.string(), [&] {
        const simox::geometry::MeshFileHeader header = simox::geometry::MeshFileHeader::read(file);
        loader.canRead(header);
        const simox::geometry::MeshLoadResult result = loader.load(file);
        try
        {
            simox::geometry::validate(result.mesh, file.string());
        }
        catch (const simox::Exception& error)
        {
            simox::fuzz::violated("fuzz_stl", std::string("the loaded mesh fails validation: ") + error.what());
        }
    });
    return 0;
}
