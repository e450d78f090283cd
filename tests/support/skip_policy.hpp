#pragma once
// When a test may skip (docs/testing.md, "Skips"). A skip says what is missing: ../shared, a
// plugin the build does not include, or something of the machine (an offscreen GL context). A
// green run that skipped much has tested less than it seems, so:
//  - a plugin that this build includes and that does not load is a failure, everywhere;
//  - under CI (the environment variable CI set and not "0"/"false"), with ../shared present and
//    every plugin of plugins/ built, a skip for missing shared data or a missing plugin is a
//    failure (SIMOX_SKIP_OR_FAIL). Without ../shared, or with a plugin not built (its dependency
//    missing), those skips stay skips: the test cannot run there.
//  - skips for the machine (no offscreen GL, no Xvfb) stay skips, also under CI.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace simox::test
{

/// The environment variable CI is set to anything but "", "0" or "false".
inline bool underCi()
{
    const char* ci = std::getenv("CI");
    return ci != nullptr && *ci != '\0' && std::strcmp(ci, "0") != 0 && std::strcmp(ci, "false") != 0;
}

/// ../shared is there (its data folder exists).
inline bool sharedDataPresent() { return std::filesystem::is_directory(std::filesystem::path(SIMOX_SHARED_DIR) / "data"); }

/// Every plugin folder of plugins/ built its plugins (plugins/CMakeLists.txt).
inline bool everyPluginBuilt() { return std::string(SIMOX_PLUGINS_NOT_BUILT).empty(); }

/// The build includes the plugin NAME of KIND (plugins/CMakeLists.txt, SIMOX_BUILT_PLUGINS).
inline bool pluginBuilt(const std::string& kind, const std::string& name)
{
    const std::string list = std::string(",") + SIMOX_BUILT_PLUGINS + ",";
    return list.find("," + kind + "/" + name + ",") != std::string::npos;
}

/// Under CI, with ../shared present and every plugin built, nothing may be missing.
inline bool skipsMustFail() { return underCi() && sharedDataPresent() && everyPluginBuilt(); }

/// Why a skip was turned into a failure, for the message.
inline std::string strictReason()
{
    return "(CI is set, ../shared is present and every plugin is built, so this test may not skip; "
           "tests/support/skip_policy.hpp)";
}

} // namespace simox::test

/// GTEST_SKIP() << message, or FAIL() when skipsMustFail(). Returns from the calling function.
#define SIMOX_SKIP_OR_FAIL(message)                                                                \
    do                                                                                             \
    {                                                                                              \
        if (::simox::test::skipsMustFail())                                                        \
            GTEST_FAIL() << message << " " << ::simox::test::strictReason();                       \
        GTEST_SKIP() << message;                                                                   \
    } while (false)

/// Requires plugin NAME of KIND in `registry` (a simox::plugin::PluginRegistry): when it is not
/// there, fails if the build includes it (it was built and does not load: the registry's reason
/// is given), else skips (or fails under SIMOX_SKIP_OR_FAIL's rule). `why` says what needs it.
#define SIMOX_REQUIRE_PLUGIN(registry, kind, name, why)                                            \
    do                                                                                             \
    {                                                                                              \
        if (!(registry).contains(kind, name))                                                      \
        {                                                                                          \
            if (::simox::test::pluginBuilt(kind, name))                                            \
                GTEST_FAIL() << "the " << (kind) << " plugin '" << (name)                          \
                             << "' is part of this build but does not load"                        \
                             << (registry).refusalsFor(kind, name);                                \
            SIMOX_SKIP_OR_FAIL("the " << (kind) << " plugin '" << (name)                           \
                                      << "' is not built (" << why << ")");                        \
        }                                                                                          \
    } while (false)

namespace simox::test
{

/// The plugins of `kind` that this build includes and `registry` (a PluginRegistry) does not
/// have, each with the registry's reasons; "" when every one loaded.
template <typename Registry>
std::string builtPluginsMissing(const Registry& registry, const std::string& kind)
{
    std::string out;
    const std::string list = SIMOX_BUILT_PLUGINS;
    std::size_t start = 0;
    while (start < list.size())
    {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string entry = list.substr(start, end - start);
        start = end + 1;
        const std::size_t slash = entry.find('/');
        if (slash == std::string::npos || entry.substr(0, slash) != kind)
            continue;
        const std::string name = entry.substr(slash + 1);
        if (!registry.contains(kind, name))
            out += (out.empty() ? "" : ", ") + name + registry.refusalsFor(kind, name);
    }
    return out;
}

} // namespace simox::test
