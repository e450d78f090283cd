// Multi-DoF joints through the file formats (issue 16): URDF floating and planar joints, MJCF
// ball joints, SRDF virtual and passive joints, and round trips through the Simox XML and URDF
// writers that keep every node pose.
#include "format_test_support.hpp"

#include <simox/io/model_reader.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/io/urdf_writer.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>
#include <simox/model/robot_data.hpp>

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace
{
namespace fs = std::filesystem;
using namespace simox;
using simox::test::sharedPath;

// base --floating--> body --planar (normal z)--> cart --revolute--> arm
const char* kFloatingUrdf = R"(<?xml version="1.0"?>
<robot name="floater">
  <link name="base"/>
  <link name="body"><visual><geometry><box size="0.2 0.1 0.1"/></geometry></visual></link>
  <link name="cart"/>
  <link name="arm"/>
  <joint name="float" type="floating">
    <parent link="base"/><child link="body"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <joint name="slide" type="planar">
    <parent link="body"/><child link="cart"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="turn" type="revolute">
    <parent link="cart"/><child link="arm"/>
    <origin xyz="0 0.2 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";

// Sets every joint of `model` from `reference`'s values by joint name (the node order may differ).
void copyConfiguration(const model::RobotModel& reference, const model::RobotData& from, const model::RobotModel& model,
                       model::RobotData& to)
{
    for (model::NodeIndex n : reference.jointNodes())
    {
        const model::Node& node = reference.node(n);
        const model::NodeIndex m = model.findNode(node.name);
        ASSERT_NE(m, model::kNoIndex) << node.name;
        ASSERT_EQ(model.node(m).joint.type, node.joint.type) << node.name;
        model::setJointConfiguration(model, to, m, from.q.segment(node.jointIndex, node.joint.nq()));
    }
}

void expectSamePoses(const model::RobotModel& a, const model::RobotModel& b)
{
    EXPECT_EQ(a.nq(), b.nq());
    EXPECT_EQ(a.nv(), b.nv());
    std::mt19937_64 random(4);
    model::RobotData da(a), db(b);
    double worst = 0.0;
    for (int k = 0; k < 100; ++k)
    {
        Eigen::VectorXd q;
        model::randomConfiguration(a, random, q);
        for (model::NodeIndex n : a.jointNodes()) // translations too, which the sampler leaves at 0
            if (a.node(n).joint.type == model::JointType::Free)
                q.segment<3>(a.node(n).jointIndex) = Eigen::Vector3d(k, -2.0 * k, 3.0 * k);
        da.q = q;
        model::forwardKinematics(a, da);
        copyConfiguration(a, da, b, db);
        for (model::NodeIndex n = 0; n < static_cast<model::NodeIndex>(a.numberOfNodes()); ++n)
        {
            const model::NodeIndex m = b.findNode(a.node(n).name);
            ASSERT_NE(m, model::kNoIndex) << a.node(n).name;
            worst = std::max(worst, (da.globalPose(n).matrix() - db.globalPose(m).matrix()).cwiseAbs().maxCoeff());
        }
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(MultiDofFormats, UrdfFloatingAndPlanarJoints)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "floater.urdf", kFloatingUrdf);
    const auto m = io::loadRobotModel(dir.path / "floater.urdf", {});
    EXPECT_EQ(m->numberOfJoints(), 3);
    EXPECT_EQ(m->nq(), 7 + 3 + 1);
    EXPECT_EQ(m->nv(), 6 + 3 + 1);
    const model::NodeIndex body = m->findNode("body"), cart = m->findNode("cart");
    EXPECT_EQ(m->node(body).joint.type, model::JointType::Free);
    EXPECT_EQ(m->findNode("float"), body); // found by its joint's name too
    EXPECT_EQ(m->node(cart).joint.type, model::JointType::Planar);
    // By hand: body = T(0,0,500) T(t) R; cart = body T(100,0,0) Rz(0.3) T(x, y, 0) Rz(angle).
    model::RobotData data(*m);
    const Eigen::Quaterniond r(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
    Eigen::VectorXd free(7), planar(3);
    free << 10, 20, 30, r.w(), r.x(), r.y(), r.z();
    planar << 5, -7, 0.25;
    model::setJointConfiguration(*m, data, body, free);
    model::setJointConfiguration(*m, data, cart, planar);
    const Eigen::Isometry3d bodyPose = Eigen::Translation3d(0, 0, 500) * Eigen::Translation3d(10, 20, 30) * r;
    const Eigen::Isometry3d cartPose = bodyPose * Eigen::Translation3d(100, 0, 0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                       Eigen::Translation3d(5, -7, 0) * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(data.globalPose(body).matrix().isApprox(bodyPose.matrix(), 1e-12));
    EXPECT_TRUE(data.globalPose(cart).matrix().isApprox(cartPose.matrix(), 1e-12));
}

TEST(MultiDofFormats, RoundTripsKeepEveryPose)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "floater.urdf", kFloatingUrdf);
    const auto original = io::loadRobotModel(dir.path / "floater.urdf", {});
    // URDF -> Simox XML -> model.
    simox::test::writeText(dir.path / "floater.xml", io::writeRobot(*original, model::RobotData(*original)));
    const auto viaSimox = io::loadRobotModel(dir.path / "floater.xml", {});
    expectSamePoses(*original, *viaSimox);
    // URDF -> URDF -> model, and the Simox XML one -> URDF -> model.
    simox::test::writeText(dir.path / "again.urdf", io::writeUrdf(*original, {}));
    expectSamePoses(*original, *io::loadRobotModel(dir.path / "again.urdf", {}));
    simox::test::writeText(dir.path / "third.urdf", io::writeUrdf(*viaSimox, {}));
    expectSamePoses(*original, *io::loadRobotModel(dir.path / "third.urdf", {}));
}

TEST(MultiDofFormats, MjcfBallJointAndItsUrdfRefusal)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "ball.xml", R"(<mujoco model="ball">
  <worldbody>
    <body name="upper" pos="0 0 1">
      <joint name="shoulder" type="ball" pos="0 0 0.1"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02"/>
      <body name="lower" pos="0 0 -0.3" zaxis="1 0 0"/>
    </body>
  </worldbody>
</mujoco>
)");
    const auto m = io::loadRobotModel(dir.path / "ball.xml", {});
    const model::NodeIndex shoulder = m->findNode("shoulder"), upper = m->findNode("upper"), lower = m->findNode("lower");
    ASSERT_NE(shoulder, model::kNoIndex);
    EXPECT_EQ(m->node(shoulder).joint.type, model::JointType::Spherical);
    EXPECT_EQ(m->nq(), 4);
    EXPECT_EQ(m->nv(), 3);
    // The ball turns the body about the joint's pos (0, 0, 1.1) m.
    model::RobotData data(*m);
    const Eigen::Quaterniond r(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
    model::setJointConfiguration(*m, data, shoulder, Eigen::Vector4d(r.w(), r.x(), r.y(), r.z()));
    const Eigen::Isometry3d expected = Eigen::Translation3d(0, 0, 1100) * r * Eigen::Translation3d(0, 0, -100);
    EXPECT_TRUE(data.globalPose(upper).matrix().isApprox(expected.matrix(), 1e-12)) << data.globalPose(upper).matrix();
    // zaxis (1, 0, 0): the smallest rotation taking z to x, a quarter turn about y.
    const Eigen::Matrix3d zToX = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_TRUE(m->node(lower).localTransform.linear().isApprox(zToX, 1e-12));
    // fromto: a cylinder of half-length 150 mm centred at (0, 0, -150) mm, plus the end spheres.
    ASSERT_EQ(m->node(upper).collision.primitives.size(), 3u);
    EXPECT_TRUE(m->node(upper).collision.primitives[0].pose.translation().isApprox(Eigen::Vector3d(0, 0, -150), 1e-12));
    // URDF has no ball joint: refused, naming the node.
    try
    {
        io::writeUrdf(*m, {});
        FAIL() << "a ball joint was written to URDF";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("shoulder"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("spherical"), std::string::npos) << e.what();
    }
    // Simox XML holds it (this project's addition): the round trip keeps every pose.
    simox::test::writeText(dir.path / "ball_simox.xml", io::writeRobot(*m, model::RobotData(*m)));
    expectSamePoses(*m, *io::loadRobotModel(dir.path / "ball_simox.xml", {}));
}

TEST(MultiDofFormats, SrdfVirtualAndPassiveJoints)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "r.urdf", R"(<robot name="r">
  <link name="root"/><link name="a"/><link name="b"/>
  <joint name="ja" type="revolute"><parent link="root"/><child link="a"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="jb" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
    simox::test::writeText(dir.path / "r.srdf", R"(<robot name="r">
  <virtual_joint name="world_joint" type="floating" parent_frame="world" child_link="root"/>
  <passive_joint name="jb"/>
  <group name="whole"><joint name="world_joint"/><joint name="ja"/><joint name="jb"/></group>
</robot>
)");
    const auto m = io::loadRobotModel(dir.path / "r.urdf", {});
    EXPECT_EQ(m->node(m->root()).joint.type, model::JointType::Free);
    EXPECT_EQ(m->findNode("world_joint"), m->root());
    EXPECT_EQ(m->nq(), 7 + 2);
    const model::NodeSetSpec* whole = m->findNodeSet("whole");
    ASSERT_NE(whole, nullptr);
    // The virtual joint's root and ja; jb is passive and not moved by the set.
    ASSERT_EQ(whole->nodes.size(), 2u);
    EXPECT_EQ(whole->nodes[0], m->root());
    EXPECT_EQ(m->node(whole->nodes[1]).name, "a");
    // A virtual joint of an unknown type: FILE:LINE.
    simox::test::writeText(dir.path / "r.srdf", "<robot name=\"r\">\n<virtual_joint name=\"v\" type=\"screw\" parent_frame=\"w\" child_link=\"root\"/>\n</robot>\n");
    const std::string error = simox::test::loadError(dir.path / "r.urdf");
    EXPECT_EQ(error.rfind((dir.path / "r.srdf").string() + ":2:", 0), 0u) << error;
    EXPECT_NE(error.find("expected fixed, floating or planar"), std::string::npos) << error;
}

TEST(MultiDofFormats, SrdfGroupStatesAreTheNodeSetsConfigurations)
{
    SIMOX_REQUIRE_SHARED("data/urdf/panda/robots/panda_description/urdf/panda.urdf");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto m = io::loadRobotModel(sharedPath("data/urdf/panda/robots/panda_description/urdf/panda.urdf"), o);
    const model::NodeSetSpec* set = m->findNodeSet("arm_and_hand");
    ASSERT_NE(set, nullptr);
    // panda.srdf: <group_state name="default" group="arm_and_hand">, the finger at 0.001 m, joint 2 at -0.785398.
    ASSERT_EQ(set->configurations.size(), 1u);
    const model::ConfigurationSpec& c = set->configurations[0];
    EXPECT_EQ(c.name, "default");
    std::map<std::string, double> values(c.values.begin(), c.values.end());
    EXPECT_DOUBLE_EQ(values.at("panda_leftfinger"), 1.0); // mm, the node of panda_finger_joint1
    EXPECT_DOUBLE_EQ(values.at("panda_link2"), -0.785398);
    EXPECT_TRUE(m->findNodeSet("arm")->configurations.empty());
}

TEST(MultiDofFormats, BadSimoxMultiDofJointsSayFileAndLine)
{
    simox::test::TempDir dir;
    const std::vector<std::tuple<std::string, std::string, int>> cases = {
        {"<Joint type=\"free\" initialValue=\"1\"/>", "'initialValue' is for revolute and prismatic joints", 3},
        {"<Joint type=\"planar\"/>", "expecting 'Axis' tag", 3},
        {"<Joint type=\"spherical\">\n<Limits lo=\"0\" hi=\"1\"/></Joint>", "expected <Axis>", 4},
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        const auto& [joint, expected, line] = cases[i];
        SCOPED_TRACE(joint);
        const fs::path file = dir.path / ("bad" + std::to_string(i) + ".xml");
        simox::test::writeText(file, "<Robot Type=\"T\" RootNode=\"A\">\n<RobotNode name=\"A\">\n" + joint +
                                         "\n</RobotNode>\n</Robot>\n");
        const std::string error = simox::test::loadError(file);
        EXPECT_NE(error.find(expected), std::string::npos) << error;
        EXPECT_EQ(error.rfind(file.string() + ":" + std::to_string(line) + ":", 0), 0u) << error;
    }
}

} // namespace
