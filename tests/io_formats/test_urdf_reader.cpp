// The URDF reader on the shared robots (counts, meshes, the Panda and UR5 against the benchmark
// robots of the same kinematics), SRDF, package paths and bad files with FILE:LINE.
#include "format_test_support.hpp"

#include <simox/collision/link_pair_rules.hpp>
#include <simox/io/model_reader.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/xml/xml_document.hpp>

#include <gtest/gtest.h>

namespace
{
namespace fs = std::filesystem;
using namespace simox;
using simox::test::sharedPath;

struct SharedUrdf
{
    std::string file;
    std::size_t links;
    int movable; // non-fixed joints, mimic followers included
    std::size_t withVisual;
    std::size_t withCollision;
    int planarVirtualJoints = 0; // from the SRDF beside the URDF: a planar joint on the root link
};

// Links, joints and the links with <visual>/<collision> as the files have them (README of each
// folder, counted again with grep).
const std::vector<SharedUrdf> kShared = {
    {"panda/robots/panda_description/urdf/panda.urdf", 13, 9, 10, 11},
    {"panda/robots/panda_description/urdf/panda_collision.urdf", 13, 9, 10, 10},
    {"ur5/robots/ur_description/urdf/ur5_robot.urdf", 11, 6, 7, 8},
    {"ur5/robots/ur_description/urdf/ur5_joint_limited_robot.urdf", 11, 6, 7, 8},
    {"ur5/robots/ur_description/urdf/ur5_gripper.urdf", 11, 6, 7, 8},
    {"allegro_hand/robots/allegro_hand_description/urdf/allegro_right_hand.urdf", 21, 16, 21, 21},
    {"allegro_hand/robots/allegro_hand_description/urdf/allegro_left_hand.urdf", 21, 16, 21, 21},
    {"pr2/robots/pr2_description/urdf/pr2.urdf", 82, 30, 0, 0, 1}, // pr2.srdf: world_joint, planar
};

io::LoadOptions fullOptions()
{
    io::LoadOptions o;
    o.meshLoaders = &simox::test::pluginMeshLoaders();
    o.strict = true; // every mesh must be found and read
    return o;
}

std::size_t countTag(const fs::path& file, const std::string& parentTag, const std::string& childTag)
{
    const xml::Document d = xml::Document::parseFile(file.string());
    std::size_t n = 0;
    for (const auto& e : d.root().children())
        if (e->name() == parentTag && e->firstChild(childTag))
            ++n;
    return n;
}
} // namespace

TEST(UrdfReader, EveryWhichSharedRobotLoadsWithItsMeshes)
{
    SIMOX_REQUIRE_SHARED("data/urdf");
    if (!simox::test::haveAssimp())
        GTEST_SKIP() << "the assimp mesh-loader plugin is not built: the DAE visuals cannot be read";
    for (const SharedUrdf& r : kShared)
    {
        SCOPED_TRACE(r.file);
        const fs::path file = sharedPath("data/urdf/" + r.file);
        EXPECT_EQ(io::detectModelFileFormat(file, {}), io::ModelFormat::Urdf);
        std::vector<Warning> warnings;
        io::LoadOptions o = fullOptions();
        o.warnings = [&](const Warning& w) { warnings.push_back(w); };
        const auto model = io::loadRobotModel(file, o);
        EXPECT_EQ(model->numberOfNodes(), r.links);
        EXPECT_EQ(model->numberOfJoints(), r.movable + r.planarVirtualJoints);
        EXPECT_EQ(model->nq(), r.movable + 3 * r.planarVirtualJoints);
        EXPECT_EQ(model->filename(), file.lexically_normal().string());
        const std::size_t visuals = countTag(file, "link", "visual");
        const std::size_t collisions = countTag(file, "link", "collision");
        std::size_t withVisualMesh = 0, withCollisionMesh = 0;
        for (const model::Node& n : model->nodes())
        {
            withVisualMesh += n.visualization.hasMesh();
            withCollisionMesh += n.collision.hasMesh();
        }
        EXPECT_EQ(withVisualMesh, visuals);
        EXPECT_EQ(withCollisionMesh, collisions);
        for (const Warning& w : warnings)
            ADD_FAILURE() << w.file << ":" << w.line << ": " << w.message;
    }
}

TEST(UrdfReader, LinksBecomeNodesAndJointNamesFindTheirChildLinks)
{
    SIMOX_REQUIRE_SHARED("data/urdf/panda");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto model = io::loadRobotModel(sharedPath("data/urdf/panda/robots/panda_description/urdf/panda.urdf"), o);
    EXPECT_EQ(model->node(model->root()).name, "panda_link0");
    const model::NodeIndex link2 = model->findNode("panda_link2");
    ASSERT_NE(link2, model::kNoIndex);
    EXPECT_EQ(model->findNode("panda_joint2"), link2);
    EXPECT_EQ(model->node(link2).joint.name, "panda_joint2");
    EXPECT_EQ(model->node(link2).joint.type, model::JointType::Revolute);
    EXPECT_DOUBLE_EQ(model->node(link2).joint.limits.lo, -1.7628);
    EXPECT_DOUBLE_EQ(model->node(link2).joint.limits.hi, 1.7628);
    EXPECT_DOUBLE_EQ(model->node(link2).joint.maxVelocity, 2.1750);
    EXPECT_DOUBLE_EQ(model->node(link2).joint.maxTorque, 87.0);
    // Prismatic fingers: limits in mm; finger 2 mimics finger 1.
    const model::NodeIndex left = model->findNode("panda_finger_joint1");
    const model::NodeIndex right = model->findNode("panda_finger_joint2");
    ASSERT_NE(left, model::kNoIndex);
    ASSERT_NE(right, model::kNoIndex);
    EXPECT_EQ(model->node(left).joint.type, model::JointType::Prismatic);
    EXPECT_DOUBLE_EQ(model->node(left).joint.limits.hi, 40.0);
    model::RobotData data(*model);
    model::setJointValue(*model, data, left, 25.0);
    EXPECT_DOUBLE_EQ(model::jointValue(*model, data, right), 25.0);
    // The hand's inertial: mass and the CoM in mm.
    const model::Node& hand = model->node(model->findNode("panda_hand"));
    EXPECT_DOUBLE_EQ(hand.physics.massKg, 0.73);
    EXPECT_NEAR(hand.physics.localCoM.z(), 30.0, 1e-9);
}

TEST(UrdfReader, PandaLink8IsTheBenchmarkPandasTcpOverTenThousandConfigurations)
{
    SIMOX_REQUIRE_SHARED("data/urdf/panda");
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    SIMOX_REQUIRE_SHARED("bench/queries/q_panda.csv");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto urdf = io::loadRobotModel(sharedPath("data/urdf/panda/robots/panda_description/urdf/panda.urdf"), o);
    const auto bench = io::loadRobotModel(sharedPath("bench/robots/panda.xml"), o);
    const std::vector<std::vector<double>> qs = simox::test::readCsv(sharedPath("bench/queries/q_panda.csv"));
    ASSERT_EQ(qs.size(), 10000u);
    std::vector<model::NodeIndex> urdfJoints, benchJoints;
    for (int i = 1; i <= 7; ++i)
    {
        urdfJoints.push_back(urdf->findNode("panda_joint" + std::to_string(i)));
        benchJoints.push_back(bench->findNode("panda_joint" + std::to_string(i)));
        ASSERT_NE(urdfJoints.back(), model::kNoIndex);
        ASSERT_NE(benchJoints.back(), model::kNoIndex);
    }
    const model::NodeIndex link8 = urdf->findNode("panda_link8");
    const model::NodeIndex flange = bench->findNode("panda_flange");
    model::RobotData a(*urdf), b(*bench);
    a.enforceJointLimits = b.enforceJointLimits = false;
    double worstMm = 0.0, worstRotation = 0.0;
    for (const std::vector<double>& q : qs)
    {
        const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(q.data(), 7);
        model::setJointValues(*urdf, a, urdfJoints, v);
        model::setJointValues(*bench, b, benchJoints, v);
        const Pose& pa = a.globalPose(link8);
        const Pose& pb = b.globalPose(flange);
        worstMm = std::max(worstMm, (pa.translation() - pb.translation()).norm());
        worstRotation = std::max(worstRotation, (pa.linear() - pb.linear()).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worstMm, 1e-6);
    EXPECT_LT(worstRotation, 1e-9);
}

TEST(UrdfReader, Ur5Tool0InItsBaseLinkIsTheBenchmarkUr5sTcp)
{
    SIMOX_REQUIRE_SHARED("data/urdf/ur5");
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    SIMOX_REQUIRE_SHARED("bench/queries/q_ur5.csv");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto urdf = io::loadRobotModel(sharedPath("data/urdf/ur5/robots/ur_description/urdf/ur5_robot.urdf"), o);
    const auto bench = io::loadRobotModel(sharedPath("bench/robots/ur5.xml"), o);
    const std::vector<std::string> names = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                            "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    std::vector<model::NodeIndex> urdfJoints, benchJoints;
    for (const std::string& n : names)
    {
        urdfJoints.push_back(urdf->findNode(n));
        benchJoints.push_back(bench->findNode("ur5_" + n));
        ASSERT_NE(urdfJoints.back(), model::kNoIndex) << n;
        ASSERT_NE(benchJoints.back(), model::kNoIndex) << n;
    }
    const model::NodeIndex base = urdf->findNode("base");
    const model::NodeIndex tool0 = urdf->findNode("tool0");
    const model::NodeIndex tcp = bench->findNode("ur5_tool0");
    ASSERT_NE(base, model::kNoIndex);
    ASSERT_NE(tool0, model::kNoIndex);
    const std::vector<std::vector<double>> qs = simox::test::readCsv(sharedPath("bench/queries/q_ur5.csv"));
    ASSERT_FALSE(qs.empty());
    model::RobotData a(*urdf), b(*bench);
    a.enforceJointLimits = b.enforceJointLimits = false;
    double worstMm = 0.0;
    for (const std::vector<double>& q : qs)
    {
        const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(q.data(), 6);
        model::setJointValues(*urdf, a, urdfJoints, v);
        model::setJointValues(*bench, b, benchJoints, v);
        const Eigen::Vector3d inBase = a.globalPose(base).inverse() * a.globalPose(tool0).translation();
        worstMm = std::max(worstMm, (inBase - b.globalPose(tcp).translation()).norm());
    }
    EXPECT_LT(worstMm, 1e-6);
}

TEST(UrdfReader, SrdfBesideTheUrdfGivesGroupsEndEffectorsAndIgnoredPairs)
{
    SIMOX_REQUIRE_SHARED("data/urdf/panda");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::Structure;
    const auto model = io::loadRobotModel(sharedPath("data/urdf/panda/robots/panda_description/urdf/panda.urdf"), o);
    const model::NodeSetSpec* arm = model->findNodeSet("arm");
    ASSERT_NE(arm, nullptr);
    ASSERT_EQ(arm->nodes.size(), 7u);
    EXPECT_EQ(model->node(arm->nodes.front()).name, "panda_link1");
    EXPECT_EQ(model->node(arm->nodes.back()).name, "panda_link7");
    const model::NodeSetSpec* both = model->findNodeSet("arm_and_hand");
    ASSERT_NE(both, nullptr);
    EXPECT_EQ(both->nodes.size(), 8u);
    const model::EndEffectorSpec* eef = model->findEndEffector("end_effector");
    ASSERT_NE(eef, nullptr);
    EXPECT_EQ(model->node(eef->base).name, "panda_hand_tcp");
    const auto& ignored = model->node(model->findNode("panda_hand")).physics.ignoreCollision;
    EXPECT_NE(std::find(ignored.begin(), ignored.end(), "panda_leftfinger"), ignored.end());
    EXPECT_NE(std::find(ignored.begin(), ignored.end(), "panda_link3"), ignored.end());

    // The collision world's link-pair rules skip the SRDF's pairs: panda_link0/panda_link3 are
    // neither adjacent nor rigidly connected, only the SRDF disables them.
    collision::LinkPairRules rules;
    EXPECT_EQ(collision::linkPairReason(*model, model->findNode("panda_link0"), model->findNode("panda_link3"), rules),
              collision::AllowedReason::IgnoredByFile);
    EXPECT_EQ(collision::linkPairReason(*model, model->findNode("panda_link1"), model->findNode("panda_link5"), rules),
              collision::AllowedReason::Checked);

    io::LoadOptions none = o;
    none.noSrdf = true;
    EXPECT_EQ(io::loadRobotModel(sharedPath("data/urdf/panda/robots/panda_description/urdf/panda.urdf"), none)
                  ->findNodeSet("arm"),
              nullptr);
}

TEST(UrdfReader, PackagePathsComeFromTheOptionsOrTheFoldersAbove)
{
    SIMOX_REQUIRE_SHARED("data/urdf/ur5");
    simox::test::TempDir dir;
    // The same file outside its package: meshes only through LoadOptions::packages.
    const fs::path original = sharedPath("data/urdf/ur5/robots/ur_description/urdf/ur5_robot.urdf");
    fs::copy_file(original, dir.path / "ur5.urdf");
    io::LoadOptions o;
    o.robotDescription = io::RobotDescription::CollisionModel;
    o.strict = true;
    const std::string error = simox::test::loadError(dir.path / "ur5.urdf", o);
    EXPECT_NE(error.find((dir.path / "ur5.urdf").string() + ":"), std::string::npos) << error;
    EXPECT_NE(error.find("link 'base_link'"), std::string::npos) << error;
    EXPECT_NE(error.find("--package"), std::string::npos) << error;

    std::vector<Warning> warnings;
    io::LoadOptions lenient = o;
    lenient.strict = false;
    lenient.warnings = [&](const Warning& w) { warnings.push_back(w); };
    const auto withoutMeshes = io::loadRobotModel(dir.path / "ur5.urdf", lenient);
    EXPECT_EQ(warnings.size(), 7u); // the 7 collision meshes (the box of `world` needs no file)
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.front().message.find("link 'base_link'"), std::string::npos);
    EXPECT_GT(warnings.front().line, 0);

    o.packages.emplace_back("example-robot-data", sharedPath("data/urdf/ur5"));
    const auto model = io::loadRobotModel(dir.path / "ur5.urdf", o);
    EXPECT_TRUE(model->node(model->findNode("base_link")).collision.hasMesh());
    io::LoadOptions search = lenient;
    search.strict = true;
    search.packageSearchPaths.push_back(dir.path / "packages");
    fs::create_directories(dir.path / "packages");
    fs::create_directory_symlink(sharedPath("data/urdf/ur5"), dir.path / "packages/example-robot-data");
    EXPECT_TRUE(io::loadRobotModel(dir.path / "ur5.urdf", search)->node(1).collision.present);
}

namespace
{
const char* kGood = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="a"/>
  <link name="b">
    <visual><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material></visual>
    <collision><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}
} // namespace

TEST(UrdfReader, HandMadeRobotGeometryAndPose)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "two.urdf", kGood);
    const auto model = io::loadRobotModel(dir.path / "two.urdf", {});
    ASSERT_EQ(model->numberOfNodes(), 2u);
    const model::Node& b = model->node(1);
    EXPECT_TRUE(b.localTransform.translation().isApprox(Eigen::Vector3d(1000, 0, 0)));
    ASSERT_EQ(b.visualization.primitives.size(), 1u);
    const auto& box = std::get<geometry::Box>(b.visualization.primitives[0].shape);
    EXPECT_FLOAT_EQ(box.width, 100.0f);
    EXPECT_FLOAT_EQ(box.depth, 300.0f);
    EXPECT_TRUE(b.visualization.primitives[0].pose.translation().isApprox(Eigen::Vector3d(0, 0, 100)));
    ASSERT_TRUE(b.visualization.color.has_value());
    EXPECT_FLOAT_EQ(b.visualization.color->r, 1.0f);
    ASSERT_TRUE(b.visualization.hasMesh());
    EXPECT_FLOAT_EQ(b.visualization.mesh->materials.at(0).diffuse.r, 1.0f);
    // The cylinder stands along the link's z (the model's cylinders stand along y).
    const geometry::AxisAlignedBox bounds = geometry::exactBounds(b.collision.primitives.at(0));
    EXPECT_NEAR(bounds.max.z(), 100.0f, 1e-3f);
    EXPECT_NEAR(bounds.max.x(), 50.0f, 1e-3f);
    model::RobotData data(*model);
    model::setJointValue(*model, data, 1, 0.5);
    // Rz(90deg) then a rotation about y: the link's x axis ends up along -z*sin.. checked by hand:
    const Eigen::Matrix3d expected =
        Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_TRUE(data.globalPose(1).linear().isApprox(expected, 1e-12));
}

TEST(UrdfReader, BadFilesSayFileAndLine)
{
    simox::test::TempDir dir;
    struct Case
    {
        std::string name, text, expected;
        int line;
    };
    const std::string base = kGood;
    const std::vector<Case> cases = {
        {"cycle",
         replaced(base, "</robot>",
                  "<link name=\"c\"/><joint name=\"k\" type=\"fixed\"><parent link=\"c\"/><child link=\"a\"/></joint>\n"
                  "<joint name=\"l\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>"),
         "cycle", 0},
        {"two roots", replaced(base, "</robot>", "<link name=\"c\"/>\n</robot>"), "two root links", 15},
        {"missing link", replaced(base, "<child link=\"b\"/>", "<child link=\"x\"/>"), "child link 'x'", 10},
        {"missing parent", replaced(base, "<parent link=\"a\"/>", "<parent link=\"y\"/>"), "parent link 'y'", 10},
        {"no type", replaced(base, " type=\"revolute\"", ""), "has no type", 9},
        {"scale 0",
         replaced(base, "<cylinder radius=\"0.05\" length=\"0.2\"/>", "<mesh filename=\"m.stl\" scale=\"1 0 1\"/>"),
         "scale of 0", 7},
        {"nan origin", replaced(base, "xyz=\"1 0 0\"", "xyz=\"1 nan 0\""), "finite numbers", 11},
        {"unknown type", replaced(base, "type=\"revolute\"", "type=\"hinge\""), "unknown type 'hinge'", 9},
        {"no limits", replaced(base, "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>", ""),
         "needs a <limit", 9},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.name);
        const fs::path file = dir.path / (std::to_string(&c - cases.data()) + ".urdf");
        simox::test::writeText(file, c.text);
        const std::string error = simox::test::loadError(file);
        EXPECT_NE(error.find(c.expected), std::string::npos) << error;
        const std::string prefix = file.string() + ":" + (c.line > 0 ? std::to_string(c.line) + ":" : "");
        EXPECT_EQ(error.rfind(prefix, 0), 0u) << error;
    }
}

TEST(UrdfReader, MissingMeshWarnsNamingTheLinkAndFailsWhenStrict)
{
    simox::test::TempDir dir;
    const std::string text =
        replaced(kGood, "<cylinder radius=\"0.05\" length=\"0.2\"/>", "<mesh filename=\"package://nowhere/m.stl\"/>");
    simox::test::writeText(dir.path / "m.urdf", text);
    std::vector<Warning> warnings;
    io::LoadOptions o;
    o.warnings = [&](const Warning& w) { warnings.push_back(w); };
    const auto model = io::loadRobotModel(dir.path / "m.urdf", o);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].line, 7);
    EXPECT_NE(warnings[0].message.find("link 'b'"), std::string::npos) << warnings[0].message;
    EXPECT_FALSE(model->node(1).collision.hasMesh());
    o.strict = true;
    const std::string error = simox::test::loadError(dir.path / "m.urdf", o);
    EXPECT_EQ(error.rfind((dir.path / "m.urdf").string() + ":7:", 0), 0u) << error;
}

TEST(UrdfReader, BadSrdfSaysFileAndLine)
{
    simox::test::TempDir dir;
    simox::test::writeText(dir.path / "two.urdf", kGood);
    simox::test::writeText(dir.path / "two.srdf", "<robot name=\"two\">\n<group name=\"g\">\n<group name=\"missing\"/>\n</group>\n</robot>\n");
    const std::string error = simox::test::loadError(dir.path / "two.urdf");
    EXPECT_EQ(error.rfind((dir.path / "two.srdf").string() + ":3:", 0), 0u) << error;
    EXPECT_NE(error.find("group 'missing'"), std::string::npos) << error;
    // An explicit SRDF instead of the one beside, and a disabled pair of known links.
    simox::test::writeText(dir.path / "other.srdf",
                           "<robot name=\"two\"><group name=\"g\"><joint name=\"j\"/></group>"
                           "<disable_collisions link1=\"a\" link2=\"b\" reason=\"Adjacent\"/></robot>");
    io::LoadOptions o;
    o.srdf = dir.path / "other.srdf";
    const auto model = io::loadRobotModel(dir.path / "two.urdf", o);
    ASSERT_NE(model->findNodeSet("g"), nullptr);
    EXPECT_EQ(model->node(model->findNodeSet("g")->nodes.at(0)).name, "b");
    EXPECT_EQ(model->node(0).physics.ignoreCollision, std::vector<std::string>{"b"});
}
