// The collision world: its allowed-collision matrix from the model, hand-computed verdicts and
// distances on a robot of boxes, obstacles and objects, bad input, and the sampled matrix.

#include "world_test_support.hpp"

#include <gtest/gtest.h>

#include <simox/collision/plane_contacts.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/collision/sample_allowed_pairs.hpp>
#include <simox/core/exception.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>

#include <filesystem>
#include <fstream>
#include <thread>

using namespace simox;
using collision::AllowedReason;
using collision::BodyIndex;
using collision::BodyPair;

namespace
{

std::shared_ptr<const collision::CollisionBackend> pqp()
{
    return std::make_shared<const collision::PqpBackend>();
}

std::shared_ptr<const geometry::TriMesh> cubeMesh(float size)
{
    geometry::PlacedPrimitive box;
    box.shape = geometry::Box{size, size, size};
    return std::make_shared<const geometry::TriMesh>(geometry::tessellate({box}));
}

void setJoint(const model::RobotModel& robot, model::RobotData& data, const char* node,
              double value)
{
    model::setJointValue(robot, data, robot.findNode(node), value);
}

class BoxBotWorld : public ::testing::Test
{
  protected:
    collision::CollisionWorldPtr build(bool sideIgnoresUpper)
    {
        robot = test::boxBot(sideIgnoresUpper);
        collision::CollisionWorldBuilder builder(pqp());
        builder.setRobot(robot);
        return builder.build();
    }
    BodyIndex body(const char* name) const { return world->findBody(name); }

    std::shared_ptr<const model::RobotModel> robot;
    collision::CollisionWorldPtr world;
};

} // namespace

TEST_F(BoxBotWorld, MatrixFromAdjacencyAndTheFilesIgnoreList)
{
    world = build(true);
    ASSERT_EQ(world->numberOfBodies(), 4u); // Joint has no geometry
    const collision::AllowedCollisionMatrix& acm = world->allowedCollisions();
    EXPECT_EQ(acm.reason(body("Base"), body("Upper")), AllowedReason::Adjacent);
    EXPECT_EQ(acm.reason(body("Base"), body("Side")), AllowedReason::Adjacent);
    // Joint, without geometry, lies between Upper and Tip: still one joint apart.
    EXPECT_EQ(acm.reason(body("Upper"), body("Tip")), AllowedReason::Adjacent);
    EXPECT_EQ(acm.reason(body("Side"), body("Upper")), AllowedReason::IgnoredByFile);
    EXPECT_EQ(acm.reason(body("Upper"), body("Side")), AllowedReason::IgnoredByFile);
    EXPECT_EQ(acm.reason(body("Side"), body("Tip")), AllowedReason::Checked);
    EXPECT_EQ(acm.reason(body("Base"), body("Tip")), AllowedReason::Checked);
    EXPECT_EQ(acm.reason(body("Tip"), body("Tip")), AllowedReason::SameBody);
    const std::vector<BodyPair> expected = {
        {std::min(body("Side"), body("Tip")), std::max(body("Side"), body("Tip"))},
        {std::min(body("Base"), body("Tip")), std::max(body("Base"), body("Tip"))}};
    std::vector<BodyPair> sortedExpected = expected;
    std::sort(sortedExpected.begin(), sortedExpected.end());
    EXPECT_EQ(world->allPairs().pairs(), sortedExpected);

    world = build(false);
    EXPECT_EQ(world->allowedCollisions().reason(body("Side"), body("Upper")),
              AllowedReason::Checked);
    EXPECT_EQ(world->allPairs().size(), 3u);
}

TEST_F(BoxBotWorld, HandComputedVerdictsAndDistances)
{
    world = build(true);
    model::RobotData data(*robot);
    // q = 0: Side and Tip 1 mm apart (y 15 against 14), nothing collides.
    const collision::WorldCollisionResult free = world->collide(data);
    EXPECT_FALSE(free.collision);
    EXPECT_TRUE(free.pairs.empty());
    const collision::WorldDistanceResult d = world->distance(data);
    ASSERT_TRUE(d.found());
    EXPECT_NEAR(d.distance, 1.0, 1e-4);
    EXPECT_EQ(d.pair,
              BodyPair(std::min(body("Side"), body("Tip")), std::max(body("Side"), body("Tip"))));
    const Eigen::Vector3d onSide = d.pair.first == body("Side") ? d.pointOnFirst : d.pointOnSecond;
    const Eigen::Vector3d onTip = d.pair.first == body("Side") ? d.pointOnSecond : d.pointOnFirst;
    EXPECT_NEAR(onSide.y(), 15.0, 1e-4);
    EXPECT_NEAR(onTip.y(), 14.0, 1e-4);
    EXPECT_NEAR((onSide - onTip).norm(), 1.0, 1e-4);
    // The margin makes the 1 mm gap count.
    collision::WorldCollisionRequest margin;
    margin.securityMargin = 1.5;
    EXPECT_TRUE(world->collide(data, margin).collision);
    margin.securityMargin = 0.5;
    EXPECT_FALSE(world->collide(data, margin).collision);

    // Base against Tip alone: 36 mm.
    const collision::PairSet baseTip =
        world->pairsBetween(world->group({"Base"}), world->group({"Tip"}));
    collision::WorldDistanceRequest request;
    request.scope.pairs = &baseTip;
    EXPECT_NEAR(world->distance(data, request).distance, 36.0, 1e-4);
    // An upper bound below the distance: nothing within it.
    request.upperBound = 20.0;
    EXPECT_FALSE(world->distance(data, request).found());

    // Tipping Tip towards +y (Joint about x, -0.2 rad) moves it into Side.
    setJoint(*robot, data, "Joint", -0.2);
    const collision::WorldCollisionResult hit = world->collide(data);
    EXPECT_TRUE(hit.collision);
    ASSERT_EQ(hit.pairs.size(), 1u);
    EXPECT_EQ(world->body(hit.pairs[0].first).name + "-" + world->body(hit.pairs[0].second).name,
              body("Side") < body("Tip") ? "Side-Tip" : "Tip-Side");
    EXPECT_EQ(world->distance(data).distance, 0.0);
    collision::WorldCollisionRequest contacts;
    contacts.computeContacts = true;
    contacts.maxContactsPerPair = 4;
    const collision::WorldCollisionResult withContacts = world->collide(data, contacts);
    ASSERT_EQ(withContacts.contacts.size(), 1u);
    ASSERT_FALSE(withContacts.contacts[0].contacts.empty());
    for (const collision::Contact& c : withContacts.contacts[0].contacts)
    {
        // On Side's face y = 15 or inside both boxes: between y 14.9 and Tip's far side.
        EXPECT_GT(c.position.y(), 14.0);
        EXPECT_GT(c.position.z(), 49.0);
    }

    // Without the IgnoreCollision entry, Upper and Side overlap by 5 mm at every q.
    world = build(false);
    model::RobotData zero(*robot);
    collision::WorldCollisionRequest all;
    all.stopAtFirst = false;
    const collision::WorldCollisionResult both = world->collide(zero, all);
    ASSERT_EQ(both.pairs.size(), 1u);
    EXPECT_EQ(both.pairs[0], BodyPair(std::min(body("Upper"), body("Side")),
                                      std::max(body("Upper"), body("Side"))));
}

TEST_F(BoxBotWorld, ObstaclesObjectsAndAttachedObjects)
{
    robot = test::boxBot(true);
    collision::CollisionWorldBuilder builder(pqp());
    builder.setRobot(robot);
    // A 20 mm cube 60 mm beside Tip's centre, and a second obstacle touching the first.
    const BodyIndex wall =
        builder.addObstacle("wall", cubeMesh(20), math::translation({0, -60, 100}));
    const BodyIndex wall2 =
        builder.addObstacle("wall2", cubeMesh(20), math::translation({0, -75, 100}));
    const BodyIndex ball = builder.addObject("ball", cubeMesh(10), math::translation({500, 0, 0}));
    const BodyIndex held = builder.attachObject(
        "held", cubeMesh(20), "Tip", math::translation({0, 0, std::sqrt(4500.0) - 30.0}));
    world = builder.build();
    EXPECT_EQ(world->numberOfObjects(), 2u);
    const collision::AllowedCollisionMatrix& acm = world->allowedCollisions();
    EXPECT_EQ(acm.reason(wall, wall2), AllowedReason::FixedTogether);
    EXPECT_EQ(acm.reason(held, body("Tip")), AllowedReason::Adjacent);
    EXPECT_EQ(acm.reason(held, body("Side")), AllowedReason::Checked);
    EXPECT_EQ(acm.reason(ball, wall), AllowedReason::Checked);

    model::RobotData data(*robot);
    // The wall (y -70..-50, z 90..110) is 30 mm from Upper's -y face (y -20, z up to 90), 36 mm
    // from Tip's (y -14), 43.5 mm from the held cube (z 127..147). The robot against the scene:
    const collision::PairSet robotScene =
        world->pairsBetween(world->robotBodies(), world->environmentBodies());
    collision::WorldDistanceRequest request;
    request.scope.pairs = &robotScene;
    collision::WorldDistanceResult d = world->distance(data, request);
    EXPECT_NEAR(d.distance, 30.0, 1e-4);
    EXPECT_EQ(d.pair, BodyPair(std::min(body("Upper"), wall), std::max(body("Upper"), wall)));
    // The held cube follows Tip: sqrt(60^2 + 30^2) mm from Joint's axis, tipped by atan2(60, 30)
    // it sits on the wall's centre (0, -60, 100), turned against it, so their faces cross; turned,
    // it reaches into wall2 too.
    setJoint(*robot, data, "Joint", std::atan2(60.0, 30.0));
    EXPECT_NEAR(world->bodyPose(held, data).translation().y(), -60.0, 1e-9);
    EXPECT_NEAR(world->bodyPose(held, data).translation().z(), 100.0, 1e-9);
    collision::WorldCollisionRequest sceneOnly;
    sceneOnly.scope.pairs = &robotScene;
    sceneOnly.stopAtFirst = false;
    const collision::WorldCollisionResult heldHits = world->collide(data, sceneOnly);
    const std::vector<BodyPair> expectedHits = {{std::min(held, wall), std::max(held, wall)},
                                                {std::min(held, wall2), std::max(held, wall2)}};
    EXPECT_EQ(heldHits.pairs, expectedHits);

    // A movable object where a query says it is: through Base's top face (z = 50).
    model::RobotData zero(*robot);
    std::vector<Pose> objectPoses = {math::translation({0, 0, 50}), Pose::Identity()};
    collision::WorldCollisionRequest at;
    at.scope.objectPoses = &objectPoses;
    at.stopAtFirst = false;
    objectPoses[world->body(held).objectSlot] = Pose::Identity(); // ignored: held follows Tip
    const collision::WorldCollisionResult hits = world->collide(zero, at);
    ASSERT_TRUE(hits.collision);
    EXPECT_NE(std::find(hits.pairs.begin(), hits.pairs.end(),
                        BodyPair(std::min(ball, body("Base")), std::max(ball, body("Base")))),
              hits.pairs.end());
    EXPECT_FALSE(world->collide(zero).collision); // at its own pose the ball is 500 mm away
}

TEST_F(BoxBotWorld, BadInputIsRefusedWithTheReason)
{
    world = build(true);
    model::RobotData wrong;
    try
    {
        world->collide(wrong);
        FAIL() << "a RobotData of another size was accepted";
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(
                      "expected a RobotData of robot 'BoxBot' with 5 node poses, got 0"),
                  std::string::npos)
            << e.what();
    }
    model::RobotData data(*robot);
    std::vector<Pose> tooMany(3);
    collision::WorldCollisionRequest request;
    request.scope.objectPoses = &tooMany;
    EXPECT_THROW(world->collide(data, request), Exception);
    request = {};
    request.securityMargin = -1.0;
    EXPECT_THROW(world->collide(data, request), Exception);
    collision::WorldDistanceRequest nan;
    nan.upperBound = std::nan("");
    EXPECT_THROW(world->distance(data, nan), Exception);
    EXPECT_THROW(world->findBody("Nope"), Exception);
    EXPECT_THROW(world->bodiesOfNodes(std::vector<std::string>{"Nope"}), Exception);

    collision::CollisionWorldBuilder builder(pqp());
    builder.setRobot(robot);
    EXPECT_THROW(builder.setRobot(robot), Exception);
    builder.allow("Base", "Nope");
    EXPECT_THROW(builder.build(), Exception);
    collision::CollisionWorldBuilder empty(pqp());
    EXPECT_THROW(
        empty.addObstacle("none", std::make_shared<const geometry::TriMesh>(), Pose::Identity()),
        Exception);
    empty.attachObject("held", cubeMesh(1), "Tip", Pose::Identity());
    EXPECT_THROW(empty.build(), Exception) << "attached to a node, but there is no robot";
    EXPECT_THROW(collision::CollisionWorldBuilder(nullptr), Exception);
}

TEST_F(BoxBotWorld, SampledPairsRoundTripAndDoNotDependOnThreads)
{
    world = build(true);
    collision::AllowedPairSampling sampling;
    sampling.samples = 400;
    sampling.seed = 7;
    sampling.threads = 1;
    const collision::SampledAllowedPairs one = collision::sampleAllowedPairs(*world, sampling);
    sampling.threads = 3;
    std::size_t lastReport = 0;
    sampling.progress = [&](std::size_t done, std::size_t total)
    {
        EXPECT_EQ(total, 400u);
        EXPECT_GE(done, lastReport);
        lastReport = done;
    };
    const collision::SampledAllowedPairs three = collision::sampleAllowedPairs(*world, sampling);
    EXPECT_EQ(lastReport, 400u);
    ASSERT_EQ(one.pairs.size(), three.pairs.size());
    for (std::size_t i = 0; i < one.pairs.size(); ++i)
    {
        EXPECT_EQ(one.pairs[i].first, three.pairs[i].first);
        EXPECT_EQ(one.pairs[i].second, three.pairs[i].second);
        EXPECT_EQ(one.pairs[i].reason, three.pairs[i].reason);
    }
    // Base and Tip are 36 mm apart at q = 0 and the joints reach at most 90 degrees: Tip (on a
    // 30 mm lever, half-diagonal 24 mm) never comes down to Base's top at z = 50.
    bool baseTipNever = false;
    for (const collision::SampledPair& pair : one.pairs)
        if ((pair.first == "Base" && pair.second == "Tip") ||
            (pair.first == "Tip" && pair.second == "Base"))
            baseTipNever = pair.reason == AllowedReason::NeverCollide;
    EXPECT_TRUE(baseTipNever);

    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "simox_world_acm.txt";
    collision::saveSampledAllowedPairs(file.string(), one);
    const collision::SampledAllowedPairs loaded = collision::loadSampledAllowedPairs(file.string());
    EXPECT_EQ(loaded.robot, "BoxBot");
    EXPECT_EQ(loaded.samples, 400u);
    EXPECT_EQ(loaded.seed, 7u);
    ASSERT_EQ(loaded.pairs.size(), one.pairs.size());

    collision::CollisionWorldBuilder builder(pqp());
    builder.setRobot(robot);
    builder.allowSampled(loaded);
    const collision::CollisionWorldPtr pruned = builder.build();
    EXPECT_EQ(pruned->allowedCollisions().reason(pruned->findBody("Base"), pruned->findBody("Tip")),
              AllowedReason::NeverCollide);
    EXPECT_EQ(pruned->allPairs().size(), world->allPairs().size() - one.pairs.size());

    // A damaged file names its line.
    {
        std::ofstream out(file);
        out << "# simox allowed collisions 1\nrobot\tBoxBot\nsometimes\tBase\tTip\n";
    }
    try
    {
        collision::loadSampledAllowedPairs(file.string());
        FAIL() << "a bad line was accepted";
    }
    catch (const Exception& e)
    {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_EQ(e.line(), 3);
    }
    {
        std::ofstream out(file);
        out << "robot\tBoxBot\n";
    }
    EXPECT_THROW(collision::loadSampledAllowedPairs(file.string()), Exception);
    std::filesystem::remove(file);
    // Names the world does not have are an error when the world is built.
    collision::SampledAllowedPairs stale = one;
    stale.pairs.push_back({"Base", "Gone", AllowedReason::NeverCollide});
    collision::CollisionWorldBuilder staleBuilder(pqp());
    staleBuilder.setRobot(robot);
    staleBuilder.allowSampled(stale);
    EXPECT_THROW(staleBuilder.build(), Exception);
}

TEST_F(BoxBotWorld, RobotStateValidityCheckerUsesLimitsAndTheWorld)
{
    world = build(true);
    const model::NodeIndex joint = robot->findNode("Joint");
    const model::NodeIndex side = robot->findNode("Side");
    const planning::RobotStateValidityChecker checker(world, {joint, side},
                                                      model::RobotData(*robot));
    auto state = [](double a, double b)
    {
        planning::State s(2);
        s << a, b;
        return s;
    };
    EXPECT_TRUE(checker.isValid(state(0.0, 0.0)));
    EXPECT_FALSE(checker.isValid(state(-0.2, 0.0))) << "Tip tipped into Side";
    EXPECT_TRUE(checker.isValid(state(0.2, 0.0))) << "Tip tipped away from Side";
    EXPECT_FALSE(checker.isValid(state(0.0, 1.7))) << "beyond Side's 90 degree limit";
    EXPECT_FALSE(checker.isValid(state(std::nan(""), 0.0)));
    EXPECT_TRUE(checker.withinLimits(state(M_PI / 2, -M_PI / 2)));
    EXPECT_THROW(checker.isValid(planning::State::Zero(3)), Exception);
    EXPECT_NEAR(checker.dataAt(state(-0.2, 0.0)).q[robot->node(joint).jointIndex], -0.2, 1e-12);
    EXPECT_THROW(planning::RobotStateValidityChecker(world, {robot->findNode("Base")},
                                                     model::RobotData(*robot)),
                 Exception)
        << "Base does not move";

    // Only the pairs given: Side against Tip no longer counts when only Base-Tip is checked.
    const collision::PairSet baseTip =
        world->pairsBetween(world->group({"Base"}), world->group({"Tip"}));
    const planning::RobotStateValidityChecker onlyBase(world, {joint, side},
                                                       model::RobotData(*robot), baseTip);
    EXPECT_TRUE(onlyBase.isValid(state(-0.2, 0.0)));

    // Many threads, one checker: the same verdicts as one thread.
    std::mt19937_64 generator(5);
    std::vector<planning::State> states;
    for (int i = 0; i < 2000; ++i)
        states.push_back(state(std::uniform_real_distribution<double>(-1.7, 1.7)(generator),
                               std::uniform_real_distribution<double>(-1.7, 1.7)(generator)));
    std::vector<char> serial;
    for (const planning::State& s : states)
        serial.push_back(checker.isValid(s) ? 1 : 0);
    EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 100);
    EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 100);
    std::vector<std::vector<char>> parallel(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                // Interleaved with another checker on the same thread, so that the per-thread
                // copy must follow the checker asked.
                for (const planning::State& s : states)
                {
                    parallel[t].push_back(checker.isValid(s) ? 1 : 0);
                    (void)onlyBase.isValid(s);
                }
            });
    for (std::thread& thread : threads)
        thread.join();
    for (int t = 0; t < 4; ++t)
        EXPECT_EQ(parallel[t], serial) << "thread " << t;
}

TEST(PlaneContacts, VerticesOnOrBelowThePlaneWithTheirDepth)
{
    const auto cube = cubeMesh(10); // 8 corners at +-5
    // Resting on z = 0: the four bottom corners, depth 0.
    std::vector<collision::Contact> contacts =
        collision::planeContacts(*cube, math::translation({0, 0, 5}), Eigen::Vector3d::Zero(),
                                 Eigen::Vector3d::UnitZ(), 1.0);
    ASSERT_EQ(contacts.size(), 4u);
    for (const collision::Contact& c : contacts)
    {
        EXPECT_NEAR(c.position.z(), 0.0, 1e-9);
        EXPECT_EQ(c.normal, Eigen::Vector3d::UnitZ());
        EXPECT_EQ(c.penetrationDepth, 0.0);
    }
    // Sunk 2 mm: the same corners, 2 mm deep; lifted 3 mm: none within 1 mm.
    contacts = collision::planeContacts(*cube, math::translation({0, 0, 3}),
                                        Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0);
    ASSERT_EQ(contacts.size(), 4u);
    EXPECT_NEAR(contacts[0].penetrationDepth, 2.0, 1e-9);
    EXPECT_TRUE(collision::planeContacts(*cube, math::translation({0, 0, 8}),
                                         Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0)
                    .empty());
    EXPECT_THROW(collision::planeContacts(*cube, Pose::Identity(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d(0, 0, 2), 1.0),
                 Exception);
}
