// Save then load keeps every node's global pose (1e-4 mm, 1e-6 rad) at random configurations,
// for the demo robot, the manual fixtures and every robot of ../shared/data/simox.

#include "robot_test_support.hpp"
#include "shared_data.hpp"

#include <VirtualRobot/Robot.h>

#include <random>

namespace
{
namespace fs = std::filesystem;
using namespace simox;

void expectRoundTrip(const std::string& file, int configurations)
{
    SCOPED_TRACE(file);
    const auto model = test::loadQuietly(file, nullptr, VirtualRobot::RobotIO::eStructure);
    std::mt19937 rng(4242);
    const fs::path out = fs::temp_directory_path() / ("simox_round_trip_" + std::to_string(::getpid()) + ".xml");
    for (int k = 0; k < configurations; ++k)
    {
        VirtualRobot::RobotPtr robot = VirtualRobot::Robot::create(model);
        model::RobotData& data = robot->data();
        for (int j = 0; j < model->nq(); ++j)
        {
            const model::NodeIndex n = model->jointNodes()[static_cast<std::size_t>(j)];
            const model::JointLimits& l = model->node(n).joint.limits;
            model::setJointValue(*model, data, n, std::uniform_real_distribution<double>(l.lo, l.hi)(rng));
        }
        ASSERT_TRUE(VirtualRobot::RobotIO::saveXML(robot, out.filename().string(), out.parent_path().string()));
        const auto reloaded = test::loadQuietly(out.string(), nullptr, VirtualRobot::RobotIO::eStructure);
        ASSERT_EQ(reloaded->numberOfNodes(), model->numberOfNodes());
        ASSERT_EQ(reloaded->nq(), model->nq());
        EXPECT_EQ(reloaded->type(), model->type());
        EXPECT_EQ(reloaded->nodeSets().size(), model->nodeSets().size());
        EXPECT_EQ(reloaded->endEffectors().size(), model->endEffectors().size());
        EXPECT_EQ(reloaded->sensors().size(), model->sensors().size());
        const model::RobotData again(*reloaded);
        for (model::NodeIndex i = 0; i < static_cast<model::NodeIndex>(model->numberOfNodes()); ++i)
        {
            const std::string& name = model->node(i).name;
            const model::NodeIndex r = reloaded->findNode(name);
            ASSERT_NE(r, model::kNoIndex) << name;
            const test::PoseDifference d = test::difference(data.globalPose(i), again.globalPose(r));
            EXPECT_LT(d.translation, 1e-4) << name;
            EXPECT_LT(d.rotation, 1e-6) << name;
            const model::Joint& a = model->node(i).joint;
            const model::Joint& b = reloaded->node(r).joint;
            EXPECT_EQ(a.type, b.type) << name;
            EXPECT_DOUBLE_EQ(a.limits.lo, b.limits.lo) << name;
            EXPECT_DOUBLE_EQ(a.limits.hi, b.limits.hi) << name;
            EXPECT_EQ(a.limits.limitless, b.limits.limitless) << name;
            EXPECT_DOUBLE_EQ(model->node(i).physics.massKg, reloaded->node(r).physics.massKg) << name;
        }
        for (const model::NodeSetSpec& s : model->nodeSets())
        {
            const model::NodeSetSpec* t = reloaded->findNodeSet(s.name);
            ASSERT_NE(t, nullptr) << s.name;
            ASSERT_EQ(t->nodes.size(), s.nodes.size());
            for (std::size_t n = 0; n < s.nodes.size(); ++n)
            {
                EXPECT_EQ(reloaded->node(t->nodes[n]).name, model->node(s.nodes[n]).name);
            }
            EXPECT_EQ(reloaded->node(t->tcp).name, model->node(s.tcp).name);
            EXPECT_EQ(reloaded->node(t->kinematicRoot).name, model->node(s.kinematicRoot).name);
        }
    }
    fs::remove(out);
}

TEST(RobotIoRoundTrip, DemoRobot)
{
    expectRoundTrip((test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string(), 20);
}

TEST(RobotIoRoundTrip, ManualFixtures)
{
    for (const auto& e : fs::directory_iterator(test::testDataDir() / "manual"))
        if (e.path().extension() == ".xml")
            expectRoundTrip(e.path().string(), 5);
}

TEST(RobotIoRoundTrip, SharedRobots)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots");
    for (const auto& e : fs::recursive_directory_iterator(test::sharedPath("data/simox/robots")))
        if (e.is_regular_file() && e.path().extension() == ".xml")
            expectRoundTrip(e.path().string(), 20);
}

TEST(RobotIoRoundTrip, PrimitivesKeepTheirPlacement)
{
    const auto model = test::loadQuietly((test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    VirtualRobot::RobotPtr robot = VirtualRobot::Robot::create(model);
    const fs::path out = fs::temp_directory_path() / ("simox_prims_" + std::to_string(::getpid()) + ".xml");
    ASSERT_TRUE(VirtualRobot::RobotIO::saveXML(robot, out.filename().string(), out.parent_path().string()));
    const auto reloaded = test::loadQuietly(out.string());
    fs::remove(out);
    for (const model::Node& n : model->nodes())
    {
        const model::Node& m = reloaded->node(reloaded->findNode(n.name));
        ASSERT_EQ(n.visualization.primitives.size(), m.visualization.primitives.size()) << n.name;
        for (std::size_t p = 0; p < n.visualization.primitives.size(); ++p)
        {
            EXPECT_TRUE(n.visualization.primitives[p].pose.isApprox(m.visualization.primitives[p].pose, 1e-9)) << n.name;
        }
        ASSERT_EQ(n.collision.hasMesh(), m.collision.hasMesh()) << n.name;
        if (n.collision.hasMesh())
        {
            EXPECT_EQ(n.collision.mesh->numberOfTriangles(), m.collision.mesh->numberOfTriangles()) << n.name;
        }
    }
}

} // namespace
