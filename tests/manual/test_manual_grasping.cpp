// The manual's chapter 5 (GraspStudio) written the way its snippets read: 5.1 load a robot, its
// end effector with a preshape and an object; 5.2 the wrench-space measure, the surface-normal
// approach, a grasp set and the generic planner (force closure required); 5.3 plan, place the cloned hand at a grasp, read the quality, close the hand; 5.4 a
// new object with the planned set saved to XML. For ArmarIII's left and right hands and the
// shared wok, rice box and water bottle; every grasp reported valid is force closure again when
// the hand is put at the grasp read back from the saved file and closed.

#include "manual_test_support.hpp"

#include <GraspPlanning/ApproachMovementSurfaceNormal.h>
#include <GraspPlanning/GraspPlanner/GenericGraspPlanner.h>
#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>
#include <GraspPlanning/GraspStudio.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <temp_dir.hpp>

#include <iostream>

namespace
{
using namespace manual_test;
using VirtualRobot::ObjectIO;

struct Case
{
    const char* eef;
    const char* objectFile;
};

class ManualGraspPlanning : public ::testing::TestWithParam<Case>
{
  protected:
    /// ArmarIII, loaded once for every case (its collision model: the grasps need no more).
    static VirtualRobot::RobotPtr loadArmar()
    {
        static const VirtualRobot::RobotPtr armar = VirtualRobot::RobotIO::loadRobot(
            sharedSimox("robots/ArmarIII/ArmarIII.xml"), VirtualRobot::RobotIO::eCollisionModel);
        return armar->clone();
    }

    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
        const simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(simox::plugin::Config());
        SIMOX_REQUIRE_PLUGIN(registry, "mesh-loader", "coin", "ArmarIII and the objects are .iv / .wrl files");
    }
};

} // namespace

TEST_P(ManualGraspPlanning, PlanStoreAndReplayForceClosureGrasps)
{
    const Case c = GetParam();
    // 5.1: load robot (RobotIO::loadRobot(filename), once for all cases), get end effector, set
    // a preshape of the eef's XML definition.
    VirtualRobot::RobotPtr robot = loadArmar();
    ASSERT_TRUE(robot);
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector(c.eef);
    ASSERT_TRUE(eef);
    ASSERT_TRUE(eef->setPreshape("Power Preshape"));
    // load object
    VirtualRobot::ManipulationObjectPtr object =
        ObjectIO::loadManipulationObject(sharedSimox(c.objectFile));
    ASSERT_TRUE(object);

    // 5.2: the quality measure and the approach generator, a grasp set, the planner (the
    // manual asks for a minimum quality of 0.2; with cones of atan(0.35) the shared objects'
    // epsilons are smaller, so force closure alone is asked here, as the manual's comment
    // "the grasps have to be force-closure").
    GraspStudio::GraspQualityMeasureWrenchSpacePtr qualityMeasure(
        new GraspStudio::GraspQualityMeasureWrenchSpace(object));
    EXPECT_TRUE(qualityMeasure->calculateObjectProperties());
    EXPECT_GT(qualityMeasure->getOWSMinOffset(), 0.0f);
    GraspStudio::ApproachMovementSurfaceNormalPtr approach(
        new GraspStudio::ApproachMovementSurfaceNormal(object, eef, "Power Preshape"));
    VirtualRobot::RobotPtr eefCloned = approach->getEEFRobotClone();
    ASSERT_TRUE(eefCloned);
    VirtualRobot::GraspSetPtr grasps(
        new VirtualRobot::GraspSet("my_new_grasp_set", robot->getType(), eef->getName()));
    GraspStudio::GenericGraspPlannerPtr planner(
        new GraspStudio::GenericGraspPlanner(grasps, qualityMeasure, approach, 0.0f, true));

    // 5.3: plan within a time limit.
    int graspsPlanned = planner->plan(2, 30000);
    std::cout << c.eef << " on " << c.objectFile << ": " << planner->getEvaluation().toString()
              << '\n';
    ASSERT_EQ(graspsPlanned, 2);
    ASSERT_EQ(grasps->getSize(), 2u);
    Eigen::Matrix4f mGrasp = grasps->getGrasp(0)->getTcpPoseGlobal(object->getGlobalPose());
    eefCloned->setGlobalPoseForRobotNode(eefCloned->getEndEffector(c.eef)->getTcp(), mGrasp);
    EXPECT_TRUE(eefCloned->getEndEffector(c.eef)->getTcp()->getGlobalPose().isApprox(mGrasp, 1e-4f));
    float qual = qualityMeasure->getGraspQuality();
    bool isFC = qualityMeasure->isGraspForceClosure();
    EXPECT_TRUE(isFC);
    EXPECT_NEAR(qual, grasps->getGrasp(1)->getQuality(), 1e-6f); // the last one rated
    std::vector<VirtualRobot::EndEffector::ContactInfo> contacts =
        eefCloned->getEndEffector(c.eef)->closeActors(object);
    EXPECT_GE(contacts.size(), 2u);

    // 5.4: a new object with cloned geometry and the planned grasps, saved to XML.
    VirtualRobot::ManipulationObjectPtr newObject(new VirtualRobot::ManipulationObject(
        object->getName(), object->getVisualization()->clone(),
        object->getCollisionModel()->clone()));
    newObject->addGraspSet(grasps);
    simox::test::TempDir dir;
    const std::string saved = (dir.path / "ObjectWithGraspSet.xml").string();
    ASSERT_TRUE(ObjectIO::saveManipulationObject(newObject, saved));

    // Every grasp read back is force closure when the open hand is put at it and closed.
    VirtualRobot::ManipulationObjectPtr reloaded = ObjectIO::loadManipulationObject(saved);
    ASSERT_TRUE(reloaded);
    reloaded->setGlobalPose(object->getGlobalPose());
    VirtualRobot::GraspSetPtr read = reloaded->getGraspSet(robot->getType(), c.eef);
    ASSERT_TRUE(read);
    ASSERT_EQ(read->getSize(), 2u);
    GraspStudio::GraspQualityMeasureWrenchSpace check(reloaded);
    for (const VirtualRobot::GraspPtr& g : read->getGrasps())
    {
        SCOPED_TRACE(g->getName());
        EXPECT_EQ(g->getCreationMethod(), "Simox - GraspStudio - GraspWrenchSpace");
        VirtualRobot::RobotPtr hand = robot->clone();
        VirtualRobot::EndEffectorPtr e = hand->getEndEffector(c.eef);
        ASSERT_TRUE(e->setPreshape("Power Preshape"));
        hand->setGlobalPoseForRobotNode(e->getTcp(), g->getTcpPoseGlobal(reloaded->getGlobalPose()));
        std::vector<VirtualRobot::EndEffector::ContactInfo> replayed = e->closeActors(reloaded);
        // The palm's contacts as the planner adds them (Simox's approach direction points away
        // from the object: the GCP's -z).
        const Eigen::Vector3f gcpZ = e->getGCP()->getGlobalPose().block<3, 1>(0, 2);
        e->addStaticPartContacts(reloaded, replayed, -gcpZ);
        check.setContactPoints(replayed);
        EXPECT_TRUE(check.isGraspForceClosure()) << check.getReason();
        EXPECT_NEAR(check.getGraspQuality(), g->getQuality(), 0.05f * g->getQuality() + 1e-4f);
    }
}

INSTANTIATE_TEST_SUITE_P(ArmarIIIHands, ManualGraspPlanning,
                         ::testing::Values(Case{"Hand L", "objects/wok.xml"},
                                           Case{"Hand L", "objects/riceBox.xml"},
                                           Case{"Hand R", "objects/WaterBottle.xml"}),
                         [](const auto& param)
                         {
                             const std::string file = param.param.objectFile;
                             return std::string(param.param.eef[5] == 'L' ? "Left" : "Right") +
                                    file.substr(8, file.size() - 12);
                         });
