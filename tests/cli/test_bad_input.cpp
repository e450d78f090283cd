// The bad-input table (issue 18): malformed or edge-case inputs given to `simox` as a user gives
// them. Every row asserts the exit status (2 for bad input, never a signal), that the message
// names the file and the line (FILE:LINE, or FILE for what has no line: a folder, a FIFO), what
// it says, and that nothing was written beside the inputs. Rows cover each class of crash and of
// silently wrong result found, and the cases that were already handled well, so that none of
// them comes back.
#include "shared_data.hpp"
#include "tool_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using simox::test::ToolRun;

/// A robot with a fixed base and one revolute joint; `limits` is line 9, `extra` line 11 (inside
/// the joint's node), `set` line 13.
std::string robot(const std::string& limits = R"(<Limits lo="-1" hi="1" units="radian"/>)",
                  const std::string& extra = "", const std::string& set = "",
                  const std::string& declaration = R"(<?xml version="1.0" encoding="UTF-8"?>)")
{
    return declaration + "\n"                                     // 1
           "<Robot Type=\"Bad\" RootNode=\"Base\">\n"             // 2
           "  <RobotNode name=\"Base\">\n"                        // 3
           "    <Child name=\"J1\"/>\n"                           // 4
           "  </RobotNode>\n"                                     // 5
           "  <RobotNode name=\"J1\">\n"                          // 6
           "    <Joint type=\"revolute\">\n"                      // 7
           "      <Axis x=\"0\" y=\"0\" z=\"1\"/>\n"              // 8
           "      " + limits + "\n"                               // 9
           "    </Joint>\n"                                       // 10
           "    " + extra + "\n"                                  // 11
           "  </RobotNode>\n"                                     // 12
           "  " + set + "\n"                                      // 13
           "</Robot>\n";                                          // 14
}

std::string inertia(const std::string& row1, const std::string& row2, const std::string& row3)
{
    return R"(<Physics><Mass value="1" units="kg"/><InertiaMatrix><row1 )" + row1 + "/><row2 " + row2 +
           "/><row3 " + row3 + "/></InertiaMatrix></Physics>";
}

std::string matrix4(const std::string& row1)
{
    return "<Transform><Matrix4x4><row1 " + row1 +
           R"(/><row2 c1="0" c2="1" c3="0" c4="0"/><row3 c1="0" c2="0" c3="1" c4="0"/><row4 c1="0" c2="0" c3="0" c4="1"/></Matrix4x4></Transform>)";
}

std::string box(const std::string& kind, const std::string& name)
{
    return "<" + kind + " name=\"" + name +
           R"("><Visualization><Primitives><Box width="10" height="10" depth="10"/></Primitives><UseAsCollisionModel/></Visualization></)" +
           kind + ">";
}

std::string utf16le(const std::string& ascii)
{
    std::string out = "\xFF\xFE";
    for (const char c : ascii)
    {
        out += c;
        out += '\0';
    }
    return out;
}

std::string repeated(const std::string& text, int times)
{
    std::string out;
    for (int i = 0; i < times; ++i)
        out += text;
    return out;
}

std::string demoArm() { return (simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string(); }

const std::string kIk = "ik " + demoArm() + " --rns Arm --target 0 0 1000 1 0 0 0 ";

struct Case
{
    Case(std::string name_, std::map<std::string, std::string> files_, std::string command_, int status_ = 2,
         std::vector<std::string> messages_ = {}, std::string environment_ = "",
         std::vector<std::string> notInMessage_ = {})
        : name(std::move(name_)), files(std::move(files_)), command(std::move(command_)), status(status_),
          messages(std::move(messages_)), environment(std::move(environment_)),
          notInMessage(std::move(notInMessage_))
    {
    }

    std::string name;
    std::map<std::string, std::string> files; ///< written into the case's folder first
    std::string command;                      ///< arguments of simox, run in the case's folder
    int status;
    std::vector<std::string> messages; ///< each must be in stderr
    std::string environment;          ///< VAR=VALUE ... before the command
    std::vector<std::string> notInMessage; ///< none of these may be in stderr
};

fs::path caseDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() /
                         ("simox-bad-input-" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::set<std::string> listing(const fs::path& dir)
{
    std::set<std::string> names;
    for (const auto& item : fs::recursive_directory_iterator(dir))
        names.insert(fs::relative(item.path(), dir).string());
    return names;
}

ToolRun run(const Case& c, const fs::path& dir)
{
    const fs::path capture = dir.parent_path() / (dir.filename().string() + ".capture");
    fs::create_directories(capture);
    // Bounded: a reader that blocks on a FIFO or reads /dev/zero for ever fails the row (124).
    return simox::test::runCommand("cd '" + dir.string() + "' && " + c.environment + " timeout 60 " + SIMOX_TOOL +
                                       " " + c.command,
                                   capture);
}

void check(const Case& c, const std::function<void(const fs::path&)>& prepare = {})
{
    SCOPED_TRACE(c.name + ": simox " + c.command);
    const fs::path dir = caseDir(c.name);
    for (const auto& [name, text] : c.files)
    {
        fs::create_directories((dir / name).parent_path());
        std::ofstream(dir / name, std::ios::binary) << text;
    }
    if (prepare)
        prepare(dir);
    const std::set<std::string> before = listing(dir);
    const ToolRun result = run(c, dir);
    EXPECT_EQ(result.status, c.status) << result.err;
    for (const std::string& message : c.messages)
        EXPECT_NE(result.err.find(message), std::string::npos) << "expected '" << message << "' in:\n" << result.err;
    for (const std::string& message : c.notInMessage)
        EXPECT_EQ(result.err.find(message), std::string::npos) << "did not expect '" << message << "' in:\n"
                                                                << result.err;
    // Nothing written: no output file, no temporary left behind.
    EXPECT_EQ(listing(dir), before);
}

// ------------------------------------------------------------------------------------------------
// Crashes found: plugins whose exceptions outlived them, a plugin library cut short.

#ifdef SIMOX_TEST_HAVE_COIN
TEST(BadInput, GarbageInventorThroughCoinExitsTwo)
{
    check({"coin-garbage-iv", {{"g.iv", "#Inventor V2.1 ascii\n\nSeparator { Coordinate3 { point [ 1 2 garbage"}},
           "mesh g.iv", 2, {"g.iv", "line   3"}});
    // The same file as a robot's collision model, read through the facade's loaders.
    check({"coin-garbage-iv-in-robot",
           {{"g.iv", "#Inventor V2.1 ascii\n\nSeparator { Coordinate3 { point [ 1 2 garbage"},
            {"robot.xml", robot(R"(<Limits lo="-1" hi="1" units="radian"/>)",
                                R"(<CollisionModel><File type="inventor">g.iv</File></CollisionModel>)")},
            {"simox.toml", "[mesh-loader]\nstrict = true\n"}},
           "collide robot.xml", 2, {"robot.xml:6: RobotNode <J1>: cannot load mesh 'g.iv'", "line   3 in g.iv"}});
}
#endif

#ifdef SIMOX_TEST_HAVE_ASSIMP
TEST(BadInput, GarbageColladaAndHugePlyThroughAssimpExitTwo)
{
    check({"assimp-garbage-dae",
           {{"g.dae", R"(<?xml version="1.0"?><COLLADA><library_geometries><geometry><mesh><source><float_array count="9999">1 2</float_array></source></mesh></geometry></library_geometries></COLLADA>)"}},
           "mesh g.dae", 2, {"g.dae"}});
    check({"assimp-huge-ply",
           {{"h.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n1 2 3\n"}},
           "mesh h.ply", 2, {"h.ply"}});
}
#endif

TEST(BadInput, TruncatedPluginIsRefusedWithItsReasonAndEveryCommandGoesOn)
{
    fs::path plugin;
    for (const auto& item : fs::directory_iterator(SIMOX_TEST_PLUGIN_DIR))
        if (item.path().extension() == ".so")
            plugin = item.path();
    if (plugin.empty())
        GTEST_SKIP() << "no plugin was built in " << SIMOX_TEST_PLUGIN_DIR;
    std::ifstream in(plugin, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::size_t size : {bytes.size() / 2, bytes.size() - 1, std::size_t(64), std::size_t(200)})
    {
        const std::map<std::string, std::string> files{{"plugins/libsimox-cut.so", bytes.substr(0, size)},
                                                       {"robot.xml", robot()}};
        const std::string env = "SIMOX_PLUGIN_PATH=plugins";
        check({"truncated-plugin-info-" + std::to_string(size), files, "info robot.xml", 0, {}, env});
        check({"truncated-plugin-plugins-" + std::to_string(size), files, "plugins", 0, {}, env});
        const fs::path dir = caseDir("truncated-plugin-listing");
        fs::create_directories(dir / "plugins");
        std::ofstream(dir / "plugins/libsimox-cut.so", std::ios::binary) << bytes.substr(0, size);
        const ToolRun listed = run({"", {}, "plugins --json", 0, {}, env}, dir);
        ASSERT_EQ(listed.status, 0) << listed.err;
        bool refused = false;
        const nlohmann::json listing = nlohmann::json::parse(listed.out);
        for (const auto& entry : listing.at("plugins"))
            if (entry.at("file").is_string() &&
                fs::path(entry.at("file").get<std::string>()).filename() == "libsimox-cut.so")
            {
                refused = entry.at("status") == "refused";
                EXPECT_NE(entry.at("reason").get<std::string>().find("truncated ELF file"), std::string::npos)
                    << entry.dump();
            }
        EXPECT_TRUE(refused) << listed.out;
    }
}

// ------------------------------------------------------------------------------------------------
// Silently wrong results found, now errors naming FILE:LINE.

TEST(BadInput, ModelValuesThatWereAcceptedWrongly)
{
    const std::vector<Case> cases{
        {"limits-lo-above-hi", {{"robot.xml", robot(R"(<Limits lo="1" hi="-1" units="radian"/>)")}}, "info robot.xml", 2,
         {"robot.xml:9:", "lo (1) is greater than hi (-1)"}},
        {"limits-infinite-in-mm", {{"robot.xml", robot(R"(<Limits lo="-1e306" hi="1e306" units="m"/>)")}},
         "info robot.xml --json", 2, {"robot.xml:9:", "attribute 'lo' of <Limits>", "out of range once converted"}},
        {"translation-infinite-in-mm",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"},
                              R"(<Transform><Translation x="1e306" y="0" z="0" units="m"/></Transform>)")}},
         "fk robot.xml --json", 2, {"robot.xml:11:", "out of range once converted"}},
        {"number-beyond-double",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"},
                              R"(<Transform><Translation x="1e400" y="0" z="0"/></Transform>)")}},
         "info robot.xml", 2, {"robot.xml:11:", "'1e400' is out of range"}},
        {"negative-mass",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"}, R"(<Physics><Mass value="-1" units="kg"/></Physics>)")}},
         "info robot.xml", 2, {"robot.xml:11:", "expected a mass >= 0, got -1 kg"}},
        {"asymmetric-inertia",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"},
                              inertia(R"(c1="1" c2="0.5" c3="0")", R"(c1="0" c2="1" c3="0")", R"(c1="0" c2="0" c3="1")"))}},
         "info robot.xml", 2, {"robot.xml:11:", "not symmetric"}},
        {"negative-inertia",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"},
                              inertia(R"(c1="-1" c2="0" c3="0")", R"(c1="0" c2="1" c3="0")", R"(c1="0" c2="0" c3="1")"))}},
         "info robot.xml", 2, {"robot.xml:11:", "not positive definite"}},
        {"node-twice-in-set",
         {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"}, "",
                              R"(<RobotNodeSet name="Arm" kinematicRoot="Base" tcp="J1"><Node name="J1"/><Node name="J1"/></RobotNodeSet>)")}},
         "info robot.xml", 2, {"robot.xml:13:", "<Node name='J1'> is listed twice in <RobotNodeSet name='Arm'>"}},
        {"matrix-that-scales", {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"}, matrix4(R"(c1="2" c2="0" c3="0" c4="0")"))}},
         "fk robot.xml", 2, {"robot.xml:11:", "not orthonormal"}},
        {"matrix-singular", {{"robot.xml", robot({R"(<Limits lo="-1" hi="1" units="radian"/>)"}, matrix4(R"(c1="0" c2="0" c3="0" c4="0")"))}},
         "fk robot.xml", 2, {"robot.xml:11:", "singular"}},
        {"two-objects-of-one-name",
         {{"scene.xml", "<?xml version=\"1.0\"?>\n<Scene name=\"S\">\n  " + box("Obstacle", "Box") + "\n  " +
                            box("ManipulationObject", "Box") + "\n</Scene>\n"}},
         "info scene.xml", 2, {"scene.xml:4:", "the scene already has an obstacle or manipulation object of that name (line 3)"}},
        {"two-objects-of-one-name-plan-writes-nothing",
         {{"scene.xml", "<?xml version=\"1.0\"?>\n<Scene name=\"S\">\n  " + box("Obstacle", "Box") + "\n  " +
                            box("Obstacle", "Box") + "\n</Scene>\n"}},
         "plan scene.xml --rns Arm --start home --goal-q 0 -o out.xml", 2, {"scene.xml:4:"}},
    };
    for (const Case& c : cases)
        check(c);
}

TEST(BadInput, XmlTextThatWasAcceptedWrongly)
{
    const std::string limits = R"(<Limits lo="-1" hi="1" units="radian"/>)";
    const std::vector<Case> cases{
        {"duplicated-attribute", {{"robot.xml", robot(R"(<Limits lo="-1" hi="1" lo="-2" units="radian"/>)")}}, "info robot.xml", 2,
         {"robot.xml:9:", "attribute 'lo' given twice in <Limits>"}},
        {"duplicated-attribute-other-case", {{"robot.xml", robot(R"(<Limits lo="-1" hi="1" LO="-2" units="radian"/>)")}},
         "info robot.xml", 2, {"robot.xml:9:", "attribute 'LO' given twice"}},
        {"nul-byte", {{"robot.xml", robot(limits + std::string("<!-- a\0b -->", 12))}}, "info robot.xml", 2,
         {"robot.xml:9:", "NUL byte"}},
        {"latin1-declaration",
         {{"robot.xml", robot(limits, "<!-- K\xF6rper -->", "", R"(<?xml version="1.0" encoding="ISO-8859-1"?>)")}},
         "info robot.xml --json", 2, {"robot.xml:1:", "encoding 'ISO-8859-1'", "iconv -f ISO-8859-1 -t UTF-8"}},
        {"invalid-utf8", {{"robot.xml", robot(limits, "<!-- K\xF6rper -->")}}, "info robot.xml --json", 2,
         {"robot.xml:11:", "invalid UTF-8 (byte 0xF6"}},
        {"invalid-utf8-in-a-name",
         {{"robot.xml", robot(limits, "", "<RobotNodeSet name=\"A\xE9\" kinematicRoot=\"Base\" tcp=\"J1\"><Node name=\"J1\"/></RobotNodeSet>")}},
         "info robot.xml --json", 2, {"robot.xml:13:", "invalid UTF-8"}, "", {"json"}},
        {"utf16", {{"robot.xml", utf16le(robot())}}, "info robot.xml", 2, {"robot.xml:1:", "UTF-16", "iconv -f UTF-16 -t UTF-8"}},
        {"utf16-without-bom", {{"robot.xml", utf16le(robot()).substr(2)}}, "info robot.xml", 2, {"robot.xml:1:", "UTF-16"}},
    };
    for (const Case& c : cases)
        check(c);
}

TEST(BadInput, NumericOptionsAreTypeAndRangeChecked)
{
    const std::vector<Case> cases{
        {"restarts-fraction", {}, kIk + "--restarts 2.5", 2, {"--restarts: expected an integer >= 0, got 2.5"}},
        {"restarts-negative", {}, kIk + "--restarts -1", 2, {"--restarts: expected an integer >= 0, got -1"}},
        {"restarts-too-large", {}, kIk + "--restarts 99999999999", 2,
         {"--restarts: expected an integer >= 0, got 99999999999 (too large: at most 2147483647)"}},
        {"restarts-beyond-int64", {}, kIk + "--restarts 999999999999999999999999", 2,
         {"--restarts: expected an integer >= 0, got 999999999999999999999999"}},
        {"pos-tol-negative", {}, kIk + "--pos-tol -1", 2, {"--pos-tol: expected a number > 0, got -1"}},
        {"pos-tol-beyond-double", {}, kIk + "--pos-tol 1e400", 2, {"--pos-tol: expected a number > 0, got 1e400 (out of range"}},
        {"pos-tol-not-a-number", {}, kIk + "--pos-tol nan", 2, {"--pos-tol: expected a number > 0, got nan"}},
        {"pos-tol-trailing-text", {}, kIk + "--pos-tol 0.1mm", 2, {"--pos-tol: expected a number > 0, got 0.1mm"}},
        {"seed-fraction", {}, kIk + "--seed 1.5", 2, {"--seed: expected an integer, got 1.5"}},
        {"fk-set-value", {{"robot.xml", robot()}}, "fk robot.xml --set J1=1e400", 2, {"expected a number, got 1e400"}},
        {"render-width", {{"robot.xml", robot()}}, "render robot.xml --width 0 -o pic.png", 2,
         {"--width: expected an integer in [1, 16384], got 0"}},
        {"render-ghosts", {{"robot.xml", robot()}}, "render robot.xml --hands -3 -o pic.png", 2,
         {"--hands: expected an integer in [0, 100], got -3"}},
        {"plan-shortcut", {{"robot.xml", robot()}}, "plan robot.xml --shortcut 1e3 -o out.xml", 2,
         {"--shortcut: expected an integer in [0, 1000000], got 1e3"}},
        {"plan-time-limit", {{"robot.xml", robot()}}, "plan robot.xml --time-limit -1 -o out.xml", 2,
         {"--time-limit: expected a number > 0, got -1"}},
        {"demo-grasps", {}, "demo --grasps 0", 2, {"--grasps: expected an integer in [1, 1000], got 0"}},
    };
    for (const Case& c : cases)
        check(c);
}

TEST(BadInput, OneConfigurationForEveryCommand)
{
    const std::string robotWithMissingMesh =
        robot(R"(<Limits lo="-1" hi="1" units="radian"/>)",
              R"(<CollisionModel><File type="stl">missing.stl</File></CollisionModel>)");
    const std::map<std::string, std::string> strict{{"robot.xml", robotWithMissingMesh},
                                                    {"cfg.toml", "[mesh-loader]\nstrict = true\n"}};
    // [mesh-loader] strict reaches model loading the same way from --config and SIMOX_CONFIG.
    check({"strict-by-config-option", strict, "collide robot.xml --config cfg.toml", 2, {"robot.xml:11:", "missing.stl"}});
    check({"strict-by-environment", strict, "collide robot.xml", 2, {"robot.xml:11:", "missing.stl"},
           "SIMOX_CONFIG=cfg.toml"});
    check({"not-strict", {{"robot.xml", robotWithMissingMesh}}, "collide robot.xml", 0, {"robot.xml:11:", "missing.stl"}});

    // A malformed ./simox.toml: the same exit and message for every command.
    const std::map<std::string, std::string> malformed{{"robot.xml", robot()}, {"simox.toml", "[collision\n"}};
    for (const std::string command : {"fk robot.xml", "info robot.xml", "config", "plugins", "collide robot.xml"})
        check({"malformed-simox-toml-" + command.substr(0, command.find(' ')), malformed, command, 2, {"simox.toml:1:"}});

    // A backend a --config file names that no plugin provides: reported with the file's line.
    const std::map<std::string, std::string> missing{{"robot.xml", robot()},
                                                     {"cfg.toml", "# collision\n[collision]\nbackend = \"nope\"\n"}};
    for (const std::string command : {"collide robot.xml", "fk robot.xml", "info robot.xml", "config", "plugins"})
        check({"missing-backend-" + command.substr(0, command.find(' ')), missing, command + " --config cfg.toml", 2,
               {"cfg.toml:3:", "nope"}});
    check({"missing-backend-environment", missing, "fk robot.xml", 2, {"cfg.toml:3:", "nope"}, "SIMOX_CONFIG=cfg.toml"});
}

TEST(BadInput, InputFilesThatAreNoFiles)
{
    auto folder = [](const fs::path& dir) { fs::create_directories(dir / "d"); };
    auto fifo = [](const fs::path& dir) { ASSERT_EQ(::mkfifo((dir / "p").c_str(), 0600), 0); };
    for (const std::string command : {"info", "fk", "collide", "mesh"})
    {
        check({"folder-" + command, {}, command + " d", 2, {"d", "is a folder, not a file"}, "", {"no such file"}}, folder);
        check({"fifo-" + command, {}, command + " p", 2, {"p", "is a FIFO (named pipe), not a regular file"}}, fifo);
        check({"dev-zero-" + command, {}, command + " /dev/zero", 2, {"/dev/zero", "is a device, not a regular file"}});
    }
    check({"missing", {}, "info nowhere.xml", 2, {"nowhere.xml:0: no such file (also searched the data paths)"}});
    // The option is blamed, not the file after it.
    check({"bogus-option-info", {{"robot.xml", robot()}}, "info --bogus robot.xml", 2,
           {"info: unknown option '--bogus'"}, "", {"robot.xml"}});
    check({"bogus-option-mesh", {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}}, "mesh --bogus m.obj", 2,
           {"mesh: unknown option '--bogus'"}, "", {"m.obj"}});
}

TEST(BadInput, MeshFormatComesFromTheContent)
{
    const fs::path dir = caseDir("obj-named-stl");
    std::ofstream(dir / "cube.stl") << "# an OBJ file named .stl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                       "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
    const ToolRun result = run({"", {}, "mesh cube.stl --json", 0, {}}, dir);
    ASSERT_EQ(result.status, 0) << result.err;
    const nlohmann::json j = nlohmann::json::parse(result.out);
    EXPECT_EQ(j.at("format"), "obj") << result.out;
    EXPECT_EQ(j.at("triangles"), 4) << result.out;
    // A damaged binary STL (no text signature) is still read as STL and refused as one.
    check({"truncated-binary-stl", {{"cut.stl", std::string(80, '\0') + std::string("\x0c\0\0\0", 4) + std::string(30, '\x01')}},
           "mesh cut.stl", 2, {"cut.stl"}});
}

// Text that is not UTF-8 reaching --json output through a path (file names may hold any byte):
// one rule for every command (apps/simox/json_output.hpp): the JSON is written with U+FFFD for
// each invalid byte and a warning says so; never the JSON library's exception text.
TEST(BadInput, InvalidUtf8InAPathReachingJsonIsReplacedWithAWarning)
{
    const std::string warning = "simox: warning: the JSON output holds text that is not valid UTF-8";
    const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const std::vector<Case> cases{
        {"utf8-path-info", {{"bad\xFF.xml", robot()}}, "info 'bad\xFF.xml' --json", 0, {warning, "U+FFFD"}, "",
         {"json.exception", "type_error"}},
        {"utf8-path-info-folder", {{"d\xE9/robot.xml", robot()}}, "info 'd\xE9/robot.xml' --json", 0, {warning}, "",
         {"json.exception"}},
        {"utf8-path-mesh", {{"m\xFE.obj", mesh}}, "mesh 'm\xFE.obj' --json", 0, {warning}, "", {"json.exception"}},
        // Without --json the bytes are printed as they are, with no warning.
        {"utf8-path-info-text", {{"bad\xFF.xml", robot()}}, "info 'bad\xFF.xml'", 0, {}, "", {warning}},
        // A valid UTF-8 name is written as it is, with no warning.
        {"utf8-path-valid", {{"K\xC3\xB6rper.xml", robot()}}, "info 'K\xC3\xB6rper.xml' --json", 0, {}, "", {warning}},
    };
    for (const Case& c : cases)
        check(c);

    // What is written is JSON, with U+FFFD where the byte was.
    const fs::path dir = caseDir("utf8-path-json");
    std::ofstream(dir / "bad\xFF.xml") << robot();
    const ToolRun result = run({"", {}, "info 'bad\xFF.xml' --json", 0, {}}, dir);
    ASSERT_EQ(result.status, 0) << result.err;
    const nlohmann::json j = nlohmann::json::parse(result.out);
    EXPECT_NE(j.at("file").get<std::string>().find("bad\xEF\xBF\xBD.xml"), std::string::npos) << result.out;
    EXPECT_EQ(j.at("kind"), "robot") << result.out;
}

// ------------------------------------------------------------------------------------------------
// Cases that were already handled well, kept in the table so that they stay so.

TEST(BadInput, CasesAlreadyHandledWell)
{
    const std::string limits = R"(<Limits lo="-1" hi="1" units="radian"/>)";
    const std::vector<Case> cases{
        {"nan", {{"robot.xml", robot(limits, R"(<Transform><Translation x="nan" y="0" z="0"/></Transform>)")}}, "info robot.xml",
         2, {"robot.xml:11:", "expected a finite number, got 'nan'"}},
        {"not-a-number", {{"robot.xml", robot(R"(<Limits lo="low" hi="1" units="radian"/>)")}}, "info robot.xml", 2,
         {"robot.xml:9:", "expected a number, got 'low'"}},
        {"zero-axis", {{"robot.xml", robot(limits).replace(robot(limits).find(R"(z="1")"), 5, R"(z="0")")}}, "info robot.xml",
         2, {"robot.xml:8:"}},
        {"unclosed-element", {{"robot.xml", robot().substr(0, robot().rfind("</Robot>"))}}, "info robot.xml", 2,
         {"robot.xml:", "is never closed"}},
        {"bad-character-reference", {{"robot.xml", robot(R"(<Limits lo="&#0;" hi="1" units="radian"/>)")}}, "info robot.xml",
         2, {"robot.xml:9:", "invalid character reference"}},
        {"unknown-unit", {{"robot.xml", robot(R"(<Limits lo="-1" hi="1" units="furlong"/>)")}}, "info robot.xml", 2,
         {"robot.xml:9:"}},
        {"cycle", {{"robot.xml", robot(limits, R"(<Child name="Base"/>)")}}, "info robot.xml", 2, {"robot.xml:"}},
        {"entity-expansion",
         {{"robot.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE r [<!ENTITY a \"aaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;\">]>\n" +
                            robot().substr(robot().find('\n') + 1)}},
         "info robot.xml", 0, {}},
        {"deep-nesting", {{"robot.xml", "<?xml version=\"1.0\"?>\n" + repeated("<a>", 200000)}}, "info robot.xml", 2,
         {"robot.xml:2:", "is never closed"}},
        {"not-simox", {{"robot.xml", "<?xml version=\"1.0\"?>\n<html/>\n"}}, "info robot.xml", 2,
         {"robot.xml:2:", "not a Simox"}},
        {"empty-file", {{"robot.xml", ""}}, "info robot.xml", 2, {"robot.xml:"}},
        {"empty-mesh", {{"m.stl", ""}}, "mesh m.stl", 2, {"m.stl", "empty"}},
        {"unknown-mesh", {{"m.xyz", "hello\n"}}, "mesh m.xyz", 2, {"m.xyz", "unknown mesh format"}},
        {"unknown-command", {}, "frobnicate", 2, {"unknown command 'frobnicate'"}},
        {"config-unknown-key", {{"cfg.toml", "[collision]\nbakend = \"fcl\"\n"}}, "config --config cfg.toml", 2,
         {"cfg.toml:2:"}},
    };
    for (const Case& c : cases)
        check(c);
}

} // namespace
