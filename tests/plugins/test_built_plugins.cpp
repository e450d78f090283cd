// Every plugin of plugins/ that this build includes (plugins/CMakeLists.txt records them) is found
// and loaded by the registry the tests use: a built plugin that does not load is a failure, not a
// reason for other tests to skip (tests/support/skip_policy.hpp).

#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <gtest/gtest.h>
#include <skip_policy.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace
{

std::vector<std::pair<std::string, std::string>> builtPlugins()
{
    std::vector<std::pair<std::string, std::string>> out;
    const std::string list = SIMOX_BUILT_PLUGINS;
    std::size_t start = 0;
    while (start < list.size())
    {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string entry = list.substr(start, end - start);
        const std::size_t slash = entry.find('/');
        if (slash != std::string::npos)
            out.emplace_back(entry.substr(0, slash), entry.substr(slash + 1));
        start = end + 1;
    }
    return out;
}

} // namespace

TEST(BuiltPlugins, EveryPluginOfThisBuildLoads)
{
    const simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(simox::plugin::Config());
    const auto built = builtPlugins();
    for (const auto& [kind, name] : built)
    {
        EXPECT_TRUE(simox::test::pluginBuilt(kind, name));
        EXPECT_TRUE(registry.contains(kind, name))
            << kind << " plugin '" << name << "' is part of this build but does not load"
            << registry.refusalsFor(kind, name);
    }
    if (built.empty())
        SIMOX_SKIP_OR_FAIL("this build includes no plugin (every plugin's dependency is missing)");
}

TEST(BuiltPlugins, TheListsAgree)
{
    EXPECT_FALSE(simox::test::pluginBuilt("collision", "pqp")) << "pqp is built in, not a plugin";
    EXPECT_FALSE(simox::test::pluginBuilt("collision", "fc")) << "names match whole";
    if (simox::test::everyPluginBuilt())
        EXPECT_FALSE(builtPlugins().empty());
    else
        std::cout << "plugin folders not built here: " << SIMOX_PLUGINS_NOT_BUILT << "\n";
}
