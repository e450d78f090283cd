// The `simox plugins` and `simox config` commands, run as a user runs them.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

struct ToolRun
{
    int status;
    std::string out;
    std::string err;
};

std::string slurp(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// One folder per process: CTest runs the tests of this file in parallel, each in its own process.
const std::filesystem::path kScratch =
    std::filesystem::temp_directory_path() / ("simox-tool-test-" + std::to_string(::getpid()));

/// Runs the tool with the fixture plugins on SIMOX_PLUGIN_PATH and no user config.
ToolRun simox(const std::string& arguments)
{
    std::filesystem::create_directories(kScratch / "xdg");
    const std::string command =
        "cd " + kScratch.string() +
        " && env -u SIMOX_CONFIG SIMOX_PLUGIN_PATH=" + SIMOX_TEST_PLUGIN_DIR +
        " XDG_CONFIG_HOME=" + (kScratch / "xdg").string() + " " + SIMOX_TOOL + " " + arguments +
        " > out.txt 2> err.txt";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(kScratch / "out.txt"),
            slurp(kScratch / "err.txt")};
}

std::filesystem::path writeConfig(const std::string& name, const std::string& text)
{
    std::filesystem::create_directories(kScratch);
    std::ofstream(kScratch / name) << text;
    return kScratch / name;
}

} // namespace

TEST(SimoxTool, HelpListsTheCommands)
{
    const ToolRun run = simox("--help");
    EXPECT_EQ(run.status, 0);
    EXPECT_NE(run.out.find("plugins"), std::string::npos);
    EXPECT_NE(run.out.find("config"), std::string::npos);
}

TEST(SimoxTool, AnUnknownCommandFailsWithStatus2)
{
    const ToolRun run = simox("frobnicate");
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err.rfind("simox: unknown command 'frobnicate'", 0), 0u) << run.err;
}

TEST(SimoxTool, PluginsJsonListsLoadedAndRefusedWithReasonsAndTheSelection)
{
    const auto config = writeConfig("greeter.toml", "[test-greeter]\nbackend = \"hello\"\n");
    const ToolRun run = simox("plugins --json --config " + config.string());
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    int loaded = 0, refused = 0;
    for (const auto& plugin : json.at("plugins"))
    {
        // The build tree's own plugins are listed too; count only the fixtures.
        if (!plugin.at("file").is_string() ||
            plugin.at("file").get<std::string>().rfind(SIMOX_TEST_PLUGIN_DIR, 0) != 0)
            continue;
        if (plugin.at("status") == "loaded")
            ++loaded;
        else
        {
            ++refused;
            EXPECT_FALSE(plugin.at("reason").get<std::string>().empty());
        }
        EXPECT_TRUE(plugin.contains("name") && plugin.contains("kind") && plugin.contains("file"));
    }
    EXPECT_EQ(loaded, 3);  // hello, unlicensed, odd (factories run only on create)
    EXPECT_EQ(refused, 6); // duplicate, ABI, core major, no descriptor, text file, undefined symbol
    EXPECT_EQ(json.at("selected").at("test-greeter"), "hello");
    EXPECT_EQ(json.at("selected").at("collision"), "pqp");
    EXPECT_TRUE(json.at("selected").at("visualization").is_null());
}

TEST(SimoxTool, PluginsTextShowsReasons)
{
    const ToolRun run = simox("plugins");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("reason: not a loadable library"), std::string::npos) << run.out;
}

TEST(SimoxTool, AnUnknownBackendIsReportedAtItsLineWithTheBackendsFound)
{
    const auto config = writeConfig("typo.toml", "\n[test-greeter]\nbackend = \"helo\"\n");
    const ToolRun run = simox("config --config " + config.string());
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err, config.string() +
                           ":3: unknown test-greeter backend \"helo\"; backends found for "
                           "test-greeter: hello, unlicensed, odd\n");
}

TEST(SimoxTool, ConfigJsonGivesEachValueAndItsOrigin)
{
    const auto config = writeConfig("options.toml", "[planner.saba]\nsampling_size = 0.05\n");
    const ToolRun run = simox("config --json --config " + config.string());
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    const auto& sampling = json.at("values").at("planner.saba.sampling_size");
    EXPECT_DOUBLE_EQ(sampling.at("value").get<double>(), 0.05);
    EXPECT_EQ(sampling.at("origin"), config.string() + ":2");
    EXPECT_EQ(json.at("values").at("collision.backend").at("origin"), "built-in default");
    EXPECT_EQ(json.at("files"), nlohmann::json::array({config.string()}));
}

TEST(SimoxTool, ASyntaxErrorIsReportedAsFileLine)
{
    const auto config = writeConfig("broken.toml", "[collision\nbackend = \"pqp\"\n");
    const ToolRun run = simox("config --config " + config.string());
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err.rfind(config.string() + ":1: syntax error", 0), 0u) << run.err;
}

TEST(SimoxTool, AMissingConfigFileIsAnError)
{
    const ToolRun run = simox("plugins --config /nonexistent/simox.toml");
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err,
              "simox: --config names /nonexistent/simox.toml, which is not a readable file\n");
}
