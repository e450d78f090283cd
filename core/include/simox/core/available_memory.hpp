#pragma once
// The memory this machine has available, for readers and fills that check a size before they
// allocate it.

#include <simox/core/export.hpp>

#include <cstdint>

namespace simox
{

/// MemAvailable of /proc/meminfo (else the free physical pages) in bytes; 0 when unknown.
SIMOX_CORE_EXPORT std::uint64_t availableMemoryBytes();

} // namespace simox
