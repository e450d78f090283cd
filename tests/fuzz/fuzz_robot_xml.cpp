// Fuzz harness: Simox robot XML (simox::io::loadRobotModelFromString). A robot the reader
// accepts must be writable, and what the writer writes must read again.

#include "fuzz_support.hpp"

#include <simox/io/robot_reader.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/model/robot_data.hpp>

namespace
{

simox::io::LoadOptions options()
{
    simox::io::LoadOptions out;
    // The files a robot names (child robots, meshes) resolve from the project's data and the
    // shared data set; the built-in STL/OBJ loaders read the meshes.
    out.dataPaths = {SIMOX_PROJECT_DATA_DIR, SIMOX_PROJECT_DATA_DIR "/robots/demo_arm",
                     SIMOX_SHARED_DIR "/data/simox"};
    out.warnings = simox::fuzz::quietWarnings();
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const simox::io::LoadOptions loadOptions = options();
    const std::string text = simox::fuzz::asString(data, size);
    simox::fuzz::runGuarded("fuzz_robot_xml", "<string>", [&] {
        const auto robot = simox::io::loadRobotModelFromString(text, SIMOX_PROJECT_DATA_DIR, loadOptions);
        const simox::model::RobotData state(*robot);
        const std::string written = simox::io::writeRobot(*robot, state);
        try
        {
            simox::io::loadRobotModelFromString(written, SIMOX_PROJECT_DATA_DIR, loadOptions);
        }
        catch (const simox::Exception& error)
        {
            simox::fuzz::violated("fuzz_robot_xml",
                                  std::string("the writer's text of an accepted robot is refused: ") +
                                      error.what() + "\n--- written:\n" + written);
        }
    });
    return 0;
}
