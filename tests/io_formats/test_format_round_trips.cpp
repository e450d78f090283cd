// Round trips through the writers: Simox XML -> URDF -> model and URDF -> Simox XML -> model keep
// every node's pose at random configurations, the joints' limits and the geometry.
#include "format_test_support.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/io/urdf_writer.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/robot_data.hpp>

#include <gtest/gtest.h>

#include <random>

namespace
{
namespace fs = std::filesystem;
using namespace simox;
using simox::test::sharedPath;

void expectSameGeometry(const model::GeometrySpec& a, const model::GeometrySpec& b, const std::string& what)
{
    EXPECT_EQ(a.present, b.present) << what;
    EXPECT_EQ(a.primitives.size(), b.primitives.size()) << what;
    for (std::size_t i = 0; i < std::min(a.primitives.size(), b.primitives.size()); ++i)
    {
        EXPECT_EQ(a.primitives[i].shape.index(), b.primitives[i].shape.index()) << what;
        const geometry::AxisAlignedBox ba = geometry::exactBounds(a.primitives[i]);
        const geometry::AxisAlignedBox bb = geometry::exactBounds(b.primitives[i]);
        EXPECT_LT((ba.min - bb.min).norm(), 1e-3f) << what;
        EXPECT_LT((ba.max - bb.max).norm(), 1e-3f) << what;
    }
    ASSERT_EQ(a.files.size(), b.files.size()) << what;
    for (std::size_t i = 0; i < a.files.size(); ++i)
    {
        EXPECT_EQ(fs::path(a.files[i].path).lexically_normal(), fs::path(b.files[i].path).lexically_normal()) << what;
        EXPECT_TRUE(a.files[i].pose.isApprox(b.files[i].pose, 1e-12)) << what;
        EXPECT_EQ(a.files[i].scale, b.files[i].scale) << what;
    }
    ASSERT_EQ(a.hasMesh(), b.hasMesh()) << what;
    if (a.hasMesh())
    {
        EXPECT_EQ(a.mesh->numberOfTriangles(), b.mesh->numberOfTriangles()) << what;
        const geometry::AxisAlignedBox ba = geometry::computeAABB(*a.mesh), bb = geometry::computeAABB(*b.mesh);
        EXPECT_LT((ba.min - bb.min).norm(), 1e-3f) << what;
        EXPECT_LT((ba.max - bb.max).norm(), 1e-3f) << what;
    }
}

/// Same nodes by name, same limits, same geometry, same poses of every node at 200 random
/// configurations within the limits.
void expectSameRobot(const model::RobotModel& a, const model::RobotModel& b)
{
    EXPECT_EQ(a.nq(), b.nq());
    std::vector<model::NodeIndex> aj, bj;
    for (model::NodeIndex n : a.jointNodes())
    {
        const model::NodeIndex m = b.findNode(a.node(n).name);
        ASSERT_NE(m, model::kNoIndex) << a.node(n).name;
        const model::Joint& ja = a.node(n).joint;
        const model::Joint& jb = b.node(m).joint;
        EXPECT_EQ(ja.type, jb.type) << a.node(n).name;
        EXPECT_EQ(ja.limits.limitless, jb.limits.limitless) << a.node(n).name;
        EXPECT_NEAR(ja.limits.lo, jb.limits.lo, 1e-9) << a.node(n).name;
        EXPECT_NEAR(ja.limits.hi, jb.limits.hi, 1e-9) << a.node(n).name;
        aj.push_back(n);
        bj.push_back(m);
    }
    for (const model::Node& n : a.nodes())
    {
        const model::NodeIndex m = b.findNode(n.name);
        ASSERT_NE(m, model::kNoIndex) << n.name;
        expectSameGeometry(n.visualization, b.node(m).visualization, n.name + " visualization");
        expectSameGeometry(n.collision, b.node(m).collision, n.name + " collision");
    }
    std::mt19937 random(16);
    model::RobotData da(a), db(b);
    double worst = 0.0;
    for (int k = 0; k < 200; ++k)
    {
        Eigen::VectorXd q(static_cast<Eigen::Index>(aj.size()));
        for (std::size_t i = 0; i < aj.size(); ++i)
        {
            const model::JointLimits& l = a.node(aj[i]).joint.limits;
            q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(l.lo, l.hi)(random);
        }
        model::setJointValues(a, da, aj, q);
        model::setJointValues(b, db, bj, q);
        for (model::NodeIndex n = 0; n < static_cast<model::NodeIndex>(a.numberOfNodes()); ++n)
        {
            const Pose& pa = da.globalPose(n);
            const Pose& pb = db.globalPose(b.findNode(a.node(n).name));
            worst = std::max(worst, (pa.matrix() - pb.matrix()).cwiseAbs().maxCoeff());
        }
    }
    EXPECT_LT(worst, 1e-6);
}
} // namespace

TEST(FormatRoundTrips, SimoxXmlThroughUrdf)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    simox::test::TempDir dir;
    for (const char* robot : {"bench/robots/panda.xml", "bench/robots/ur5.xml"})
    {
        SCOPED_TRACE(robot);
        const auto original = io::loadRobotModel(sharedPath(robot), {});
        io::UrdfWriteOptions o;
        o.relativeTo = dir.path;
        const fs::path file = dir.path / "robot.urdf";
        simox::test::writeText(file, io::writeUrdf(*original, o));
        const auto back = io::loadRobotModel(file, {});
        EXPECT_EQ(back->numberOfNodes(), original->numberOfNodes());
        expectSameRobot(*original, *back);
    }
}

TEST(FormatRoundTrips, UrdfThroughSimoxXmlAndUrdfAgain)
{
    SIMOX_REQUIRE_SHARED("data/urdf");
    simox::test::TempDir dir;
    for (const char* robot : {"data/urdf/panda/robots/panda_description/urdf/panda.urdf",
                              "data/urdf/pr2/robots/pr2_description/urdf/pr2.urdf",
                              "data/urdf/allegro_hand/robots/allegro_hand_description/urdf/allegro_left_hand.urdf"})
    {
        SCOPED_TRACE(robot);
        io::LoadOptions load;
        load.robotDescription = io::RobotDescription::CollisionModel; // STL and primitives: no plugin needed
        load.noSrdf = true;
        const auto original = io::loadRobotModel(sharedPath(robot), load);
        const std::string xml = io::writeRobot(*original, model::RobotData(*original));
        simox::test::writeText(dir.path / "robot.xml", xml);
        const auto viaSimox = io::loadRobotModel(dir.path / "robot.xml", load);
        EXPECT_EQ(viaSimox->numberOfNodes(), original->numberOfNodes());
        expectSameRobot(*original, *viaSimox);
        // Joint names survive, so the URDF's names still set the joints.
        for (model::NodeIndex n : original->jointNodes())
        {
            const model::NodeIndex m = viaSimox->findNode(original->node(n).name);
            ASSERT_NE(m, model::kNoIndex) << original->node(n).name;
            EXPECT_FALSE(original->node(n).joint.name.empty()) << original->node(n).name;
            EXPECT_EQ(viaSimox->node(m).joint.name, original->node(n).joint.name) << original->node(n).name;
        }

        io::UrdfWriteOptions o;
        o.relativeTo = dir.path;
        simox::test::writeText(dir.path / "again.urdf", io::writeUrdf(*viaSimox, o));
        const auto again = io::loadRobotModel(dir.path / "again.urdf", load);
        expectSameRobot(*original, *again);
    }
}

TEST(FormatRoundTrips, UrdfWriterNamesMeshesThroughPackages)
{
    SIMOX_REQUIRE_SHARED("data/urdf/ur5");
    io::LoadOptions load;
    load.robotDescription = io::RobotDescription::Structure;
    const auto model = io::loadRobotModel(sharedPath("data/urdf/ur5/robots/ur_description/urdf/ur5_robot.urdf"), load);
    io::UrdfWriteOptions o;
    o.packages.emplace_back("example-robot-data", sharedPath("data/urdf/ur5"));
    const std::string text = io::writeUrdf(*model, o);
    EXPECT_NE(text.find("filename=\"package://example-robot-data/robots/ur_description/meshes/ur5/collision/base.stl\""),
              std::string::npos);
    EXPECT_NE(text.find("<joint name=\"shoulder_pan_joint\" type=\"revolute\">"), std::string::npos);
}
