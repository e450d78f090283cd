// EndEffector::closeActors on the demo hand (data/robots/demo_arm/demo_hand.xml, EEF "Hand"):
// closing on the demo ball stops each finger at contact, the contacts lie on the ball, and a
// hand closing on nothing runs every joint to its limit or to a self-collision.

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/EndEffector/EndEffectorActor.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <map>
#include <string>

using namespace VirtualRobot;

namespace
{

std::string dataFile(const std::string& relative)
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/" + relative;
}

struct DemoHand : ::testing::Test
{
    RobotPtr robot = RobotIO::loadRobot(dataFile("robots/demo_arm/demo_hand.xml"));
    EndEffectorPtr hand = robot->getEndEffector("Hand");
    ManipulationObjectPtr ball = ObjectIO::loadManipulationObject(dataFile("objects/ball.xml"));
    // The palm's top is at z = 80 (HandBase at z = 10, palm 70 deep); the fingers' inner faces
    // are at y = -35 and y = +35. The ball (r = 30) sits between them, 10 mm above the palm.
    const Eigen::Vector3f ballCentre{0.0f, 0.0f, 120.0f};
    static constexpr float kStep = 0.02f;
    static constexpr float kRadius = 30.0f;

    void SetUp() override
    {
        ASSERT_TRUE(hand);
        Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
        pose.block<3, 1>(0, 3) = ballCentre;
        ball->setGlobalPose(pose);
        hand->openActors();
    }

    bool collidesWithBall()
    {
        CollisionChecker checker;
        for (const CollisionModelPtr& model : hand->getCollisionModels())
            if (checker.checkCollision(model, ball->getCollisionModel()))
                return true;
        return false;
    }
};

} // namespace

TEST_F(DemoHand, FingersStopAtTheBallWithContactsOnItsSurface)
{
    ASSERT_FALSE(collidesWithBall());
    const std::vector<EndEffector::ContactInfo> contacts = hand->closeActors(ball, kStep);
    ASSERT_FALSE(contacts.empty());
    std::map<std::string, int> perActor;
    for (const EndEffector::ContactInfo& c : contacts)
    {
        SCOPED_TRACE(c.robotNode->getName());
        ++perActor[c.actor->getName()];
        EXPECT_EQ(c.obstacle, ball);
        EXPECT_EQ(c.eef, hand);
        EXPECT_TRUE(c.actor->hasNode(c.robotNode));
        // Measured with the blocked step undone: a small positive gap, less than one step's
        // motion of a finger point (0.02 rad at most 140 mm from the first joint: 2.8 mm).
        EXPECT_GT(c.distance, 0.0f);
        EXPECT_LT(c.distance, kStep * 140.0f);
        EXPECT_NEAR((c.contactPointFingerGlobal - c.contactPointObstacleGlobal).norm(), c.distance,
                    1e-3f);
        // On the ball's (tessellated) surface.
        EXPECT_NEAR((c.contactPointObstacleGlobal - ballCentre).norm(), kRadius, 0.5f);
        // Local points are in the ball's frame (centred at ballCentre, not rotated).
        EXPECT_NEAR(
            (c.contactPointObstacleLocal + ballCentre - c.contactPointObstacleGlobal).norm(), 0.0f,
            1e-3f);
        EXPECT_NEAR((c.contactPointFingerLocal + ballCentre - c.contactPointFingerGlobal).norm(),
                    0.0f, 1e-3f);
        // The finger would move towards the ball with one more step.
        EXPECT_NEAR(c.approachDirectionGlobal.norm(), 1.0f, 1e-4f);
        EXPECT_GT(c.approachDirectionGlobal.dot(c.contactPointObstacleGlobal -
                                                c.contactPointFingerGlobal),
                  0.0f);
    }
    // Every finger reaches the ball; one contact per (finger part, obstacle).
    EXPECT_GE(perActor["Thumb"], 1);
    EXPECT_GE(perActor["Index"], 1);
    EXPECT_GE(perActor["Middle"], 1);
    for (std::size_t i = 0; i < contacts.size(); ++i)
        for (std::size_t j = i + 1; j < contacts.size(); ++j)
        {
            EXPECT_FALSE(contacts[i].robotNode == contacts[j].robotNode);
        }
    // No penetration at all: every blocked step was undone.
    EXPECT_FALSE(collidesWithBall());
    // Closing again from here moves nothing and finds the same contacts.
    std::vector<float> closed;
    for (const RobotNodePtr& n : hand->getAllNodes())
        closed.push_back(n->getJointValue());
    EXPECT_EQ(hand->closeActors(ball, kStep).size(), contacts.size());
    std::size_t k = 0;
    for (const RobotNodePtr& n : hand->getAllNodes())
    {
        EXPECT_FLOAT_EQ(n->getJointValue(), closed[k++]) << n->getName();
    }
}

TEST_F(DemoHand, WithoutObstaclesEveryJointReachesItsLimitOrASelfCollision)
{
    EXPECT_TRUE(hand->closeActors(SceneObjectSetPtr(), kStep).empty());
    CollisionChecker checker;
    for (const EndEffectorActorPtr& actor : hand->getActors())
        for (const EndEffectorActor::ActorDefinition& d : actor->getDefinition())
        {
            SCOPED_TRACE(d.robotNode->getName());
            const RobotNodePtr& node = d.robotNode;
            if (node->getJointValue() >= node->getJointLimitHi() - 1e-6f)
                continue; // closed fully
            // Blocked: one more step makes a body of its actor touch the palm or another actor.
            const float value = node->getJointValue();
            node->setJointValue(value + kStep * d.directionAndSpeed);
            bool blocked = false;
            for (const RobotNodePtr& body : actor->getRobotNodes())
                for (const RobotNodePtr& other : hand->getAllNodes())
                {
                    if (actor->hasNode(other) || !body->getCollisionModel() ||
                        !other->getCollisionModel())
                    {
                        continue;
                    }
                    blocked = blocked || checker.checkCollision(body, other);
                }
            node->setJointValue(value);
            EXPECT_TRUE(blocked);
        }
}

TEST_F(DemoHand, BadStepSizesAreRefused)
{
    EXPECT_THROW(hand->closeActors(ball, 0.0f), VirtualRobotException);
    EXPECT_THROW(hand->closeActors(ball, -0.02f), VirtualRobotException);
    EXPECT_THROW(hand->closeActors(ball, std::nanf("")), VirtualRobotException);
}
