// Bad robot files: each gives a VirtualRobotException `FILE:LINE: message` at the right line.

#include "robot_test_support.hpp"
#include "shared_data.hpp"
#include "temp_dir.hpp"

#include <VirtualRobot/VirtualRobotException.h>

#include <simox/plugin/config.hpp>

#include <fstream>

namespace
{
namespace fs = std::filesystem;
using VirtualRobot::VirtualRobotException;
using simox::test::TempDir;


// Loads `xml` from a file and expects an exception at `line` whose message contains `fragment`.
void expectError(const std::string& xml, int line, const std::string& fragment)
{
    TempDir dir;
    const std::string file = dir.write("robot.xml", xml);
    try
    {
        simox::test::loadQuietly(file);
        ADD_FAILURE() << "no exception for:\n" << xml;
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_EQ(e.file(), file) << e.what();
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << "message '" << e.what() << "' lacks '" << fragment << "'";
        EXPECT_EQ(std::string(e.what()).rfind(file + ":" + std::to_string(line) + ": ", 0), 0u) << e.what();
    }
}

const char* kHead = "<Robot Type='T' RootNode='root'>\n";

TEST(RobotIoErrors, MalformedXml)
{
    // The start tag of line 2 is still open when the '<' of line 3 comes.
    expectError(std::string(kHead) + "<RobotNode name='root'\n</Robot>\n", 3, "Could not parse data in xml definition");
}

TEST(RobotIoErrors, UnknownChild)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n  <Child name='nope'/>\n</RobotNode>\n</Robot>\n", 3,
                "child <nope> does not exist");
}

TEST(RobotIoErrors, UnknownNodeInNodeSet)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<RobotNodeSet name='s'>\n<Node name='ghost'/>\n"
                                     "</RobotNodeSet>\n</Robot>\n",
                3, "names node <ghost>");
}

TEST(RobotIoErrors, UnknownNodeInEndEffector)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<Endeffector name='e' base='ghost'/>\n</Robot>\n", 3,
                "names node <ghost>");
}

TEST(RobotIoErrors, EndEffectorWithoutBase)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<Endeffector name='e'/>\n</Robot>\n", 3,
                "needs attribute 'base'");
}

TEST(RobotIoErrors, Cycle)
{
    expectError(std::string(kHead) +
                    "<RobotNode name='root'/>\n<RobotNode name='a'><Child name='b'/></RobotNode>\n"
                    "<RobotNode name='b'><Child name='a'/></RobotNode>\n</Robot>\n",
                3, "cycle");
}

TEST(RobotIoErrors, RootAsChildIsACycle)
{
    expectError(std::string(kHead) + "<RobotNode name='root'><Child name='a'/></RobotNode>\n"
                                     "<RobotNode name='a'><Child name='root'/></RobotNode>\n</Robot>\n",
                3, "cycle");
}

TEST(RobotIoErrors, TwoParents)
{
    expectError(std::string(kHead) +
                    "<RobotNode name='root'><Child name='a'/><Child name='c'/></RobotNode>\n"
                    "<RobotNode name='a'/>\n<RobotNode name='b'/>\n<RobotNode name='c'>\n<Child name='a'/>\n"
                    "</RobotNode>\n</Robot>\n",
                6, "has two parents");
}

TEST(RobotIoErrors, NodeWithoutParent)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<RobotNode name='orphan'/>\n</Robot>\n", 3,
                "Node without parent: <orphan>");
}

TEST(RobotIoErrors, MissingRootNodeAttribute)
{
    expectError("<Robot Type='T'>\n<RobotNode name='root'/>\n</Robot>\n", 1, "needs attribute 'RootNode'");
}

TEST(RobotIoErrors, RootNodeThatDoesNotExist)
{
    expectError("<Robot Type='T' RootNode='base'>\n<RobotNode name='root'/>\n</Robot>\n", 1,
                "Could not find root node <base>");
}

TEST(RobotIoErrors, MissingRobotTag)
{
    expectError("<Robots>\n</Robots>\n", 1, "No <Robot> tag");
}

TEST(RobotIoErrors, MissingImportedFile)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<ChildFromRobot>\n<File>missing.xml</File>\n"
                                     "</ChildFromRobot>\n</RobotNode>\n</Robot>\n",
                4, "does not exist");
}

TEST(RobotIoErrors, BadNumbers)
{
    for (const char* bad : {"abc", "nan", "NaN", "inf", "-inf", "1e999"})
        expectError(std::string(kHead) + "<RobotNode name='root'>\n<Transform>\n<Translation x='" + bad +
                        "' y='0' z='0'/>\n</Transform>\n</RobotNode>\n</Robot>\n",
                    4, "attribute 'x' of <Translation>");
}

TEST(RobotIoErrors, TrailingGarbageIsReadLikeSimox)
{
    TempDir dir;
    const std::string file = dir.write("robot.xml", std::string(kHead) +
                                                        "<RobotNode name='root'><Transform><Translation x='10abc' "
                                                        "y='0' z='0'/></Transform></RobotNode></Robot>");
    const auto model = simox::test::loadQuietly(file);
    simox::model::RobotData data(*model);
    EXPECT_DOUBLE_EQ(data.globalPose(0).translation().x(), 10.0);
}

TEST(RobotIoErrors, DhInsideJointIsDeprecated)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Joint type='revolute'>\n<Axis x='0' y='0' z='1'/>\n"
                                     "<DH a='1' d='0' theta='0' alpha='0' units='degree'/>\n</Joint>\n</RobotNode>\n"
                                     "</Robot>\n",
                5, "DEPRECATED");
}

TEST(RobotIoErrors, MissingUnitWhereRequired)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Joint type='revolute'>\n<Limits lo='0' hi='1'/>\n"
                                     "</Joint>\n</RobotNode>\n</Robot>\n",
                4, "missing a unit/units attribute");
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Transform>\n<rpy roll='0' pitch='0' yaw='1'/>\n"
                                     "</Transform>\n</RobotNode>\n</Robot>\n",
                4, "missing a unit/units attribute");
}

TEST(RobotIoErrors, WrongUnitKind)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Physics>\n<Mass value='1' units='mm'/>\n"
                                     "</Physics>\n</RobotNode>\n</Robot>\n",
                4, "expecting a weight unit");
}

TEST(RobotIoErrors, UnknownTags)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<Banana/>\n</Robot>\n", 3,
                "XML node of type <Banana> is not supported");
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Banana/>\n</RobotNode>\n</Robot>\n", 3,
                "XML definition <Banana> not supported in RobotNode <root>");
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Joint type='revolute'>\n<Banana/>\n</Joint>\n"
                                     "</RobotNode>\n</Robot>\n",
                4, "not supported in <Joint>");
}

TEST(RobotIoErrors, UnknownAttributeOnRobotNode)
{
    expectError(std::string(kHead) + "<RobotNode name='root'\n  colour='red'/>\n</Robot>\n", 3,
                "unknown attribute 'colour'");
}

TEST(RobotIoErrors, UnknownJointType)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Joint type='universal'/>\n</RobotNode>\n</Robot>\n",
                3, "RobotNode of type 'universal' nyi");
}

TEST(RobotIoErrors, PrismaticWithoutDirection)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Joint type='prismatic'>\n"
                                     "<Limits lo='0' hi='1' units='mm'/>\n</Joint>\n</RobotNode>\n</Robot>\n",
                3, "expecting 'TranslationDirection' tag");
}

TEST(RobotIoErrors, DuplicateNodeName)
{
    expectError(std::string(kHead) + "<RobotNode name='root'/>\n<RobotNode name='root'/>\n</Robot>\n", 3,
                "At least two RobotNodes with name <root>");
}

TEST(RobotIoErrors, PrimitiveWithoutDimension)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Visualization>\n<Primitives>\n"
                                     "<Box width='1' height='2'/>\n</Primitives>\n</Visualization>\n</RobotNode>\n"
                                     "</Robot>\n",
                5, "missing attribute 'depth'");
}

TEST(RobotIoErrors, FileAndPrimitivesTogether)
{
    expectError(std::string(kHead) + "<RobotNode name='root'>\n<Visualization>\n<File>a.stl</File>\n<Primitives>\n"
                                     "<Box width='1' height='2' depth='3'/>\n</Primitives>\n</Visualization>\n"
                                     "</RobotNode>\n</Robot>\n",
                5, "Multiple visualization sources");
}

TEST(RobotIoErrors, MissingFileIsNotARobot)
{
    try
    {
        simox::test::loadQuietly("/nonexistent/robot.xml");
        ADD_FAILURE() << "no exception";
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"), std::string::npos) << e.what();
    }
}

TEST(RobotIoErrors, MissingMeshWarnsNamingNodeAndFileUnlessStrict)
{
    TempDir dir;
    const std::string file = dir.write("robot.xml", std::string(kHead) +
                                                        "<RobotNode name='root'>\n<Visualization>\n"
                                                        "<File type='inventor'>nothing.stl</File>\n</Visualization>\n"
                                                        "</RobotNode>\n</Robot>\n");
    std::vector<simox::Warning> warnings;
    const auto model = simox::test::loadQuietly(file, &warnings);
    ASSERT_TRUE(model);
    EXPECT_FALSE(model->node(0).visualization.hasMesh());
    bool named = false;
    for (const simox::Warning& w : warnings)
        named |= w.message.find("RobotNode <root>") != std::string::npos &&
                 w.message.find("nothing.stl") != std::string::npos;
    EXPECT_TRUE(named) << "no warning naming node and file";

    VirtualRobot::RobotIO::LoadOptions strict;
    strict.strict = true;
    strict.warnings = simox::collectingWarningSink(warnings);
    EXPECT_THROW(VirtualRobot::RobotIO::loadRobotModel(file, strict), VirtualRobotException);
}

} // namespace

namespace
{
TEST(RobotIoErrors, StrictMeshLoadingIsAConfigKey)
{
    simox::plugin::Config config;
    config.mergeText("[mesh-loader]\nstrict = true\n", "strict.toml");
    ASSERT_NE(config.find("mesh-loader.strict"), nullptr);
    EXPECT_TRUE(std::get<bool>(config.find("mesh-loader.strict")->value));
    try
    {
        config.mergeText("[mesh-loader]\n\nstrict = \"yes\"\n", "bad.toml");
        ADD_FAILURE() << "no exception";
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_EQ(std::string(e.what()).rfind("bad.toml:3: mesh-loader.strict: expected a boolean", 0), 0u)
            << e.what();
    }
}
} // namespace
