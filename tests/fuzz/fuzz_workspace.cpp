// Fuzz harness: the reader of Simox's workspace binary files (simox::workspace::parseWorkspace,
// every layout: 1.0/1.2 raw, 1.3-2.3 one RLE block, 2.4 per-cell RLE, 2.5-2.9 bzip2), with a
// memory limit of 256 MiB so that a header asking for a huge grid is refused, not allocated.
// A map the reader accepts must survive a round trip: written again in the version read
// (serializeWorkspace) and read back, it has the same grid and the same entries.

#include "fuzz_support.hpp"

#include <simox/workspace/workspace_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    constexpr std::uint64_t kMemoryLimit = 256u << 20;
    const std::string bytes = simox::fuzz::asString(data, size);
    const std::string source = "fuzz.bin";
    simox::fuzz::runGuarded("fuzz_workspace", source, [&] {
        simox::workspace::FileVersion version;
        const simox::workspace::WorkspaceMap map = simox::workspace::parseWorkspace(bytes, source, &version, kMemoryLimit);
        (void)map.maxEntry();
        (void)map.filledCells();
        std::string again;
        try
        {
            again = simox::workspace::serializeWorkspace(map, version);
        }
        catch (const simox::Exception& error)
        {
            simox::fuzz::violated("fuzz_workspace", std::string("a map read cannot be written again: ") + error.what());
        }
        try
        {
            const simox::workspace::WorkspaceMap back = simox::workspace::parseWorkspace(again, "again.bin");
            if (!(back.spec() == map.spec()) || !back.sameEntries(map) || back.info().kind != map.info().kind)
                simox::fuzz::violated("fuzz_workspace", "a map written again reads back different");
        }
        catch (const simox::Exception& error)
        {
            simox::fuzz::violated("fuzz_workspace", std::string("a map written again does not read: ") + error.what());
        }
    });
    return 0;
}
