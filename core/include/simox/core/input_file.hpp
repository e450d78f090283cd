#pragma once
// Why a path given as an input file cannot be read as one, said the same way by every reader.

#include <filesystem>
#include <simox/core/export.hpp>
#include <string>

namespace simox
{

/// "" when `path` is a regular file (symbolic links followed); otherwise what it is instead:
/// "no such file", "is a folder, not a file", "is a FIFO (named pipe), not a regular file", "is
/// a device, not a regular file" (/dev/zero, which a reader would read for ever), ...
SIMOX_CORE_EXPORT std::string whyNotARegularFile(const std::filesystem::path& path);

} // namespace simox
