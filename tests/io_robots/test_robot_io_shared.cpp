// Every robot file under ../shared/data/simox loads; node, joint, node-set and end-effector
// counts equal what the test counts in the file text itself (imports followed).

#include "robot_test_support.hpp"
#include "shared_data.hpp"
#include "xml_file_text.hpp"

#include <VirtualRobot/RuntimeEnvironment.h>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <regex>

namespace
{
namespace fs = std::filesystem;
using namespace simox;

std::size_t countMatches(const std::string& text, const std::regex& re)
{
    return static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), re),
                                                  std::sregex_iterator()));
}

struct TextCounts
{
    std::size_t nodes = 0, joints = 0, nodeSets = 0, endEffectors = 0;
};

// Counts from the file's text, adding the files it imports with <ChildFromRobot>.
TextCounts countInText(const fs::path& file)
{
    const auto icase = std::regex::icase | std::regex::ECMAScript;
    static const std::regex node(R"(<\s*(RobotNode|JointNode|TransformationNode|BodyNode|ModelNode)[\s>])", icase);
    static const std::regex joint(R"(<\s*Joint\s[^>]*type\s*=\s*["'](revolute|prismatic)["'])", icase);
    static const std::regex nodeSet(R"(<\s*(RobotNodeSet|ModelNodeSet)[\s>])", icase);
    static const std::regex eef(R"(<\s*Endeffector[\s>])", icase);
    static const std::regex import(R"(<\s*ChildFromRobot\s*>\s*<\s*File[^>]*>([^<]+)<)", icase);
    const std::string text = test::withoutComments(test::readText(file));
    TextCounts c{countMatches(text, node), countMatches(text, joint), countMatches(text, nodeSet),
                 countMatches(text, eef)};
    for (auto it = std::sregex_iterator(text.begin(), text.end(), import); it != std::sregex_iterator(); ++it)
    {
        const TextCounts sub = countInText(file.parent_path() / (*it)[1].str());
        c.nodes += sub.nodes;
        c.joints += sub.joints;
        c.nodeSets += sub.nodeSets;
        c.endEffectors += sub.endEffectors;
    }
    return c;
}

std::vector<fs::path> sharedRobotFiles()
{
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(test::sharedPath("data/simox/robots")))
        if (e.is_regular_file() && e.path().extension() == ".xml")
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(RobotIoShared, EveryRobotLoadsWithTheCountsOfItsFile)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots");
    const std::vector<fs::path> files = sharedRobotFiles();
    ASSERT_GE(files.size(), 20u);
    for (const fs::path& file : files)
    {
        SCOPED_TRACE(file.string());
        std::shared_ptr<const model::RobotModel> model;
        try
        {
            model = test::loadQuietly(file.string(), nullptr, VirtualRobot::RobotIO::eStructure);
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << e.what();
            continue;
        }
        const TextCounts expected = countInText(file);
        EXPECT_EQ(model->numberOfNodes(), expected.nodes);
        EXPECT_EQ(static_cast<std::size_t>(model->nq()), expected.joints);
        EXPECT_EQ(model->nodeSets().size(), expected.nodeSets);
        EXPECT_EQ(model->endEffectors().size(), expected.endEffectors);
    }
}

TEST(RobotIoShared, ArmarIIIFullLoadHasItsChainsAndHands)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    std::vector<Warning> warnings;
    const auto model = test::loadQuietly(test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(), &warnings);
    const model::NodeSetSpec* arm = model->findNodeSet("TorsoRightArm");
    ASSERT_NE(arm, nullptr);
    EXPECT_EQ(model->node(arm->tcp).name, "TCP R");
    EXPECT_NE(model->findEndEffector("Hand R"), nullptr);
    EXPECT_NE(model->findEndEffector("Hand L"), nullptr);
    // Every joint value starts inside its limits.
    model::RobotData data(*model);
    for (int j = 0; j < model->nq(); ++j)
    {
        const model::Joint& joint = model->node(model->jointNodes()[static_cast<std::size_t>(j)]).joint;
        EXPECT_GE(data.q[j], joint.limits.lo - 1e-12);
        EXPECT_LE(data.q[j], joint.limits.hi + 1e-12);
    }
}

TEST(RobotIoShared, RobotsAreFoundThroughTheDataPathWithALeadingSlash)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    VirtualRobot::RuntimeEnvironment::addDataPath(test::sharedPath("data/simox").string());
    const auto model = test::loadQuietly("/robots/examples/SimpleRobot/Joint3DH.xml", nullptr,
                                         VirtualRobot::RobotIO::eStructure);
    ASSERT_TRUE(model);
    EXPECT_NE(model->findNode("EndPoint"), model::kNoIndex);
}

} // namespace

namespace
{
// Robots get their meshes through the mesh loaders: ArmarIII's .iv files need the coin plugin
// (built in this tree; the test environment points SIMOX_PLUGIN_PATH at it).
TEST(RobotIoShared, ArmarIIIFullLoadBuildsCollisionModelsAndBoxCentreCoM)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    const plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    SIMOX_REQUIRE_PLUGIN(registry, "mesh-loader", "coin", "needed for ArmarIII's .iv meshes");
    std::vector<Warning> warnings;
    const auto model = test::loadQuietly(test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(), &warnings);
    for (const Warning& w : warnings)
        ADD_FAILURE() << w.toString();

    // Every node whose file gives it a <CollisionModel> has triangles.
    std::size_t withCollision = 0;
    for (const model::Node& n : model->nodes())
    {
        if (!n.collision.present)
            continue;
        ++withCollision;
        EXPECT_TRUE(n.collision.hasMesh()) << n.name;
    }
    std::size_t declared = 0;
    for (const auto& e : fs::directory_iterator(test::sharedPath("data/simox/robots/ArmarIII")))
    {
        const std::string name = e.path().filename().string();
        if (name == "ArmarIII.xml" || name == "ArmarIII-Head.xml" || name.rfind("ArmarIII-Right", 0) == 0 ||
            name.rfind("ArmarIII-Left", 0) == 0)
        {
            static const std::regex tag(R"(<\s*CollisionModel[\s>])", std::regex::icase);
            declared += countMatches(test::withoutComments(test::readText(e.path())), tag);
        }
    }
    EXPECT_EQ(withCollision, declared);

    // CoM location="VisualizationBBoxCenter": the centre of the collision mesh's box.
    std::size_t checked = 0;
    for (const model::Node& n : model->nodes())
    {
        if (n.physics.comLocation != model::Physics::CoMLocation::VisualizationBBoxCenter || !n.collision.hasMesh())
            continue;
        Eigen::Vector3f lo = n.collision.mesh->vertices.front(), hi = lo;
        for (const Eigen::Vector3f& v : n.collision.mesh->vertices)
        {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        EXPECT_LT((n.physics.localCoM - ((lo + hi) * 0.5f).cast<double>()).norm(), 1e-3) << n.name;
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}
} // namespace
