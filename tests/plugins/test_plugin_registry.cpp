#include "greeter.hpp"

#include <simox/core/exception.hpp>
#include <algorithm>
#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <gtest/gtest.h>
#include <simox/plugin/config.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/plugin/library_pinning.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <stdexcept>

using simox::plugin::PluginInfo;
using simox::plugin::PluginRegistry;
using simox::plugin::PluginStatus;
using simox::test::Greeter;

namespace
{

const std::filesystem::path kFixtures = SIMOX_TEST_PLUGIN_DIR;

std::string fixture(const std::string& file)
{
    return std::filesystem::weakly_canonical(kFixtures / file).string();
}

PluginInfo recordFor(const std::vector<PluginInfo>& plugins, const std::string& file)
{
    auto found = std::find_if(plugins.begin(), plugins.end(),
                              [&](const PluginInfo& info) { return info.file == file; });
    if (found == plugins.end())
        throw std::runtime_error("no record for " + file);
    return *found;
}

/// Whether the dynamic loader still has `file` mapped (RTLD_NOLOAD never loads it).
bool isLoaded(const std::string& file)
{
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (handle == nullptr)
        return false;
    dlclose(handle); // NOLOAD still counted a reference
    return true;
}

class BuiltinGreeter final : public Greeter
{
  public:
    std::string greet(const std::string& who) const override { return "built-in hi, " + who; }
};

constexpr simox::plugin::PluginDescriptor kBuiltinGreeter =
    simox::plugin::makeDescriptor<Greeter, BuiltinGreeter>("builtin-hi", "linked into the test");
constexpr simox::plugin::PluginDescriptor kBuiltinHello =
    simox::plugin::makeDescriptor<Greeter, BuiltinGreeter>("hello", "takes the name first");

} // namespace

class PluginRegistryWithFixtures : public ::testing::Test
{
  protected:
    void SetUp() override { registry.loadDirectory(kFixtures); }
    PluginRegistry registry;
};

TEST_F(PluginRegistryWithFixtures, LoadsTheGoodPluginAndKeepsItUsableDespiteTheBrokenOnes)
{
    const PluginInfo hello = recordFor(registry.plugins(), fixture("greeter_hello.so"));
    EXPECT_EQ(hello.status, PluginStatus::Loaded);
    EXPECT_EQ(hello.name, "hello");
    EXPECT_EQ(hello.kind, "test-greeter");
    EXPECT_EQ(hello.description, "Greets (the plugin that works)");
    EXPECT_EQ(hello.coreVersion, SIMOX_VERSION_STRING);
    EXPECT_EQ(registry.create<Greeter>("hello")->greet("Ada"),
              "hello from the plugin library, Ada");
}

TEST_F(PluginRegistryWithFixtures, RefusesAWrongPluginAbi)
{
    const PluginInfo info = recordFor(registry.plugins(), fixture("wrong_abi.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    // The fixture's descriptor carries this Simox's ABI version + 1000.
    const std::string expected = "ABI mismatch: the plugin has plugin ABI version " +
                                 std::to_string(simox::plugin::kPluginAbiVersion + 1000) +
                                 ", this Simox expects " +
                                 std::to_string(simox::plugin::kPluginAbiVersion);
    EXPECT_NE(info.reason.find(expected), std::string::npos)
        << info.reason;
    EXPECT_TRUE(info.name.empty()) << "nothing past abiVersion may be trusted";
}

TEST_F(PluginRegistryWithFixtures, RefusesAnotherCoreMajorVersion)
{
    const PluginInfo info = recordFor(registry.plugins(), fixture("wrong_core_major.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    EXPECT_NE(info.reason.find("built against Simox core 4.0.0"), std::string::npos) << info.reason;
    EXPECT_FALSE(registry.contains("test-greeter", "next-major"));
}

TEST_F(PluginRegistryWithFixtures, RefusesALibraryWithoutDescriptor)
{
    const PluginInfo info = recordFor(registry.plugins(), fixture("no_descriptor.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    EXPECT_NE(info.reason.find("missing descriptor"), std::string::npos) << info.reason;
    EXPECT_NE(info.reason.find("simox_plugin_descriptor"), std::string::npos) << info.reason;
}

TEST_F(PluginRegistryWithFixtures, RefusesATextFileNamedSo)
{
    const PluginInfo info = recordFor(registry.plugins(), fixture("not_a_library.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    EXPECT_NE(info.reason.find("not a loadable library"), std::string::npos) << info.reason;
}

TEST_F(PluginRegistryWithFixtures, RefusesALibraryTheLoaderRejectsWithTheLoadersMessage)
{
    const PluginInfo info = recordFor(registry.plugins(), fixture("undefined_symbol.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    EXPECT_NE(info.reason.find("not a loadable library"), std::string::npos) << info.reason;
    EXPECT_NE(info.reason.find("simox_test_symbol_nobody_defines"), std::string::npos)
        << info.reason;
}

TEST_F(PluginRegistryWithFixtures, RefusesTheSecondPluginOfATakenNameAndKeepsTheFirst)
{
    const PluginInfo second = recordFor(registry.plugins(), fixture("greeter_hello_again.so"));
    EXPECT_EQ(second.status, PluginStatus::Refused);
    EXPECT_NE(second.reason.find("duplicate name"), std::string::npos) << second.reason;
    EXPECT_NE(second.reason.find(fixture("greeter_hello.so")), std::string::npos) << second.reason;
    EXPECT_EQ(registry.names("test-greeter"),
              (std::vector<std::string>{"hello", "unlicensed", "odd"}));
    EXPECT_EQ(registry.create<Greeter>("hello")->greet("x"), "hello from the plugin library, x");
}

TEST_F(PluginRegistryWithFixtures, ConvertsAThrowingFactoryIntoARefusalNamingFileAndReason)
{
    try
    {
        registry.create<Greeter>("unlicensed");
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find(fixture("throwing_factory.so")), std::string::npos) << message;
        EXPECT_NE(message.find("factory failed: licence server unreachable"), std::string::npos)
            << message;
    }
    const PluginInfo info = recordFor(registry.plugins(), fixture("throwing_factory.so"));
    EXPECT_EQ(info.status, PluginStatus::Refused);
    EXPECT_EQ(info.reason, "factory failed: licence server unreachable");
    EXPECT_FALSE(registry.contains("test-greeter", "unlicensed"));
    EXPECT_NO_THROW(registry.create<Greeter>("hello"));
}

TEST_F(PluginRegistryWithFixtures, ConvertsANonStandardExceptionFromAFactory)
{
    EXPECT_THROW(registry.create<Greeter>("odd"), simox::Exception);
    const PluginInfo info = recordFor(registry.plugins(), fixture("throwing_non_std.so"));
    EXPECT_EQ(info.reason, "factory failed: unknown exception (not derived from std::exception)");
}

TEST_F(PluginRegistryWithFixtures, NamesTheAvailablePluginsWhenAskedForAnUnknownOne)
{
    try
    {
        registry.create<Greeter>("salut");
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(),
                     "no test-greeter plugin named 'salut'; available: hello, unlicensed, odd");
    }
}

TEST_F(PluginRegistryWithFixtures, LoadsEachFileOnce)
{
    const std::size_t before = registry.plugins().size();
    registry.loadLibrary(kFixtures / "." / "greeter_hello.so");
    registry.loadDirectory(kFixtures);
    EXPECT_EQ(registry.plugins().size(), before);
    EXPECT_EQ(before, 9u); // 8 libraries and the text file
}

TEST(PluginLifetime, ObjectKeepsItsLibraryLoadedAfterTheRegistryIsGone)
{
    const std::string file = fixture("greeter_hello.so");
    ASSERT_FALSE(isLoaded(file));
    std::shared_ptr<Greeter> greeter;
    {
        PluginRegistry registry;
        ASSERT_TRUE(registry.loadLibrary(file).loaded());
        greeter = registry.create<Greeter>("hello");
    }
    ASSERT_TRUE(isLoaded(file));
    // Calls code and reads data of the library; under ASan an unloaded library would fault here.
    EXPECT_EQ(greeter->greet("after"), "hello from the plugin library, after");
    greeter.reset();
    EXPECT_FALSE(isLoaded(file)) << "the last object's deleter should release the library";
}

TEST(PluginLifetime, AnExceptionFromAPluginOutlivesTheLibrary)
{
    const std::string file = fixture("greeter_hello.so");
    std::exception_ptr caught;
    {
        PluginRegistry registry;
        ASSERT_TRUE(registry.loadLibrary(file).loaded());
        std::shared_ptr<Greeter> greeter = registry.create<Greeter>("hello");
        try
        {
            simox::plugin::guardedCall(Greeter::kPluginKind, "hello", [&] { return greeter->greet(""); });
        }
        catch (...)
        {
            caught = std::current_exception();
        }
    }
    ASSERT_FALSE(isLoaded(file)) << "the plugin is gone while its error is still held";
    ASSERT_TRUE(caught);
    try
    {
        std::rethrow_exception(caught);
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(), "fixture.cpp:7: nobody to greet");
        EXPECT_EQ(e.file(), "fixture.cpp");
        EXPECT_EQ(e.line(), 7);
    }
    // Destroying `caught` here runs the exception's destructor: the plugin's copy would be unmapped.
    caught = nullptr;
}

TEST(PluginLifetime, APinnedLibraryStaysLoadedAfterItsLastObject)
{
    // In a child process: pinning lasts until the process ends and must not leak into the
    // other tests when the whole program runs in one process.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        const std::string file = fixture("greeter_hello_again.so");
        {
            PluginRegistry registry;
            if (!registry.loadLibrary(file).loaded())
                ::_exit(10);
            std::shared_ptr<Greeter> greeter = registry.create<Greeter>("hello");
            // The object's vtable lies in the plugin's library.
            if (!simox::plugin::keepLibraryLoaded(*reinterpret_cast<void* const*>(greeter.get())))
                ::_exit(11);
        }
        if (!isLoaded(file))
            ::_exit(12);
        const int stackVariable = 0;
        ::_exit(simox::plugin::keepLibraryLoaded(&stackVariable) ? 13 : 0); // not in any library
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "10: not loaded, 11: pin refused, 12: unloaded anyway, 13: pinned a stack address";
}

TEST(PluginLifetime, RefusedLibrariesAreUnloaded)
{
    PluginRegistry registry;
    registry.loadLibrary(kFixtures / "greeter_hello.so");
    registry.loadLibrary(kFixtures / "greeter_hello_again.so");
    EXPECT_TRUE(isLoaded(fixture("greeter_hello.so")));
    EXPECT_FALSE(isLoaded(fixture("greeter_hello_again.so")));
}

TEST(PluginRegistryBuiltins, BuiltinsAreCreatedLikePluginsAndTakeTheirNameFirst)
{
    PluginRegistry registry;
    registry.addBuiltin(kBuiltinGreeter);
    registry.addBuiltin(kBuiltinHello);
    registry.loadDirectory(kFixtures);
    EXPECT_EQ(registry.create<Greeter>("builtin-hi")->greet("Bo"), "built-in hi, Bo");
    EXPECT_EQ(registry.create<Greeter>("hello")->greet("Bo"), "built-in hi, Bo");
    const PluginInfo library = recordFor(registry.plugins(), fixture("greeter_hello.so"));
    EXPECT_EQ(library.status, PluginStatus::Refused);
    EXPECT_NE(library.reason.find("already registered from the built-in implementations"),
              std::string::npos)
        << library.reason;
    EXPECT_TRUE(registry.plugins().front().builtIn());
}

TEST(PluginRegistryBuiltins, RejectsAnIncompleteBuiltinDescriptor)
{
    PluginRegistry registry;
    simox::plugin::PluginDescriptor broken = kBuiltinGreeter;
    broken.create = nullptr;
    EXPECT_THROW(registry.addBuiltin(broken), simox::Exception);
    EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginRegistry, AMissingDirectoryLoadsNothing)
{
    PluginRegistry registry;
    registry.loadDirectory(kFixtures / "does-not-exist");
    EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginSearchPaths, EnvironmentFirstThenConfigThenBuildTreeWithoutDuplicates)
{
    simox::plugin::Config config;
    config.mergeText("plugin_paths = [\"/opt/b\", \"/opt/a\"]\n", "/etc/simox/test.toml");
    const auto paths = simox::plugin::pluginSearchPaths(config, "/opt/a:/opt/env::/opt/a");
    ASSERT_EQ(paths.size(), 4u);
    EXPECT_EQ(paths[0].directory, "/opt/a");
    EXPECT_EQ(paths[0].origin, "SIMOX_PLUGIN_PATH");
    EXPECT_EQ(paths[1].directory, "/opt/env");
    EXPECT_EQ(paths[2].directory, "/opt/b");
    EXPECT_EQ(paths[2].origin, "/etc/simox/test.toml:1");
    // This test links the build tree's core, so the build tree's plugins come last.
    EXPECT_EQ(paths[3].origin, "build tree");
    EXPECT_EQ(paths[3].directory,
              std::filesystem::weakly_canonical(SIMOX_BINARY_DIR "/lib/simox/plugins"));
}

TEST(PluginDiscovery, FindsPluginsInTheConfigsPluginPaths)
{
    simox::plugin::Config config;
    config.mergeText("plugin_paths = [\"" + kFixtures.string() + "\"]\n", "inline.toml");
    PluginRegistry registry = simox::plugin::discoverPlugins(config);
    EXPECT_TRUE(registry.contains("test-greeter", "hello"));
}
