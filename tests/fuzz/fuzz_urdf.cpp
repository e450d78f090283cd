// Fuzz harness: the URDF reader (simox::io::modelReader(ModelFormat::Urdf) over a parsed document).
// Meshes it names resolve from ../shared's data and go through the built-in STL/OBJ loaders.

#include "fuzz_support.hpp"

#include <simox/io/model_reader.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/xml/xml_document.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::io::LoadOptions options = [] {
        simox::io::LoadOptions out;
        out.dataPaths = {SIMOX_PROJECT_DATA_DIR, SIMOX_SHARED_DIR "/data/urdf"};
        out.warnings = simox::fuzz::quietWarnings();
        return out;
    }();
    const std::string text = simox::fuzz::asString(data, size);
    simox::fuzz::runGuarded("fuzz_urdf", "<string>", [&] {
        const simox::xml::Document document = simox::xml::Document::parse(text, "<string>");
        const auto robot = simox::io::modelReader(simox::io::ModelFormat::Urdf).read(document, "", options);
        const simox::model::RobotData state(*robot);
        (void)state;
    });
    return 0;
}
