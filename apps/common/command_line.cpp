#include "command_line.hpp"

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

void rejectExtraArguments(const CommonOptions& options, const char* command)
{
    if (!options.rest.empty())
        throw UsageError(std::string(command) + ": unexpected argument '" + options.rest.front() +
                         "' (see simox " + command + " --help)");
}

} // namespace simox::tool
