// Fuzz harness: Simox object XML (<ManipulationObject>, <Obstacle>) through
// simox::io::loadObjectFromString. An object the reader accepts must write and read again.

#include "fuzz_support.hpp"

#include <simox/io/object_reader.hpp>
#include <simox/io/object_writer.hpp>

namespace
{

simox::io::LoadOptions options()
{
    simox::io::LoadOptions out;
    out.dataPaths = {SIMOX_PROJECT_DATA_DIR, SIMOX_SHARED_DIR "/data/simox"};
    out.warnings = simox::fuzz::quietWarnings();
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::io::LoadOptions loadOptions = options();
    const std::string text = simox::fuzz::asString(data, size);
    // The root the reader is asked for: a manipulation object when the text names one, so that
    // the seeds of both kinds are read as what they are.
    const auto kind = text.find("ManipulationObject") != std::string::npos ? simox::io::ObjectKind::ManipulationObject
                                                                           : simox::io::ObjectKind::Obstacle;
    simox::fuzz::runGuarded("fuzz_object_xml", "<string>", [&] {
        const simox::io::ObjectSpec object =
            simox::io::loadObjectFromString(text, SIMOX_PROJECT_DATA_DIR "/objects", kind, loadOptions);
        const std::string written = simox::io::writeObjectDocument(object);
        try
        {
            simox::io::loadObjectFromString(written, SIMOX_PROJECT_DATA_DIR "/objects", object.kind, loadOptions);
        }
        catch (const simox::Exception& error)
        {
            simox::fuzz::violated("fuzz_object_xml",
                                  std::string("the writer's text of an accepted object is refused: ") +
                                      error.what() + "\n--- written:\n" + written);
        }
    });
    return 0;
}
