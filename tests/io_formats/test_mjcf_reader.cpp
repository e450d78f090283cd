// The MJCF reader: the shared Allegro hand (bodies, joints, classes, meshdir, include), hand-made
// files for poses of several joints in one body, and bad files with FILE:LINE.
#include "format_test_support.hpp"

#include <simox/io/model_reader.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/robot_data.hpp>

#include <gtest/gtest.h>

namespace
{
namespace fs = std::filesystem;
using namespace simox;
using simox::test::sharedPath;
const char* kAllegro = "data/mjcf/wonik_allegro/wonik_allegro/right_hand.xml";
} // namespace

TEST(MjcfReader, WonikAllegroLoadsWithItsMeshes)
{
    SIMOX_REQUIRE_SHARED(kAllegro);
    const fs::path file = sharedPath(kAllegro);
    EXPECT_EQ(io::detectModelFileFormat(file, {}), io::ModelFormat::Mjcf);
    std::vector<Warning> warnings;
    io::LoadOptions o;
    o.strict = true;
    o.warnings = [&](const Warning& w) { warnings.push_back(w); };
    const auto model = io::loadRobotModel(file, o);
    // world + palm + 4 fingers x 5 bodies (base, proximal, medial, distal, tip); 16 hinges.
    EXPECT_EQ(model->numberOfNodes(), 22u);
    EXPECT_EQ(model->nq(), 16);
    EXPECT_EQ(model->node(model->root()).name, "world");
    const model::NodeIndex ff1 = model->findNode("ffj1");
    ASSERT_NE(ff1, model::kNoIndex);
    EXPECT_EQ(model->node(ff1).name, "ff_proximal");
    // Class "proximal": range -0.196 1.61 (compiler angle radian), axis 0 1 0 from allegro_right.
    EXPECT_DOUBLE_EQ(model->node(ff1).joint.limits.lo, -0.196);
    EXPECT_DOUBLE_EQ(model->node(ff1).joint.limits.hi, 1.61);
    EXPECT_TRUE(model->node(ff1).joint.axis.isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_TRUE(model->node(model->findNode("ffj0")).joint.axis.isApprox(Eigen::Vector3d::UnitZ())); // class base
    // Every body with a visual geom got its mesh from meshdir="assets"; collision boxes too.
    std::size_t visuals = 0, collisions = 0;
    for (const model::Node& n : model->nodes())
    {
        visuals += n.visualization.hasMesh();
        collisions += n.collision.hasMesh();
    }
    EXPECT_EQ(visuals, 21u);
    EXPECT_EQ(collisions, 21u);
    EXPECT_TRUE(warnings.empty()) << warnings.front().file << ":" << warnings.front().line << ": "
                                  << warnings.front().message;
    // The fingertip: pos 0 0 0.0384 below the distal body, at q = 0 along the chain.
    model::RobotData data(*model);
    const Pose distal = data.globalPose(model->findNode("ff_distal"));
    const Pose medial = data.globalPose(model->findNode("ff_medial"));
    EXPECT_NEAR((medial.inverse() * distal).translation().z(), 38.4, 1e-9);
}

TEST(MjcfReader, SceneIncludesTheHandAndTheFreeObject)
{
    SIMOX_REQUIRE_SHARED("data/mjcf/wonik_allegro/wonik_allegro/scene_right.xml");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto model = io::loadRobotModel(sharedPath("data/mjcf/wonik_allegro/wonik_allegro/scene_right.xml"), o);
    // The hand's 16 hinges and the object's <freejoint/> (3 + 4 values, 6 degrees of freedom).
    const model::NodeIndex object = model->findNode("object");
    ASSERT_NE(object, model::kNoIndex);
    EXPECT_EQ(model->node(object).joint.type, model::JointType::Free);
    EXPECT_EQ(model->numberOfJoints(), 17);
    EXPECT_EQ(model->nq(), 16 + 7);
    EXPECT_EQ(model->nv(), 16 + 6);
    // At rest the object sits at its body pos (0, 0, 0.1) m; its values move it from there.
    model::RobotData data(*model);
    EXPECT_TRUE(data.globalPose(object).translation().isApprox(Eigen::Vector3d(0, 0, 100), 1e-12));
    Eigen::VectorXd q(7);
    q << 10, 20, 30, std::cos(0.25), 0, 0, std::sin(0.25); // 0.5 rad about z
    model::setJointConfiguration(*model, data, object, q);
    EXPECT_TRUE(data.globalPose(object).translation().isApprox(Eigen::Vector3d(10, 20, 130), 1e-12));
    EXPECT_NEAR(Eigen::AngleAxisd(data.globalPose(object).linear()).angle(), 0.5, 1e-12);
}

TEST(MjcfReader, SeveralJointsInOneBodyEachAboutItsOwnPos)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "two_joints.xml", R"(<mujoco model="m">
  <compiler angle="degree"/>
  <default><joint axis="0 0 1"/></default>
  <worldbody>
    <body name="b" pos="1 0 0" euler="0 0 90">
      <joint name="first" type="hinge" pos="0.1 0 0" range="-90 90"/>
      <joint name="second" type="slide" axis="1 0 0" range="0 0.5"/>
      <geom type="capsule" size="0.01 0.02"/>
      <body name="c" pos="0 0.2 0"/>
    </body>
  </worldbody>
</mujoco>
)");
    const auto model = io::loadRobotModel(dir.path / "two_joints.xml", {});
    // world, the joint node "first", the body b (carrying "second"), c.
    ASSERT_EQ(model->numberOfNodes(), 4u);
    ASSERT_EQ(model->nq(), 2);
    const model::NodeIndex first = model->findNode("first"), b = model->findNode("b"), c = model->findNode("c");
    EXPECT_EQ(model->findNode("second"), b);
    EXPECT_NEAR(model->node(first).joint.limits.hi, M_PI / 2, 1e-12);
    EXPECT_DOUBLE_EQ(model->node(b).joint.limits.hi, 500.0);
    model::RobotData data(*model);
    model::setJointValue(*model, data, first, M_PI / 2);
    model::setJointValue(*model, data, b, 100.0);
    // By hand: body frame B0 = T(1000,0,0) Rz(90); the hinge turns about B0's z through B0*(100,0,0);
    // then the slide moves 100 mm along the turned body's x.
    const Eigen::Isometry3d B0 = Eigen::Translation3d(1000, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d hinge = Eigen::Translation3d(100, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                    Eigen::Translation3d(-100, 0, 0);
    const Eigen::Isometry3d expectedB = B0 * hinge * Eigen::Translation3d(100, 0, 0);
    EXPECT_TRUE(data.globalPose(b).matrix().isApprox(expectedB.matrix(), 1e-12)) << data.globalPose(b).matrix();
    EXPECT_TRUE(data.globalPose(c).translation().isApprox((expectedB * Eigen::Translation3d(0, 200, 0)).translation(), 1e-12));
    // The capsule: a cylinder and two spheres, 2 * (10 + 20) mm long along the body's z.
    EXPECT_EQ(model->node(b).collision.primitives.size(), 3u);
}

TEST(MjcfReader, BadFilesSayFileAndLine)
{
    simox::test::TempDir dir;
    const std::vector<std::tuple<std::string, std::string, int>> cases = {
        {"<mujoco><include file=\"nowhere.xml\"/></mujoco>", "nowhere.xml", 1},
        {"<mujoco>\n<worldbody><body name=\"a\"><body name=\"b\">\n<freejoint/></body></body></worldbody></mujoco>",
         "only in a top-level body", 3},
        {"<mujoco>\n<worldbody><body name=\"a\">\n<joint type=\"screw\"/></body></worldbody></mujoco>",
         "expected hinge, slide, ball or free", 3},
        {"<mujoco>\n<worldbody><body name=\"a\">\n<geom type=\"capsule\" size=\"0.01\" fromto=\"0 0 0 0 0 0\"/></body></worldbody></mujoco>",
         "the two points coincide", 3},
        {"<mujoco>\n<worldbody>\n<body name=\"a\" xyaxes=\"1 0 0 2 0 0\"/></worldbody></mujoco>", "parallel", 3},
        {"<mujoco>\n<worldbody><body name=\"a\">\n<geom type=\"box\" size=\"1 1 1\" fromto=\"0 0 0 1 0 0\"/></body></worldbody></mujoco>",
         "cylinders and capsules only", 3},
        {"<mujoco>\n<worldbody><body name=\"a\">\n<joint class=\"nope\"/></body></worldbody></mujoco>", "no such default class", 3},
        {"<mujoco>\n<worldbody><body name=\"a\" pos=\"0 nan 0\"/></worldbody></mujoco>", "finite numbers", 2},
        {"<mujoco>\n<worldbody><body name=\"a\">\n<geom type=\"mesh\" mesh=\"m\"/></body></worldbody></mujoco>", "no such <mesh>", 3},
        {"<mujoco>\n<compiler angle=\"grad\"/></mujoco>", "degree or radian", 2},
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        const auto& [text, expected, line] = cases[i];
        SCOPED_TRACE(text);
        const fs::path file = dir.path / ("bad" + std::to_string(i) + ".xml");
        simox::test::writeText(file, text);
        const std::string error = simox::test::loadError(file);
        EXPECT_NE(error.find(expected), std::string::npos) << error;
        EXPECT_EQ(error.rfind(file.string() + ":" + std::to_string(line) + ":", 0), 0u) << error;
    }
}

// A folder where a file is expected is named as such, not "no such file" (the one wording of
// simox::whyNotARegularFile): an MJCF include and an SRDF given as folders.
TEST(MjcfReader, AFolderIsNotAFile)
{
    simox::test::TempDir dir;
    fs::create_directory(dir.path / "parts");
    simox::test::writeText(dir.path / "m.xml", "<mujoco>\n<include file=\"parts\"/>\n</mujoco>\n");
    const std::string error = simox::test::loadError(dir.path / "m.xml");
    EXPECT_EQ(error.rfind((dir.path / "m.xml").string() + ":2:", 0), 0u) << error;
    EXPECT_NE(error.find("is a folder"), std::string::npos) << error;

    simox::test::writeText(dir.path / "r.urdf", "<robot name=\"r\"><link name=\"a\"/></robot>\n");
    fs::create_directory(dir.path / "r.srdf.d");
    io::LoadOptions o;
    o.srdf = dir.path / "r.srdf.d";
    const std::string srdf = simox::test::loadError(dir.path / "r.urdf", o);
    EXPECT_NE(srdf.find("is a folder"), std::string::npos) << srdf;
}
