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
              "simox: --config names /nonexistent/simox.toml: no such file\n");
}

TEST(SimoxTool, ConfigListsEachPluginsParametersWithValuesAndOrigins)
{
    const auto config = writeConfig("params.toml", "[ik-solver.jacobian]\nstall_steps = 9\n");
    const ToolRun text = simox("config --config " + config.string());
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("  [ik-solver.jacobian]\n"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("stall_steps = 9"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("# " + config.string() + ":2: steps without progress"),
              std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("# built-in default: iteration budget"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("  [collision.pqp]  (no parameters)\n"), std::string::npos) << text.out;

    const ToolRun run = simox("config --json --config " + config.string());
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    bool found = false;
    for (const auto& plugin : json.at("plugin_parameters"))
    {
        if (plugin.at("kind") != "ik-solver" || plugin.at("name") != "jacobian")
            continue;
        EXPECT_TRUE(plugin.at("available").get<bool>());
        for (const auto& parameter : plugin.at("parameters"))
        {
            if (parameter.at("name") == "stall_steps")
            {
                found = true;
                EXPECT_EQ(parameter.at("value"), 9);
                EXPECT_EQ(parameter.at("default"), 50);
                EXPECT_EQ(parameter.at("origin"), config.string() + ":2");
            }
            else
                EXPECT_EQ(parameter.at("origin"), "built-in default") << parameter.dump();
        }
    }
    EXPECT_TRUE(found) << run.out;
}

TEST(SimoxTool, ConfigRefusesAnUnknownPluginParameterWithStatus2)
{
    const auto config = writeConfig("param-typo.toml", "[ik-solver.jacobian]\n\nstall_step = 9\n");
    const ToolRun run = simox("config --config " + config.string());
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err, config.string() +
                           ":3: ik-solver 'jacobian' has no parameter 'stall_step'; it has: "
                           "max_iterations, orientation_tolerance, position_tolerance, "
                           "stall_steps, step_size\n");
    EXPECT_TRUE(run.out.empty()) << run.out;
}

TEST(SimoxTool, ConfigRefusesAWronglyTypedPluginParameterWithStatus2)
{
    const auto config = writeConfig("param-type.toml", "[ik-solver.jacobian]\nstep_size = \"x\"\n");
    const ToolRun run = simox("config --json --config " + config.string());
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err, config.string() +
                           ":2: ik-solver 'jacobian' parameter 'step_size': expected a float in "
                           "[0.000001, 1.0], got string \"x\"\n");
}

TEST(SimoxTool, IkAppliesTheSolverTableOfTheConfig)
{
    // max_iterations = 1 cannot reach a target far from the seed; the default budget does.
    const std::string robot = std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml";
    const std::string target = " --rns Arm --target 0 0 1000 1 0 0 0";
    const ToolRun solved = simox("ik " + robot + target + " --json");
    const auto limited =
        writeConfig("ik-limited.toml", "[ik-solver.jacobian]\nmax_iterations = 1\n");
    const ToolRun failed = simox("ik " + robot + target + " --json --config " + limited.string());
    ASSERT_NE(solved.out.find("\"success\""), std::string::npos) << solved.out << solved.err;
    EXPECT_EQ(nlohmann::json::parse(solved.out).at("success"), true) << solved.out;
    EXPECT_EQ(nlohmann::json::parse(failed.out).at("success"), false) << failed.out;
    const auto typo = writeConfig("ik-typo.toml", "[ik-solver.jacobian]\nmax_iteration = 1\n");
    const ToolRun refused = simox("ik " + robot + target + " --config " + typo.string());
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find(typo.string() + ":2: ik-solver 'jacobian' has no parameter "
                                               "'max_iteration'"),
              std::string::npos)
        << refused.err;
}
