// Pair filtering of set queries: adjacent links and IgnoreCollision entries of a robot are
// skipped; explicit model-model checks and pairs of other objects are not.

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SelfCollisionFilter.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <string>

using namespace VirtualRobot;

namespace
{

/// Base, a 100 mm cube at the origin, with children Upper and Side (40 mm cubes) and, below
/// Upper, a frame without geometry (Joint) carrying Tip (a 28 mm cube). The boxes in the global
/// frame: Base [-50, 50]^3; Upper x, y [-20, 20], z [50, 90]; Side x [-20, 20], y [15, 55],
/// z [50, 90]; Tip x, y [-14, 14], z [86, 114]. So Base touches Upper and Side, Upper and Side
/// overlap by 5 mm in y, Upper and Tip by 4 mm in z, Side and Tip are 1 mm apart, Base and Tip
/// 36 mm. Side may name Upper in an IgnoreCollision entry.
std::string robotXml(bool ignoreSideUpper)
{
    auto cube = [](const char* name, double size, double x, double y, double z,
                   const std::string& children, const std::string& physics)
    {
        return std::string("<RobotNode name=\"") + name + "\"><Transform><Translation x=\"" +
               std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" z=\"" + std::to_string(z) +
               "\"/></Transform><Visualization><Primitives><Box width=\"" + std::to_string(size) +
               "\" height=\"" + std::to_string(size) + "\" depth=\"" + std::to_string(size) +
               "\"/></Primitives><UseAsCollisionModel/></Visualization>" + physics + children +
               "</RobotNode>";
    };
    const std::string ignore =
        ignoreSideUpper ? "<Physics><IgnoreCollision name=\"Upper\"/></Physics>" : "";
    return "<Robot Type=\"FilterBot\" RootNode=\"Base\">" +
           cube("Base", 100, 0, 0, 0, "<Child name=\"Upper\"/><Child name=\"Side\"/>", "") +
           cube("Upper", 40, 0, 0, 70, "<Child name=\"Joint\"/>", "") +
           cube("Side", 40, 0, 35, 70, "", ignore) +
           "<RobotNode name=\"Joint\"><Child name=\"Tip\"/></RobotNode>" +
           cube("Tip", 28, 0, 0, 30, "", "") + "</Robot>";
}

} // namespace

TEST(SelfCollisionFilter, AdjacentLinksAndIgnoreCollisionAreSkippedInSetQueries)
{
    for (bool ignore : {false, true})
    {
        SCOPED_TRACE(ignore ? "Side ignores Upper" : "no IgnoreCollision");
        const RobotPtr robot = RobotIO::createRobotFromString(robotXml(ignore));
        const RobotNodePtr base = robot->getRobotNode("Base");
        const RobotNodePtr upper = robot->getRobotNode("Upper");
        const RobotNodePtr side = robot->getRobotNode("Side");
        const RobotNodePtr tip = robot->getRobotNode("Tip");
        CollisionChecker checker;
        // Hand-checked geometry: every listed pair overlaps or touches.
        EXPECT_TRUE(checker.checkCollision(base, upper)); // z = 50 faces touch
        EXPECT_TRUE(checker.checkCollision(base, side));  // z = 50 faces touch
        EXPECT_TRUE(checker.checkCollision(upper, side)); // 5 mm overlap in y
        EXPECT_TRUE(checker.checkCollision(upper, tip));  // 4 mm overlap in z
        EXPECT_NEAR(checker.calculateDistance(side, tip), 1.0f, 1e-3f);
        // Parent and child; through the frame without geometry; siblings only when ignored.
        EXPECT_TRUE(isIgnoredCollisionPair(base.get(), upper.get()));
        EXPECT_TRUE(isIgnoredCollisionPair(side.get(), base.get()));
        EXPECT_TRUE(isIgnoredCollisionPair(tip.get(), upper.get()));
        EXPECT_EQ(isIgnoredCollisionPair(upper.get(), side.get()), ignore);
        EXPECT_EQ(isIgnoredCollisionPair(side.get(), upper.get()), ignore);
        EXPECT_FALSE(isIgnoredCollisionPair(base.get(), tip.get()));

        auto all = RobotNodeSet::createRobotNodeSet(robot, "all", {"Base", "Upper", "Side", "Tip"});
        // Self collision of the whole robot: only Upper-Side is a real collision.
        EXPECT_EQ(checker.checkCollision(all, all), !ignore);
        EXPECT_NEAR(checker.calculateDistance(all, all), ignore ? 1.0f : 0.0f, 1e-3f);
        CDManager manager(std::make_shared<CollisionChecker>());
        manager.addCollisionPair(all, all);
        EXPECT_EQ(manager.isInCollision(), !ignore);
        // Sets that hold only adjacent pairs never collide.
        auto chain = RobotNodeSet::createRobotNodeSet(robot, "chain", {"Base", "Upper", "Tip"});
        EXPECT_FALSE(checker.checkCollision(chain, chain));
        EXPECT_NEAR(checker.calculateDistance(chain, chain), 36.0f, 1e-3f); // Base-Tip

        // Objects of another kind are never filtered.
        ObstaclePtr box = Obstacle::createBox(10, 10, 10);
        EXPECT_FALSE(isIgnoredCollisionPair(box.get(), base.get()));
    }
}
