#include <simox/core/exception.hpp>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <simox/collision/collision_backend.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

using simox::plugin::Config;
using simox::plugin::ConfigSearch;
using simox::plugin::loadConfig;

namespace
{

/// A fresh folder per test with the four places loadConfig() reads.
class ConfigFiles : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        root = std::filesystem::temp_directory_path() /
               ("simox-config-test-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "xdg" / "simox");
        std::filesystem::create_directories(root / "cwd");
        search.userConfigHome = root / "xdg";
        search.workingDirectory = root / "cwd";
    }
    void TearDown() override { std::filesystem::remove_all(root); }

    std::filesystem::path write(const std::filesystem::path& relative, const std::string& text)
    {
        const std::filesystem::path file = root / relative;
        std::ofstream(file) << text;
        return file;
    }

    /// The exception message loading `text` as a config file raises.
    std::string errorFor(const std::string& text)
    {
        const auto file = write("bad.toml", text);
        try
        {
            Config config;
            config.mergeFile(file);
        }
        catch (const simox::Exception& e)
        {
            return e.what();
        }
        return "(no error)";
    }

    std::filesystem::path root;
    ConfigSearch search;
};

constexpr const char* kGreeterKindTable = "[test-greeter]\nbackend = \"salut\"\n";

class NamedGreeter
{
  public:
    static constexpr const char* kPluginKind = "test-greeter";
    virtual ~NamedGreeter() = default;
};
class HelloGreeter final : public NamedGreeter
{
};
class HowdyGreeter final : public NamedGreeter
{
};
constexpr simox::plugin::PluginDescriptor kHello =
    simox::plugin::makeDescriptor<NamedGreeter, HelloGreeter>("hello", "");
constexpr simox::plugin::PluginDescriptor kHowdy =
    simox::plugin::makeDescriptor<NamedGreeter, HowdyGreeter>("howdy", "");

} // namespace

TEST_F(ConfigFiles, WithoutFilesTheBuiltInDefaultsApply)
{
    const Config config = loadConfig(search);
    EXPECT_EQ(config.backend("collision"), "pqp");
    EXPECT_EQ(config.backend("ik-solver"), "jacobian");
    EXPECT_EQ(config.backend("grasp-quality"), "wrench-space");
    // No built-in yet for this one: it gets a default together with one.
    EXPECT_EQ(config.backend("planner"), "");
    EXPECT_EQ(config.backend("visualization"), "");
    EXPECT_TRUE(config.find("collision.backend")->origin.builtInDefault());
    EXPECT_EQ(config.find("collision.backend")->origin.toString(), "built-in default");
    EXPECT_TRUE(config.files().empty());
}

TEST_F(ConfigFiles, EachLevelOverridesTheOnesBelowAndRecordsWhereTheValueCameFrom)
{
    const auto user =
        write("xdg/simox/simox.toml",
              "[collision]\nbackend = \"user\"\n[planner]\nbackend = \"user-planner\"\n");
    const auto environment = write("env.toml", "\n\n[collision]\nbackend = \"environment\"\n");
    const auto commandLine = write("cli.toml", "\n\n\n[collision]\nbackend = \"command-line\"\n");

    EXPECT_EQ(loadConfig(search).backend("collision"), "user");
    EXPECT_EQ(loadConfig(search).find("collision.backend")->origin.toString(),
              user.string() + ":2");

    const auto local = write("cwd/simox.toml", "\n[collision]\nbackend = \"local\"\n");
    EXPECT_EQ(loadConfig(search).backend("collision"), "local");
    EXPECT_EQ(loadConfig(search).find("collision.backend")->origin.toString(),
              local.string() + ":3");

    search.environmentFile = environment;
    EXPECT_EQ(loadConfig(search).backend("collision"), "environment");
    EXPECT_EQ(loadConfig(search).find("collision.backend")->origin.line, 4);

    search.commandLineFile = commandLine;
    const Config all = loadConfig(search);
    EXPECT_EQ(all.backend("collision"), "command-line");
    EXPECT_EQ(all.find("collision.backend")->origin.toString(), commandLine.string() + ":5");
    // Keys the higher levels do not set keep the lower level's value and origin.
    EXPECT_EQ(all.backend("planner"), "user-planner");
    EXPECT_EQ(all.find("planner.backend")->origin.file, user.string());
    EXPECT_EQ(all.backend("ik-solver"), "jacobian");
    EXPECT_EQ(all.files(), (std::vector<std::string>{user.string(), local.string(),
                                                     environment.string(), commandLine.string()}));
}

TEST_F(ConfigFiles, ExplicitFilesMustExist)
{
    search.environmentFile = root / "missing.toml";
    EXPECT_THROW(loadConfig(search), simox::Exception);
    search.environmentFile.clear();
    search.commandLineFile = root / "missing.toml";
    try
    {
        loadConfig(search);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(std::string(e.what()), "--config names " + (root / "missing.toml").string() + ": no such file");
    }
}

TEST_F(ConfigFiles, ReadsBackendOptionsAndPluginPathsWithTheirLines)
{
    const auto file = write("cli.toml", "plugin_paths = [\"plugins\", \"/opt/simox\"]\n"
                                        "[planner]\n"
                                        "backend = \"saba\"\n"
                                        "[planner.saba]\n"
                                        "sampling_size = 0.05\n"
                                        "max_iterations = 5000\n"
                                        "shortcut = true\n"
                                        "name = \"birrt\"\n");
    search.commandLineFile = file;
    const Config config = loadConfig(search);
    const auto options = config.options("planner", "saba");
    ASSERT_EQ(options.size(), 4u);
    EXPECT_DOUBLE_EQ(std::get<double>(options.at("sampling_size")), 0.05);
    EXPECT_EQ(std::get<std::int64_t>(options.at("max_iterations")), 5000);
    EXPECT_TRUE(std::get<bool>(options.at("shortcut")));
    EXPECT_EQ(std::get<std::string>(options.at("name")), "birrt");
    EXPECT_EQ(config.find("planner.saba.sampling_size")->origin.line, 5);
    EXPECT_TRUE(config.options("planner", "ompl").empty());
    ASSERT_EQ(config.pluginPaths().size(), 2u);
    EXPECT_EQ(config.pluginPaths()[0].path, root / "plugins") << "relative to the file's folder";
    EXPECT_EQ(config.pluginPaths()[1].path, "/opt/simox");
}

TEST_F(ConfigFiles, ASyntaxErrorNamesFileAndLine)
{
    const std::string message = errorFor("[collision]\nbackend = \"pqp\"\nbackend = = 3\n");
    EXPECT_EQ(message.rfind((root / "bad.toml").string() + ":3: syntax error: ", 0), 0u) << message;
}

TEST_F(ConfigFiles, AWrongTypeNamesFileLineKeyAndTypes)
{
    EXPECT_EQ(errorFor("\n[collision]\nbackend = 5\n"),
              (root / "bad.toml").string() +
                  ":3: collision.backend: expected a string, got integer");
    EXPECT_EQ(errorFor("plugin_paths = \"/opt\"\n"),
              (root / "bad.toml").string() +
                  ":1: plugin_paths: expected an array of strings, got string");
    EXPECT_EQ(errorFor("plugin_paths = [\"/opt\",\n 3]\n"),
              (root / "bad.toml").string() + ":2: plugin_paths: expected a string, got integer");
    EXPECT_EQ(errorFor("[planner.saba]\nsampling_size = [1, 2]\n"),
              (root / "bad.toml").string() + ":2: planner.saba.sampling_size: expected a boolean, "
                                             "integer, float or string, got array");
    EXPECT_EQ(errorFor("[collision]\ntolerance = 3\n"),
              (root / "bad.toml").string() +
                  ":2: collision.tolerance: expected 'backend' or a [collision.tolerance] table of "
                  "options, got a integer");
    EXPECT_EQ(errorFor("backend = \"pqp\"\n"),
              (root / "bad.toml").string() + ":1: unknown key 'backend': expected plugin_paths or "
                                             "a [kind] table (e.g. [collision])");
}

TEST_F(ConfigFiles, AFileWithAnErrorChangesNothing)
{
    Config config;
    EXPECT_THROW(
        config.mergeText("[collision]\nbackend = \"fcl\"\n[planner]\nbackend = 1\n", "x.toml"),
        simox::Exception);
    EXPECT_EQ(config.backend("collision"), "pqp");
    EXPECT_TRUE(config.files().empty());
}

TEST_F(ConfigFiles, AnUnknownBackendListsTheBackendsFoundForItsKind)
{
    simox::plugin::PluginRegistry registry;
    registry.addBuiltin(kHello);
    registry.addBuiltin(kHowdy);
    Config config;
    config.mergeText(std::string("\n") + kGreeterKindTable, "site.toml");
    try
    {
        config.validate(registry);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(),
                     "site.toml:3: unknown test-greeter backend \"salut\"; backends found for "
                     "test-greeter: hello, howdy");
        EXPECT_EQ(e.file(), "site.toml");
        EXPECT_EQ(e.line(), 3);
    }
    Config good;
    good.mergeText("[test-greeter]\nbackend = \"howdy\"\n", "site.toml");
    EXPECT_NO_THROW(good.validate(registry));
}

TEST_F(ConfigFiles, SelectingARefusedPluginNamesTheRefusedFileAndItsReason)
{
    // A plugin refused before its descriptor was read has no known name; its file name
    // (simox_add_plugin: libsimox-KIND-NAME.so) ties it to the selection.
    simox::plugin::PluginRegistry registry;
    registry.loadDirectory(SIMOX_TEST_PLUGIN_DIR);
    Config config;
    config.mergeText("[test-greeter]\nbackend = \"wrong_abi\"\n", "site.toml");
    const std::string refusal = std::string("; ") + SIMOX_TEST_PLUGIN_DIR +
                                "/wrong_abi.so (by its file name, maybe that plugin) was refused: "
                                "ABI mismatch: the plugin has plugin ABI version";
    try
    {
        config.validate(registry);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("site.toml:2: unknown test-greeter backend \"wrong_abi\"; "
                                "backends found for test-greeter: hello, unlicensed, odd",
                                0),
                  0u)
            << message;
        EXPECT_NE(message.find(refusal), std::string::npos) << message;
    }
    try
    {
        registry.createInstance("test-greeter", "wrong_abi");
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(refusal), std::string::npos) << e.what();
    }
}

TEST_F(ConfigFiles, AnUnknownKindIsReportedAtItsSection)
{
    simox::plugin::PluginRegistry registry;
    Config config;
    config.mergeText("[colision]\nbackend = \"pqp\"\n", "typo.toml");
    try
    {
        config.validate(registry);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(),
                     "typo.toml:1: unknown plugin kind [colision]; known kinds: collision, "
                     "mesh-loader, visualization, ik-solver, planner, grasp-quality, physics");
    }
}

TEST_F(ConfigFiles, DefaultsAreNotValidatedSoAMissingDefaultDoesNotBreakOtherKinds)
{
    simox::plugin::PluginRegistry empty;
    EXPECT_NO_THROW(Config().validate(empty));
}

// "Every default runs with no optional plugin installed": each backend the built-in defaults
// select is created from a registry that holds only the implementations linked into the core.
TEST(BuiltinDefaults, EverySelectedDefaultIsCreatedWithoutPlugins)
{
    const Config defaults;
    simox::plugin::PluginRegistry registry;
    simox::plugin::registerBuiltinPlugins(registry);
    int selected = 0;
    for (const std::string& kind : Config::standardKinds())
    {
        const std::string backend = defaults.backend(kind);
        if (backend.empty())
            continue;
        ++selected;
        EXPECT_TRUE(registry.contains(kind, backend))
            << kind << " default '" << backend << "' is not built in";
        simox::plugin::PluginRegistry::Instance instance = registry.createInstance(kind, backend);
        EXPECT_NE(instance.object, nullptr) << kind;
        if (instance.object)
            instance.destroy(instance.object);
    }
    EXPECT_GE(selected, 2);
    const auto collision =
        simox::plugin::createSelected<simox::collision::CollisionBackend>(registry, defaults);
    ASSERT_TRUE(collision);
    EXPECT_EQ(collision->name(), "pqp");
}
