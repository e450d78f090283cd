// Hand-computed poses: the manual's examples 3.1.1-3.1.10, the spec's reference values, the
// shared Joint3DH robot and the project's demo robot (tests/data/*/expected*.json).

#include "robot_test_support.hpp"
#include "shared_data.hpp"

#include <simox/core/exception.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

namespace
{
using nlohmann::json;
using namespace simox;

json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot read " << path;
    return json::parse(in);
}

// Checks every case of one file: joints set by name (clamped as Simox does), then positions,
// rotations, joint values after clamping and sensor positions against the expected values.
void checkCases(const std::string& file, const json& cases)
{
    SCOPED_TRACE(file);
    const auto model = test::loadQuietly(file);
    ASSERT_TRUE(model);
    for (const json& c : cases)
    {
        SCOPED_TRACE("case " + c.at("name").get<std::string>());
        model::RobotData data(*model);
        for (const auto& [name, value] : c.at("config").items())
            model::setJointValue(*model, data, test::nodeOrFail(*model, name), value.get<double>());
        for (const auto& [name, position] : c.at("nodes").items())
        {
            const Eigen::Vector3d expected(position[0].get<double>(), position[1].get<double>(),
                                           position[2].get<double>());
            const model::NodeIndex i = test::nodeOrFail(*model, name);
            EXPECT_LT((data.globalPose(i).translation() - expected).norm(), 1e-3)
                << name << " at " << data.globalPose(i).translation().transpose() << ", expected "
                << expected.transpose();
        }
        if (c.contains("R"))
            for (const auto& [name, rows] : c.at("R").items())
            {
                Eigen::Matrix3d expected;
                for (int r = 0; r < 3; ++r)
                    for (int k = 0; k < 3; ++k)
                        expected(r, k) = rows[r][k].get<double>();
                const model::NodeIndex i = test::nodeOrFail(*model, name);
                EXPECT_LT((data.globalPose(i).linear() - expected).cwiseAbs().maxCoeff(), 1e-5)
                    << name << " rotation\n"
                    << data.globalPose(i).linear() << "\nexpected\n"
                    << expected;
            }
        if (c.contains("joint_values"))
        {
            for (const auto& [name, value] : c.at("joint_values").items())
            {
                EXPECT_NEAR(model::jointValue(*model, data, test::nodeOrFail(*model, name)), value.get<double>(),
                            1e-6)
                    << name;
            }
        }
        if (c.contains("sensors"))
            for (const auto& [name, position] : c.at("sensors").items())
            {
                const auto& sensors = model->sensors();
                auto it = std::find_if(sensors.begin(), sensors.end(), [&](const auto& s) { return s.name == name; });
                ASSERT_NE(it, sensors.end()) << "no sensor " << name;
                const Eigen::Vector3d p = (data.globalPose(it->node) * it->localTransform).translation();
                const Eigen::Vector3d expected(position[0].get<double>(), position[1].get<double>(),
                                               position[2].get<double>());
                EXPECT_LT((p - expected).norm(), 1e-3) << "sensor " << name << " at " << p.transpose();
            }
    }
}

TEST(RobotIoPoses, ManualExamplesAndSpecReferenceValues)
{
    const json all = readJson(test::testDataDir() / "manual" / "expected_poses.json");
    ASSERT_GE(all.size(), 10u);
    for (const auto& [file, cases] : all.items())
        checkCases((test::testDataDir() / "manual" / file).string(), cases);
}

TEST(RobotIoPoses, SharedJoint3DH)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/examples/SimpleRobot/Joint3DH.xml");
    const json all = readJson(test::testDataDir() / "manual" / "expected_shared.json");
    for (const auto& [file, cases] : all.items())
        checkCases(test::sharedPath(file).string(), cases);
}

TEST(RobotIoPoses, DemoRobot)
{
    const json all = readJson(test::testDataDir() / "demo_expected.json");
    for (const auto& [file, cases] : all.at("poses").items())
    {
        if (file.find("scenes/") != std::string::npos)
            continue; // checked by the scene tests
        checkCases((test::projectDataDir() / ".." / file).lexically_normal().string(), cases);
    }
}

TEST(RobotIoPoses, DemoRobotStructure)
{
    const json all = readJson(test::testDataDir() / "demo_expected.json");
    for (const auto& [file, s] : all.at("structure").items())
    {
        if (file.find("scenes/") != std::string::npos)
            continue; // checked by the scene tests
        SCOPED_TRACE(file);
        const auto model = test::loadQuietly((test::projectDataDir() / ".." / file).lexically_normal().string());
        EXPECT_EQ(model->type(), s.at("type").get<std::string>());
        EXPECT_EQ(model->name(), s.at("name").get<std::string>());
        EXPECT_EQ(model->node(model->root()).name, s.at("root").get<std::string>());
        EXPECT_EQ(model->numberOfNodes(), s.at("nodes").get<std::size_t>());
        EXPECT_EQ(model->nq(), s.at("joints").get<int>());
        for (const auto& [setName, nodes] : s.at("node_sets").items())
        {
            const model::NodeSetSpec* set = model->findNodeSet(setName);
            ASSERT_NE(set, nullptr) << setName;
            ASSERT_EQ(set->nodes.size(), nodes.size()) << setName;
            for (std::size_t i = 0; i < nodes.size(); ++i)
            {
                EXPECT_EQ(model->node(set->nodes[i]).name, nodes[i].get<std::string>()) << setName << " keeps file order";
            }
        }
        EXPECT_EQ(model->endEffectors().size(), s.at("end_effectors").size());
        for (const json& eef : s.at("end_effectors"))
        {
            const std::string name = eef.is_string() ? eef.get<std::string>() : eef.at("name").get<std::string>();
            EXPECT_NE(model->findEndEffector(name), nullptr) << name;
        }
    }
}

TEST(RobotIoPoses, JointsAreSortedInPreorderAndSubtreesAreContiguous)
{
    const auto model = test::loadQuietly((test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    for (model::NodeIndex i = 0; i < static_cast<model::NodeIndex>(model->numberOfNodes()); ++i)
    {
        const model::Node& n = model->node(i);
        if (n.parent != model::kNoIndex)
        {
            EXPECT_LT(n.parent, i);
        }
        for (model::NodeIndex c : n.children)
        {
            EXPECT_TRUE(model->isAncestorOrSelf(i, c));
            EXPECT_LE(model->node(c).subtreeEnd, n.subtreeEnd);
        }
    }
}

TEST(RobotIoPoses, ChangingOneJointMovesOnlyItsSubtree)
{
    const auto model = test::loadQuietly((test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    model::RobotData data(*model);
    const model::RobotData before = data;
    const model::NodeIndex joint4 = model->findNode("Joint4");
    model::setJointValue(*model, data, joint4, 0.7);
    for (model::NodeIndex i = 0; i < static_cast<model::NodeIndex>(model->numberOfNodes()); ++i)
    {
        const bool inSubtree = model->isAncestorOrSelf(joint4, i);
        const double moved = test::difference(before.globalPose(i), data.globalPose(i)).rotation;
        if (!inSubtree)
        {
            EXPECT_EQ(moved, 0.0) << model->node(i).name;
        }
        else
        {
            EXPECT_NEAR(moved, 0.7, 1e-9) << model->node(i).name;
        }
    }
    // An incremental update equals a full recomputation.
    model::RobotData full = data;
    model::forwardKinematics(*model, full);
    for (std::size_t i = 0; i < model->numberOfNodes(); ++i)
    {
        EXPECT_TRUE(full.globalPoses[i].isApprox(data.globalPoses[i], 1e-12));
    }
}

} // namespace

namespace
{
// setJointValues (one update of the covering subtree) equals setting the joints one by one, for a
// chain (the fast path) and for a set spanning two branches (the general path).
TEST(RobotIoPoses, SettingSeveralJointsEqualsSettingThemOneByOne)
{
    const auto model = simox::test::loadQuietly((simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    for (const char* setName : {"Arm", "Hand", "ArmHand"})
    {
        const simox::model::NodeSetSpec* set = model->findNodeSet(setName);
        ASSERT_NE(set, nullptr) << setName;
        Eigen::VectorXd values(static_cast<Eigen::Index>(set->nodes.size()));
        for (Eigen::Index i = 0; i < values.size(); ++i)
            values[i] = 0.3 + 0.1 * static_cast<double>(i);
        simox::model::RobotData batch(*model), single(*model);
        simox::model::setJointValues(*model, batch, set->nodes, values);
        for (std::size_t i = 0; i < set->nodes.size(); ++i)
            simox::model::setJointValue(*model, single, set->nodes[i], values[static_cast<Eigen::Index>(i)]);
        for (std::size_t n = 0; n < model->numberOfNodes(); ++n)
        {
            EXPECT_TRUE(batch.globalPoses[n].isApprox(single.globalPoses[n], 1e-12)) << setName << " " << n;
        }
        EXPECT_TRUE(batch.q.isApprox(single.q)) << setName;
    }
}
} // namespace

namespace
{
TEST(RobotIoPoses, NaNJointValuesAreRefusedAndLeaveTheDataUnchanged)
{
    const auto model = simox::test::loadQuietly((simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    simox::model::RobotData data(*model);
    const simox::model::RobotData before = data;
    const simox::model::NodeIndex joint2 = model->findNode("Joint2");
    EXPECT_THROW(simox::model::setJointValue(*model, data, joint2, std::nan("")), simox::Exception);
    const simox::model::NodeSetSpec* arm = model->findNodeSet("Arm");
    Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(arm->nodes.size()));
    values[0] = std::nan("");
    EXPECT_THROW(simox::model::setJointValues(*model, data, arm->nodes, values), simox::Exception);
    EXPECT_TRUE(data.q.isApprox(before.q));
    for (std::size_t n = 0; n < model->numberOfNodes(); ++n)
    {
        EXPECT_TRUE(data.globalPoses[n].isApprox(before.globalPoses[n])) << n;
    }
    // Infinity clamps to the limit, as any value beyond it does.
    simox::model::setJointValue(*model, data, joint2, std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(simox::model::jointValue(*model, data, joint2), model->node(joint2).joint.limits.hi);
}
} // namespace
