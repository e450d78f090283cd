#pragma once

#include <simox/core/export.hpp>

#include <functional>
#include <string>
#include <vector>

namespace simox
{

/// Non-fatal findings of a load or a computation (a missing mesh, an ignored tag).
///
/// Passed explicitly to whatever may warn: no global logger. The default sink prints to stderr
/// as `FILE:LINE: warning: message`; a caller may collect instead.
struct SIMOX_CORE_EXPORT Warning
{
    std::string file;
    int line = 0;
    std::string message;

    std::string toString() const;
};

using WarningSink = std::function<void(const Warning&)>;

/// A sink that prints each warning to stderr.
SIMOX_CORE_EXPORT WarningSink stderrWarningSink();

/// A sink that appends each warning to `out` (which must outlive the sink).
SIMOX_CORE_EXPORT WarningSink collectingWarningSink(std::vector<Warning>& out);

} // namespace simox
