#pragma once

#include <simox/core/export.hpp>

#include <string>

namespace simox
{

/// Writes `content` to `path` so that readers see either the old file or the complete new one:
/// the data goes to a temporary file in the same folder, is flushed, and is renamed over `path`.
/// Throws simox::Exception naming the file on failure, leaving no temporary file behind.
SIMOX_CORE_EXPORT void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace simox
