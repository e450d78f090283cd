// The clearance-certified motion validator on the Panda shelf of bench_planning
// (../shared/bench/planning): RobotClearance's lever-arm bounds hold for the links' actual
// motion, and BiRrt's paths through it have no grazes at a dense check every 0.002 rad, where
// the discrete validator's do.
#include "../support/shared_data.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/clearance_motion_validator.hpp>
#include <simox/planning/joint_state_space.hpp>
#include <simox/planning/planners/birrt.hpp>
#include <simox/planning/robot_clearance.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using simox::planning::State;

struct Shelf
{
    VirtualRobot::RobotPtr robot;
    std::vector<simox::model::NodeIndex> arm;
    simox::collision::CollisionWorldPtr world;
    std::shared_ptr<const simox::planning::StateSpace> space;
    std::shared_ptr<const simox::planning::RobotStateValidityChecker> checker;
    std::vector<std::pair<State, State>> queries;
};

Shelf loadShelf()
{
    const auto dir = simox::test::sharedPath("bench/planning");
    Shelf shelf;
    auto scene = VirtualRobot::SceneIO::loadScene((dir / "shelf_scene.xml").string());
    shelf.robot = scene->getRobots().at(0);
    shelf.arm = shelf.robot->model().findNodeSet("Arm")->nodes;
    simox::collision::CollisionWorldBuilder builder(
        std::make_shared<const simox::collision::PqpBackend>());
    builder.setRobot(shelf.robot->modelPtr());
    for (const VirtualRobot::ObstaclePtr& obstacle : scene->getObstacles())
        builder.addObstacle(obstacle->getName(), obstacle->getCollisionModel()->getTriMeshModel(),
                            simox::math::fromMatrix4f(obstacle->getGlobalPose()));
    shelf.world = builder.build();
    auto pairs = shelf.world->pairsBetween(shelf.world->robotBodies(),
                                           shelf.world->environmentBodies());
    shelf.checker = std::make_shared<simox::planning::RobotStateValidityChecker>(
        shelf.world, shelf.arm, shelf.robot->data(), pairs);
    shelf.space = simox::planning::jointStateSpace(shelf.robot->model(), shelf.arm);
    std::ifstream in(dir / "queries.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line))
    {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream cells(line);
        double id = 0, kind = 0, a = 0, b = 0;
        cells >> id >> kind >> a >> b;
        State start(7), goal(7);
        for (int j = 0; j < 7; ++j)
            cells >> start[j];
        for (int j = 0; j < 7; ++j)
            cells >> goal[j];
        if (cells)
            shelf.queries.emplace_back(start, goal);
    }
    return shelf;
}

/// Every state `step` apart (unweighted) along the path is valid.
bool denselyValid(const Shelf& shelf, const std::vector<State>& path, double step)
{
    State s;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = shelf.space->unweightedDistance(path[i], path[i + 1]);
        const long n = std::max(1L, static_cast<long>(std::ceil(length / step)));
        for (long k = 0; k <= n; ++k)
        {
            shelf.space->interpolate(path[i], path[i + 1],
                                     static_cast<double>(k) / static_cast<double>(n), s);
            if (!shelf.checker->isValid(s))
                return false;
        }
    }
    return true;
}

} // namespace

TEST(RobotClearance, LeverArmBoundsHoldForTheLinksMotion)
{
    SIMOX_REQUIRE_SHARED("bench/planning/queries.csv");
    const Shelf shelf = loadShelf();
    const simox::planning::RobotClearance clearance(shelf.checker);
    const Eigen::VectorXd& bounds = clearance.displacementBounds();
    ASSERT_EQ(bounds.size(), 7);
    // Joint 1 carries the whole arm and hand (about a metre); joint 7 only the hand.
    EXPECT_GT(bounds[0], 600.0);
    EXPECT_GT(bounds[0], bounds[6]);
    // Random short motions: every corner of every link box moves at most sum L_i |dq_i|.
    simox::planning::Rng rng(3);
    for (int i = 0; i < 300; ++i)
    {
        const State a = shelf.space->sampleUniform(rng);
        const State b = shelf.space->sampleUniformNear(a, 0.3, rng);
        const double bound = bounds.dot((b - a).cwiseAbs());
        const auto da = shelf.checker->dataAt(a);
        const auto db = shelf.checker->dataAt(b);
        for (const simox::collision::Body& body : shelf.world->bodies())
        {
            if (body.node == simox::model::kNoIndex)
                continue;
            for (int corner = 0; corner < 8; ++corner)
            {
                const Eigen::Vector3d lo = body.localBounds.min.cast<double>();
                const Eigen::Vector3d hi = body.localBounds.max.cast<double>();
                const Eigen::Vector3d local((corner & 1) ? hi.x() : lo.x(),
                                            (corner & 2) ? hi.y() : lo.y(),
                                            (corner & 4) ? hi.z() : lo.z());
                const Eigen::Vector3d pa = da.globalPose(body.node) * (body.pose * local);
                const Eigen::Vector3d pb = db.globalPose(body.node) * (body.pose * local);
                EXPECT_LE((pb - pa).norm(), bound + 1e-9) << body.name;
            }
        }
    }
}

// A prismatic joint below the planned revolute one (here not planned, held at 300 mm) moves the
// link away from the revolute axis: its stroke belongs in the lever arm.
TEST(RobotClearance, LeverArmCoversAPrismaticStrokeOnTheWay)
{
    const std::string xml =
        "<Robot Type='Slider' RootNode='Base'>"
        "<RobotNode name='Base'><Child name='Turn'/></RobotNode>"
        "<RobotNode name='Turn'><Joint type='revolute'><Axis x='0' y='0' z='1'/>"
        "<Limits lo='-180' hi='180' units='degree'/></Joint><Child name='Slide'/></RobotNode>"
        "<RobotNode name='Slide'><Joint type='prismatic'><TranslationDirection x='1' y='0' z='0'/>"
        "<Limits lo='0' hi='300' units='mm'/></Joint><Child name='Tip'/></RobotNode>"
        "<RobotNode name='Tip'><Visualization><Primitives><Box width='20' height='20' "
        "depth='20'/></Primitives><UseAsCollisionModel/></Visualization></RobotNode>"
        "</Robot>";
    const VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::createRobotFromString(xml);
    ASSERT_TRUE(robot);
    const simox::model::RobotModel& model = robot->model();
    simox::model::RobotData reference(model);
    simox::model::setJointValue(model, reference, model.findNode("Slide"), 300.0);
    simox::collision::CollisionWorldBuilder builder(
        std::make_shared<const simox::collision::PqpBackend>());
    builder.setRobot(robot->modelPtr());
    builder.addObstacle("far", VirtualRobot::Obstacle::createBox(10, 10, 10)
                                   ->getCollisionModel()
                                   ->getTriMeshModel(),
                        simox::math::translation(Eigen::Vector3d(0, 0, 1000)));
    const simox::collision::CollisionWorldPtr world = builder.build();
    auto checker = std::make_shared<simox::planning::RobotStateValidityChecker>(
        world, std::vector<simox::model::NodeIndex>{model.findNode("Turn")}, reference,
        world->pairsBetween(world->robotBodies(), world->environmentBodies()));
    const simox::planning::RobotClearance clearance(checker);
    ASSERT_EQ(clearance.displacementBounds().size(), 1);
    // The tip's far corners are some 310 mm from the axis.
    EXPECT_GE(clearance.displacementBounds()[0], 310.0);
    const double dq = 0.01;
    const auto da = checker->dataAt(State::Constant(1, 0.0));
    const auto db = checker->dataAt(State::Constant(1, dq));
    const simox::model::NodeIndex tip = model.findNode("Tip");
    EXPECT_LE((db.globalPose(tip).translation() - da.globalPose(tip).translation()).norm(),
              clearance.displacementBounds()[0] * dq);
}

TEST(ClearanceMotionValidator, PandaShelfPathsHaveNoGrazes)
{
    SIMOX_REQUIRE_SHARED("bench/planning/queries.csv");
    const Shelf shelf = loadShelf();
    ASSERT_GE(shelf.queries.size(), 50u);
    auto certified = std::make_shared<simox::planning::SpaceInformation>(
        shelf.space, shelf.checker,
        std::make_shared<simox::planning::ClearanceMotionValidator>(
            shelf.space, shelf.checker,
            std::make_shared<simox::planning::RobotClearance>(shelf.checker), 0.0652, 1.0));
    // A few queries (the suite stays fast); each path is checked every 0.002 rad.
    for (std::size_t q : {0u, 7u, 19u, 33u})
    {
        simox::planning::BiRrt planner;
        planner.setup(certified, {{"seed", static_cast<std::int64_t>(q + 1)}});
        const auto result =
            planner.solve(shelf.queries[q].first, shelf.queries[q].second, 20.0);
        ASSERT_TRUE(result.status.solved()) << "query " << q << ": " << result.status.toString();
        EXPECT_TRUE(denselyValid(shelf, result.path, 0.002)) << "query " << q;
    }
}
