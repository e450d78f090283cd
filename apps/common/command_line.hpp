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

/// Run by main() before every command (argv[0] = the command's name), so that the configuration
/// is one and behaves the same for every command: the --config FILE given becomes the process's
/// (plugin::ConfigSearch::setProcessConfigFile), so model loading (the facade's mesh loaders,
/// `[mesh-loader] strict`) reads exactly what SIMOX_CONFIG would give it; the files are read
/// now, a malformed one is a simox::Exception `FILE:LINE: ...` (exit 2) whatever the command;
/// and a backend selected by a file that no plugin provides is reported with that FILE:LINE
/// (`simox plugins` and `simox config` check it themselves, after printing what they found).
void prepareToolConfig(int argc, char** argv);

/// Throws a UsageError "COMMAND: unknown option '--bogus'" for the first argument of `rest`
/// that looks like an option ("-x", "--x"; "-" alone is a file name), so that a command taking
/// only file arguments blames the option and not the file after it.
void rejectUnknownOptions(const std::vector<std::string>& rest, const char* command);

/// Throws a UsageError when `options.rest` is not empty.
void rejectExtraArguments(const CommonOptions& options, const char* command);

} // namespace simox::tool
