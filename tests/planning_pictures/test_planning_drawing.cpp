// The engine's drawing of planning results (simox/visualization/planning_drawing.hpp) on a planar
// two-link arm whose TCP is known by hand: p(q) = (300 cos q1 + 200 cos(q1 + q2),
// 300 sin q1 + 200 sin(q1 + q2), 0).
#include <simox/core/exception.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/visualization/planning_drawing.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace simox;
using namespace simox::visualization;

namespace
{

const char* kPlanarArm = R"(<Robot Type="PlanarArm" RootNode="Base">
  <RobotNode name="Base"><Child name="Joint1"/></RobotNode>
  <RobotNode name="Joint1">
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-170" hi="170" units="degree"/></Joint>
    <Visualization><Primitives><Box width="300" height="20" depth="20"/></Primitives></Visualization>
    <Child name="Joint2"/>
  </RobotNode>
  <RobotNode name="Joint2">
    <Transform><Translation x="300" y="0" z="0"/></Transform>
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-170" hi="170" units="degree"/></Joint>
    <Visualization><Primitives><Box width="200" height="20" depth="20"/></Primitives></Visualization>
    <Child name="TCP"/>
  </RobotNode>
  <RobotNode name="TCP"><Transform><Translation x="200" y="0" z="0"/></Transform></RobotNode>
</Robot>)";

struct PlanarArm
{
    std::shared_ptr<const model::RobotModel> model;
    model::RobotData reference;
    std::vector<model::NodeIndex> joints;
    model::NodeIndex tcp = model::kNoIndex;

    PlanarArm()
    {
        model = io::loadRobotModelFromString(kPlanarArm, ".", io::LoadOptions{});
        reference = model::RobotData(*model);
        joints = {model->findNode("Joint1"), model->findNode("Joint2")};
        tcp = model->findNode("TCP");
    }
};

Eigen::Vector3d handTcp(double q1, double q2)
{
    return {300.0 * std::cos(q1) + 200.0 * std::cos(q1 + q2),
            300.0 * std::sin(q1) + 200.0 * std::sin(q1 + q2), 0.0};
}

planning::State state(double q1, double q2) { return (planning::State(2) << q1, q2).finished(); }

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-9)
{
    EXPECT_LT((actual - expected).norm(), tolerance) << "got " << actual.transpose() << ", expected "
                                                     << expected.transpose();
}

} // namespace

TEST(PlanningDrawing, TcpPoseIsTheForwardKinematicsOfTheState)
{
    const PlanarArm arm;
    model::RobotData work = arm.reference;
    for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, {0.5, -0.3}, {-1.2, 2.0}, {2.9, 0.1}})
        expectNear(tcpPoseAt(*arm.model, work, arm.joints, arm.tcp, state(q1, q2)).translation(),
                   handTcp(q1, q2));
    EXPECT_THROW(tcpPoseAt(*arm.model, work, arm.joints, arm.tcp, planning::State(3)), Exception);
    EXPECT_THROW(tcpPoseAt(*arm.model, work, arm.joints, 99, state(0, 0)), Exception);
}

TEST(PlanningDrawing, TraceAtThePathsStatesAndDensifiedFollowsTheTcp)
{
    const PlanarArm arm;
    const planning::Path path{state(0, 0), state(0.5, 0.2), state(1.0, -0.4)};
    const std::vector<Eigen::Vector3d> coarse =
        tcpTrace(*arm.model, arm.reference, arm.joints, arm.tcp, path, 0.0);
    ASSERT_EQ(coarse.size(), 3u);
    for (std::size_t i = 0; i < path.size(); ++i)
        expectNear(coarse[i], handTcp(path[i][0], path[i][1]));

    // Densified: every joint-space step at most 0.05, each point the FK of the interpolated state,
    // so the trace bends with the arm (not a straight TCP segment).
    const std::vector<Eigen::Vector3d> dense =
        tcpTrace(*arm.model, arm.reference, arm.joints, arm.tcp, path, 0.05);
    // Segment lengths 0.5385 and 0.7810 rad: ceil / 0.05 = 11 and 16 steps.
    ASSERT_EQ(dense.size(), 1u + 11u + 16u);
    expectNear(dense.front(), handTcp(0, 0));
    expectNear(dense[11], handTcp(0.5, 0.2));
    expectNear(dense.back(), handTcp(1.0, -0.4));
    for (int k = 0; k <= 11; ++k)
    {
        const double t = k / 11.0;
        expectNear(dense[static_cast<std::size_t>(k)], handTcp(0.5 * t, 0.2 * t), 1e-6);
    }
    EXPECT_TRUE(tcpTrace(*arm.model, arm.reference, arm.joints, arm.tcp, {}, 0.05).empty());
}

TEST(PlanningDrawing, AddTcpTraceDrawsAStripAndNodeSpheres)
{
    const PlanarArm arm;
    const planning::Path path{state(0, 0), state(0.3, 0.3)};
    DrawList list;
    PathStyle style;
    style.maxStep = 0.0;
    style.nodeRadius = 7.0;
    style.lineColor = {0.1f, 0.2f, 0.3f, 1.0f};
    addTcpTrace(list, *arm.model, arm.reference, arm.joints, arm.tcp, path, style);
    ASSERT_EQ(list.lines.size(), 1u);
    EXPECT_TRUE(list.lines[0].strip);
    EXPECT_FLOAT_EQ(list.lines[0].color.b, 0.3f);
    ASSERT_EQ(list.lines[0].points.size(), 2u);
    ASSERT_EQ(list.points.size(), 2u);
    expectNear(list.points[1].position, handTcp(0.3, 0.3));
    EXPECT_DOUBLE_EQ(list.points[1].radius, 7.0);
    EXPECT_TRUE(list.meshes.empty());
}

TEST(PlanningDrawing, GhostsAreTheRobotAtEvenFractionsInTheGhostColour)
{
    const PlanarArm arm;
    const planning::Path path{state(0, 0), state(1.0, 0), state(1.0, 1.0)};
    const std::vector<planning::State> states = ghostStates(*arm.model, arm.joints, path, 3);
    ASSERT_EQ(states.size(), 3u);
    EXPECT_EQ(states[0], path[0]);
    EXPECT_EQ(states[2], path[2]);
    EXPECT_LT((states[1] - path[1]).norm(), 1e-12); // half of a path of two unit segments
    ASSERT_EQ(ghostStates(*arm.model, arm.joints, path, 1).size(), 1u);
    EXPECT_EQ(ghostStates(*arm.model, arm.joints, path, 1)[0], path[2]);
    EXPECT_TRUE(ghostStates(*arm.model, arm.joints, path, 0).empty());

    DrawList list;
    GhostStyle style;
    addGhosts(list, *arm.model, arm.reference, arm.joints, path, 3, style);
    // Two links with geometry per ghost.
    ASSERT_EQ(list.meshes.size(), 6u);
    EXPECT_TRUE(list.frames.empty());
    const model::NodeIndex link2 = arm.joints[1];
    for (std::size_t k = 0; k < 3; ++k)
    {
        const MeshItem& second = list.meshes[2 * k + 1];
        EXPECT_EQ(second.name, "PlanarArm#" + std::to_string(k) + "/Joint2");
        ASSERT_TRUE(second.color.has_value());
        EXPECT_FLOAT_EQ(second.color->a, k == 2 ? style.lastColor.a : style.color.a);
        model::RobotData expected = arm.reference;
        model::setJointValues(*arm.model, expected, arm.joints, states[k]);
        EXPECT_LT((second.pose.matrix() - expected.globalPose(link2).matrix()).norm(), 1e-9);
    }
    // The reference is not changed.
    EXPECT_EQ(arm.reference.q, model::RobotData(*arm.model).q);
}

TEST(PlanningDrawing, TreeEdgesAreParentToChildTcpSegmentsPerTree)
{
    const PlanarArm arm;
    planning::PlannerData data;
    auto vertex = [&](double q1, double q2, long parent, int tree) {
        data.vertices.push_back({state(q1, q2), parent, tree});
    };
    vertex(0, 0, -1, 0);       // 0: start root
    vertex(0.2, 0, 0, 0);      // 1
    vertex(0.4, 0.1, 1, 0);    // 2
    vertex(0.2, -0.3, 0, 0);   // 3
    vertex(1.5, 1.0, -1, 1);   // 4: goal root
    vertex(1.3, 0.8, 4, 1);    // 5
    vertex(-0.5, 0.5, -1, 1);  // 6: a second goal root

    DrawList list;
    TreeStyle style;
    style.lineColors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
    style.nodeRadius = 3.0;
    const TreeDrawing drawing =
        addPlannerTree(list, *arm.model, arm.reference, arm.joints, arm.tcp, data, style);
    EXPECT_EQ(drawing.vertices, 7u);
    EXPECT_EQ(drawing.edges, 7u - 3u); // vertices - roots
    ASSERT_EQ(list.lines.size(), 2u);
    EXPECT_FALSE(list.lines[0].strip);
    ASSERT_EQ(list.lines[0].points.size(), 2u * 3u);
    ASSERT_EQ(list.lines[1].points.size(), 2u * 1u);
    EXPECT_FLOAT_EQ(list.lines[1].color.b, 1.0f);
    // Edge 2 of tree 0: parent 1 -> child 2.
    expectNear(list.lines[0].points[2], handTcp(0.2, 0));
    expectNear(list.lines[0].points[3], handTcp(0.4, 0.1));
    expectNear(list.lines[1].points[0], handTcp(1.5, 1.0));
    expectNear(list.lines[1].points[1], handTcp(1.3, 0.8));
    ASSERT_EQ(list.points.size(), 7u);
    expectNear(list.points[6].position, handTcp(-0.5, 0.5));

    DrawList goalOnly;
    const TreeDrawing goal =
        addPlannerTree(goalOnly, *arm.model, arm.reference, arm.joints, arm.tcp, data, {}, 1);
    EXPECT_EQ(goal.vertices, 3u);
    EXPECT_EQ(goal.edges, 1u);
    ASSERT_EQ(goalOnly.lines.size(), 1u);
    EXPECT_TRUE(goalOnly.points.empty());

    data.vertices.push_back({state(0, 0), 42, 0});
    DrawList bad;
    EXPECT_THROW(addPlannerTree(bad, *arm.model, arm.reference, arm.joints, arm.tcp, data), Exception);
}

TEST(PlanningDrawing, ConfigurationMarkerSitsAtTheTcp)
{
    const PlanarArm arm;
    DrawList list;
    addConfigurationMarker(list, *arm.model, arm.reference, arm.joints, arm.tcp, state(0.7, -1.1),
                           {0, 1, 0, 1}, 12.0);
    ASSERT_EQ(list.points.size(), 1u);
    expectNear(list.points[0].position, handTcp(0.7, -1.1));
    EXPECT_DOUBLE_EQ(list.points[0].radius, 12.0);
    EXPECT_FLOAT_EQ(list.points[0].color.g, 1.0f);
}
