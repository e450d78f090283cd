// Fuzz harness: Simox scene XML (simox::io::loadSceneFromString). Robots are read for their
// structure only (no meshes), so that one input takes milliseconds; objects and their meshes are
// read in full by the built-in loaders.

#include "fuzz_support.hpp"

#include <simox/io/scene_reader.hpp>

namespace
{

simox::io::LoadOptions options()
{
    simox::io::LoadOptions out;
    out.dataPaths = {SIMOX_PROJECT_DATA_DIR, SIMOX_PROJECT_DATA_DIR "/scenes", SIMOX_SHARED_DIR "/data/simox"};
    out.robotDescription = simox::io::RobotDescription::Structure;
    out.warnings = simox::fuzz::quietWarnings();
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::io::LoadOptions loadOptions = options();
    const std::string text = simox::fuzz::asString(data, size);
    simox::fuzz::runGuarded("fuzz_scene_xml", "<string>", [&] {
        simox::io::loadSceneFromString(text, SIMOX_PROJECT_DATA_DIR "/scenes", loadOptions);
    });
    return 0;
}
