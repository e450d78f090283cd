#pragma once

#include <filesystem>
#include <simox/plugin/config.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace simox::tool
{

/// A mistake in the command line; main() prints `simox: message` and exits with status 2.
/// Errors in files are VirtualRobotExceptions, printed as `FILE:LINE: message`.
class UsageError : public std::runtime_error
{
  public:
    using std::runtime_error::runtime_error;
};

/// The options most commands share.
struct CommonOptions
{
    bool json = false;
    bool help = false;
    std::filesystem::path configFile;
    /// Arguments that are not common options, in order.
    std::vector<std::string> rest;
};

/// Parses --json, --config FILE (or --config=FILE) and --help/-h from argv[1..].
CommonOptions parseCommonOptions(int argc, char** argv);

/// The configuration as the command line, the environment and the config files give it.
plugin::Config loadToolConfig(const CommonOptions& options);

/// Throws a UsageError when `options.rest` is not empty.
void rejectExtraArguments(const CommonOptions& options, const char* command);

} // namespace simox::tool
