#include "command_line.hpp"

#include <simox/plugin/plugin_discovery.hpp>

namespace simox::tool
{

CommonOptions parseCommonOptions(int argc, char** argv)
{
    CommonOptions options;
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        if (argument == "--json")
            options.json = true;
        else if (argument == "--help" || argument == "-h")
            options.help = true;
        else if (argument == "--config")
        {
            if (i + 1 >= argc)
                throw UsageError("--config needs a file name");
            options.configFile = argv[++i];
        }
        else if (argument.rfind("--config=", 0) == 0)
            options.configFile = argument.substr(9);
        else
            options.rest.push_back(argument);
    }
    return options;
}

plugin::Config loadToolConfig(const CommonOptions& options)
{
    return plugin::loadConfig(plugin::ConfigSearch::fromEnvironment(options.configFile));
}

void prepareToolConfig(int argc, char** argv)
{
    const CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
        return;
    std::error_code error;
    const std::filesystem::path file =
        options.configFile.empty() ? options.configFile : std::filesystem::absolute(options.configFile, error);
    plugin::ConfigSearch::setProcessConfigFile(error ? options.configFile : file);
    const plugin::Config config = loadToolConfig(options);
    const std::string command = argc > 0 ? argv[0] : "";
    if (command == "plugins" || command == "config" || config.files().empty())
        return;
    config.validate(plugin::discoverPlugins(config));
}

void rejectUnknownOptions(const std::vector<std::string>& rest, const char* command)
{
    for (const std::string& argument : rest)
        if (argument.size() > 1 && argument[0] == '-')
            throw UsageError(std::string(command) + ": unknown option '" + argument + "' (see simox " +
                             command + " --help)");
}

void rejectExtraArguments(const CommonOptions& options, const char* command)
{
    if (!options.rest.empty())
        throw UsageError(std::string(command) + ": unexpected argument '" + options.rest.front() +
                         "' (see simox " + command + " --help)");
}

} // namespace simox::tool
