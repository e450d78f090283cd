// ObjectIO: every shipped object file, grasps, round trips and bad input (spec 6, 7, 11).

#include "pose_expectations.hpp"
#include "temp_dir.hpp"
#include "xml_file_text.hpp"

#include <shared_data.hpp>

#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <vector>

namespace fs = std::filesystem;
using namespace VirtualRobot;
using simox::test::countTags;
using simox::test::expectLoadError;
using simox::test::lineOf;
using simox::test::readText;

namespace
{
using simox::test::expectPoseNear;
using simox::test::TempDir;

const fs::path kObjects = simox::test::testDataDir() / "objects";

ObjectIO::LoadOptions quietOptions(std::vector<simox::Warning>* warnings = nullptr)
{
    ObjectIO::LoadOptions options;
    options.warnings =
        warnings ? simox::collectingWarningSink(*warnings) : [](const simox::Warning&) {};
    return options;
}



std::string rootTagOf(const std::string& text)
{
    std::smatch m;
    const std::string clean = simox::test::withoutComments(text);
    static const std::regex root("<([A-Za-z]+)[\\s>]");
    std::string::const_iterator from = clean.begin();
    while (std::regex_search(from, clean.cend(), m, root))
    {
        if (m[1] != "xml")
            return m[1];
        from = m[0].second;
    }
    return "";
}

std::string rootNameOf(const std::string& text)
{
    std::smatch m;
    static const std::regex name(
        "<(ManipulationObject|Obstacle)\\s+name\\s*=\\s*['\"]([^'\"]*)['\"]");
    const std::string clean = simox::test::withoutComments(text);
    return std::regex_search(clean, m, name) ? std::string(m[2]) : std::string();
}

class SharedData : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        RuntimeEnvironment::addDataPath(simox::test::sharedPath("data/simox").string(), true);
    }
};

} // namespace

// Every object file below objects/ and environment/ loads, with as many grasp sets, grasps and
// grasp configurations as the file's text has.
TEST_F(SharedData, EveryObjectFileLoadsWithTheCountsOfItsText)
{
    SIMOX_REQUIRE_SHARED("data/simox/objects");
    SIMOX_REQUIRE_SHARED("data/simox/environment");
    int loaded = 0;
    for (const char* folder : {"data/simox/objects", "data/simox/environment"})
        for (const auto& entry : fs::recursive_directory_iterator(simox::test::sharedPath(folder)))
        {
            if (entry.path().extension() != ".xml")
                continue;
            const std::string text = readText(entry.path());
            const std::string root = rootTagOf(text);
            if (root == "Scene")
                continue; // environment/KitchenKK.xml: a scene, loaded by the scene tests
            SCOPED_TRACE(entry.path().string());
            std::vector<simox::Warning> warnings;
            if (root == "Obstacle")
            {
                ObstaclePtr o =
                    ObjectIO::loadObstacle(entry.path().string(), quietOptions(&warnings));
                ASSERT_TRUE(o);
                EXPECT_EQ(o->getName(), rootNameOf(text));
                ++loaded;
                continue;
            }
            ASSERT_EQ(root, "ManipulationObject");
            ManipulationObjectPtr o =
                ObjectIO::loadManipulationObject(entry.path().string(), quietOptions(&warnings));
            ASSERT_TRUE(o);
            EXPECT_EQ(o->getName(), rootNameOf(text));
            std::size_t grasps = 0, configurations = 0;
            for (const GraspSetPtr& set : o->getGraspSets())
            {
                grasps += set->getSize();
                for (const GraspPtr& g : set->getGrasps())
                    configurations += g->getConfiguration().empty() ? 0 : 1;
            }
            EXPECT_EQ(o->getGraspSets().size(), countTags(text, "GraspSet"));
            EXPECT_EQ(grasps, countTags(text, "Grasp"));
            EXPECT_EQ(configurations, countTags(text, "Configuration"));
            // The visual is there whenever the file declares one and its mesh exists.
            if (countTags(text, "Visualization") > 0)
            {
                EXPECT_TRUE(o->getVisualization());
            }
            if (countTags(text, "UseAsCollisionModel") > 0 || countTags(text, "CollisionModel") > 0)
            {
                EXPECT_TRUE(o->getCollisionModel());
            }
            ++loaded;
        }
    EXPECT_GE(loaded, 20);
}

TEST_F(SharedData, PlateGraspsFromTheFile)
{
    SIMOX_REQUIRE_SHARED("data/simox/objects/plate.xml");
    const fs::path file = simox::test::sharedPath("data/simox/objects/plate.xml");
    ManipulationObjectPtr plate = ObjectIO::loadManipulationObject(file.string(), quietOptions());
    ASSERT_TRUE(plate);
    GraspSetPtr set = plate->getGraspSet("Armar3", "Hand L");
    ASSERT_TRUE(set);
    EXPECT_EQ(set->getName(), "GraspSet LeftHand");
    EXPECT_EQ(set->getSize(), countTags(readText(file), "Grasp"));
    GraspPtr g = set->getGrasp("Left Grasp1");
    ASSERT_TRUE(g);
    EXPECT_FLOAT_EQ(g->getQuality(), 1.0f);
    EXPECT_EQ(g->getCreationMethod(), "Manual");
    // The plate's mesh (iv/plate.iv, relative to the object file) is found and loaded.
    ASSERT_TRUE(plate->getVisualization());
    EXPECT_GT(plate->getVisualization()->getNumFaces(), 0);
}

// Grasp poses against matrices computed by hand from the file's numbers (spec 7):
// TCP pose for an object at G_obj is G_obj * T^-1, the object pose from a TCP pose is G_tcp * T.
TEST_F(SharedData, GraspPosesAgainstHandComputedMatrices)
{
    SIMOX_REQUIRE_SHARED("data/simox/objects/plate.xml");
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    ManipulationObjectPtr plate = ObjectIO::loadManipulationObject(
        simox::test::sharedPath("data/simox/objects/plate.xml").string(), quietOptions());
    GraspPtr g = plate->getGrasp("Left Grasp1");
    ASSERT_TRUE(g);
    // <row1 c1='-0.417998' c2='-0.421863' c3='-0.804555' c4='-91.8524'/> ... from plate.xml
    Eigen::Matrix4f t;
    t << -0.417998f, -0.421863f, -0.804555f, -91.8524f,  //
        -0.710354f, 0.703845f, -1.04308e-007f, 16.3282f, //
        0.566283f, 0.571519f, -0.593878f, 78.9597f,      //
        0, 0, 0, 1;
    expectPoseNear(g->getTransformation(), t, 1e-4, 1e-6);

    // Object at (100, 200, 300), turned 90 degrees about z.
    Eigen::Matrix4f object = Eigen::Matrix4f::Identity();
    object.block<3, 3>(0, 0) << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    object.block<3, 1>(0, 3) << 100, 200, 300;
    // T^-1 = [R^T, -R^T p]; R is orthonormal to the file's 6 digits.
    Eigen::Matrix4f tInverse = Eigen::Matrix4f::Identity();
    const Eigen::Matrix3f r = t.block<3, 3>(0, 0);
    tInverse.block<3, 3>(0, 0) = r.transpose();
    tInverse.block<3, 1>(0, 3) = -r.transpose() * t.block<3, 1>(0, 3);
    // Rz(90) * T^-1: rows of the rotation become (-row2, row1, row3), the translation likewise.
    Eigen::Matrix4f expectedTcp = Eigen::Matrix4f::Identity();
    for (int c = 0; c < 4; ++c)
    {
        expectedTcp(0, c) = -tInverse(1, c);
        expectedTcp(1, c) = tInverse(0, c);
        expectedTcp(2, c) = tInverse(2, c);
    }
    expectedTcp.block<3, 1>(0, 3) += Eigen::Vector3f(100, 200, 300);
    expectPoseNear(g->getTcpPoseGlobal(object), expectedTcp, 1e-3, 1e-5);
    // And back: the TCP pose reached gives the object pose.
    expectPoseNear(g->getObjectTargetPoseGlobal(expectedTcp), object, 1e-3, 1e-5);

    // getTargetPoseGlobal(robot) = G_tcp(Hand L) * T.
    RobotPtr armar = RobotIO::loadRobot("robots/ArmarIII/ArmarIII.xml", RobotIO::eStructure);
    ASSERT_TRUE(armar);
    EndEffectorPtr hand = armar->getEndEffector("Hand L");
    ASSERT_TRUE(hand);
    const Eigen::Matrix4f tcp = hand->getTcp()->getGlobalPose();
    Eigen::Matrix4f expectedObject = Eigen::Matrix4f::Identity();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col)
        {
            float sum = 0;
            for (int k = 0; k < 4; ++k)
                sum += tcp(row, k) * t(k, col);
            expectedObject(row, col) = sum;
        }
    expectPoseNear(g->getTargetPoseGlobal(armar), expectedObject, 1e-3, 1e-5);
}

TEST(ObjectIO, ReadsEverythingOfTheFixture)
{
    const fs::path file = kObjects / "box_with_grasps.xml";
    std::vector<simox::Warning> warnings;
    ManipulationObjectPtr box =
        ObjectIO::loadManipulationObject(file.string(), quietOptions(&warnings));
    EXPECT_TRUE(warnings.empty()) << warnings.front().toString();
    EXPECT_EQ(box->getName(), "TestBox");
    EXPECT_EQ(box->getFilename(), file.string());
    // Translation (100,-50,700), rpy (10,20,30) degrees: R = Rz(30) Ry(20) Rx(10).
    const float d = static_cast<float>(M_PI / 180.0);
    const Eigen::Matrix3f r = (Eigen::AngleAxisf(30 * d, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(20 * d, Eigen::Vector3f::UnitY()) *
                               Eigen::AngleAxisf(10 * d, Eigen::Vector3f::UnitX()))
                                  .toRotationMatrix();
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose.block<3, 3>(0, 0) = r;
    pose.block<3, 1>(0, 3) << 100, -50, 700;
    expectPoseNear(box->getGlobalPose(), pose);
    // The STL box (10 x 20 x 30, in metres as STL is) is both visual and collision model.
    ASSERT_TRUE(box->getVisualization());
    ASSERT_TRUE(box->getCollisionModel());
    EXPECT_EQ(box->getVisualization()->getNumFaces(), 12);
    EXPECT_EQ(box->getCollisionModel()->getTriMeshModel(),
              box->getVisualization()->getTriMeshModel());
    // Physics in the file's units: 250 g, CoM (1,2,3) mm.
    const Physics& p = box->getPhysics();
    EXPECT_FLOAT_EQ(p.massKg, 0.25f);
    EXPECT_EQ(p.comLocation, Physics::eCustom);
    EXPECT_TRUE(p.localCoM.isApprox(Eigen::Vector3f(1, 2, 3)));
    EXPECT_FLOAT_EQ(p.inertiaMatrix(1, 1), 0.02f);
    EXPECT_EQ(p.simType, Physics::eDynamic);
    EXPECT_FLOAT_EQ(p.friction, 0.7f);
    ASSERT_EQ(p.ignoreCollisions.size(), 1u);
    EXPECT_EQ(p.ignoreCollisions[0], "Table");

    const std::string text = readText(file);
    ASSERT_EQ(box->getGraspSets().size(), countTags(text, "GraspSet"));
    GraspSetPtr top = box->getGraspSet("Top grasps");
    ASSERT_TRUE(top);
    EXPECT_EQ(top->getRobotType(), "TestArm3");
    EXPECT_EQ(top->getEndEffector(), "Gripper");
    GraspPtr top1 = top->getGrasp("Top 1");
    ASSERT_TRUE(top1);
    EXPECT_FLOAT_EQ(top1->getQuality(), 0.75f);
    EXPECT_EQ(top1->getCreationMethod(), "manual");
    EXPECT_EQ(top1->getPreshapeName(), "open");
    const auto& config = top1->getConfiguration();
    ASSERT_EQ(config.size(), 3u);
    EXPECT_NEAR(config.at("Finger1"), 30 * M_PI / 180, 1e-6);
    EXPECT_FLOAT_EQ(config.at("Finger2"), 0.25f);
    EXPECT_FLOAT_EQ(config.at("Slide"), 12.5f);
    // Grasp attributes are optional: quality 0, creation "".
    GraspPtr top2 = top->getGrasp("Top 2");
    ASSERT_TRUE(top2);
    EXPECT_EQ(top2->getCreationMethod(), "");
    EXPECT_TRUE(top2->getConfiguration().empty());
    Eigen::Matrix4f t2;
    t2 << 0, -1, 0, 10, 1, 0, 0, -20, 0, 0, 1, 130, 0, 0, 0, 1;
    expectPoseNear(top2->getTransformation(), t2);
}

TEST(ObjectIO, RoundTripOfAnObjectWithGrasps)
{
    TempDir dir;
    ManipulationObjectPtr original = ObjectIO::loadManipulationObject(
        (kObjects / "box_with_grasps.xml").string(), quietOptions());
    const fs::path saved = dir.path / "saved.xml";
    ASSERT_TRUE(ObjectIO::saveManipulationObject(original, saved.string()));
    std::vector<simox::Warning> warnings;
    ManipulationObjectPtr copy =
        ObjectIO::loadManipulationObject(saved.string(), quietOptions(&warnings));
    EXPECT_TRUE(warnings.empty()) << warnings.front().toString();

    EXPECT_EQ(copy->getName(), original->getName());
    expectPoseNear(copy->getGlobalPose(), original->getGlobalPose());
    ASSERT_TRUE(copy->getVisualization());
    EXPECT_EQ(copy->getVisualization()->getNumFaces(), original->getVisualization()->getNumFaces());
    ASSERT_TRUE(copy->getCollisionModel());
    EXPECT_EQ(copy->getCollisionModel()->getTriMeshModel()->numberOfTriangles(),
              original->getCollisionModel()->getTriMeshModel()->numberOfTriangles());
    const Physics& a = original->getPhysics();
    const Physics& b = copy->getPhysics();
    EXPECT_FLOAT_EQ(b.massKg, a.massKg);
    EXPECT_EQ(b.comLocation, a.comLocation);
    EXPECT_TRUE(b.localCoM.isApprox(a.localCoM));
    EXPECT_TRUE(b.inertiaMatrix.isApprox(a.inertiaMatrix));
    EXPECT_EQ(b.simType, a.simType);
    EXPECT_FLOAT_EQ(b.friction, a.friction);
    EXPECT_EQ(b.ignoreCollisions, a.ignoreCollisions);

    ASSERT_EQ(copy->getGraspSets().size(), original->getGraspSets().size());
    for (std::size_t s = 0; s < original->getGraspSets().size(); ++s)
    {
        const GraspSetPtr& sa = original->getGraspSets()[s];
        const GraspSetPtr& sb = copy->getGraspSets()[s];
        EXPECT_EQ(sb->getName(), sa->getName());
        EXPECT_EQ(sb->getRobotType(), sa->getRobotType());
        EXPECT_EQ(sb->getEndEffector(), sa->getEndEffector());
        ASSERT_EQ(sb->getSize(), sa->getSize());
        for (unsigned int i = 0; i < sa->getSize(); ++i)
        {
            const GraspPtr ga = sa->getGrasp(i);
            const GraspPtr gb = sb->getGrasp(i);
            EXPECT_EQ(gb->getName(), ga->getName());
            EXPECT_FLOAT_EQ(gb->getQuality(), ga->getQuality());
            EXPECT_EQ(gb->getCreationMethod(), ga->getCreationMethod());
            EXPECT_EQ(gb->getPreshapeName(), ga->getPreshapeName());
            expectPoseNear(gb->getTransformation(), ga->getTransformation());
            ASSERT_EQ(gb->getConfiguration().size(), ga->getConfiguration().size());
            for (const auto& [node, value] : ga->getConfiguration())
                EXPECT_NEAR(gb->getConfiguration().at(node), value, 1e-6) << node;
        }
    }
    // A second save writes the same text: nothing drifts.
    EXPECT_EQ(ObjectIO::toXML(*copy), ObjectIO::toXML(*original));
}

TEST(ObjectIO, RoundTripOfAnObstacleMadeOfPrimitives)
{
    TempDir dir;
    ObstaclePtr shelf =
        ObjectIO::loadObstacle((kObjects / "primitives_obstacle.xml").string(), quietOptions());
    EXPECT_EQ(shelf->getName(), "Shelf");
    ASSERT_TRUE(shelf->getVisualization());
    ASSERT_TRUE(shelf->getCollisionModel());
    EXPECT_EQ(shelf->getVisualization()->getNumFaces(), 24);
    EXPECT_EQ(shelf->getCollisionModel()->getTriMeshModel()->numberOfTriangles(), 12u);
    EXPECT_EQ(shelf->getPrimitives().size(), 1u); // the collision model's shapes
    const fs::path saved = dir.path / "shelf.xml";
    ASSERT_TRUE(ObjectIO::saveObstacle(shelf, saved.string()));
    ObstaclePtr copy = ObjectIO::loadObstacle(saved.string(), quietOptions());
    EXPECT_EQ(copy->getName(), "Shelf");
    expectPoseNear(copy->getGlobalPose(), shelf->getGlobalPose());
    EXPECT_EQ(copy->getVisualization()->getNumFaces(), 24);
    EXPECT_TRUE(copy->getVisualization()->getTriMeshModel()->vertices ==
                shelf->getVisualization()->getTriMeshModel()->vertices);
    EXPECT_EQ(copy->getCollisionModel()->getTriMeshModel()->numberOfTriangles(), 12u);
}

TEST(ObjectIO, CodeMadeBoxIsSavedFromItsPrimitives)
{
    TempDir dir;
    ObstaclePtr box = Obstacle::createBox(100, 200, 300);
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose.block<3, 1>(0, 3) << 5, 6, 7;
    box->setGlobalPose(pose);
    const fs::path saved = dir.path / "box.xml";
    ASSERT_TRUE(ObjectIO::saveObstacle(box, saved.string()));
    ObstaclePtr copy = ObjectIO::loadObstacle(saved.string(), quietOptions());
    EXPECT_EQ(copy->getName(), "Box");
    expectPoseNear(copy->getGlobalPose(), pose);
    ASSERT_TRUE(copy->getCollisionModel());
    EXPECT_EQ(copy->getCollisionModel()->getTriMeshModel()->numberOfTriangles(), 12u);
}

TEST(ObjectIO, IncludedFileWithRenameAndPose)
{
    ManipulationObjectPtr o =
        ObjectIO::loadManipulationObject((kObjects / "include_box.xml").string(), quietOptions());
    EXPECT_EQ(o->getName(), "RenamedBox");
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose.block<3, 1>(0, 3) << 1, 2, 3;
    expectPoseNear(o->getGlobalPose(), pose);
    EXPECT_EQ(o->getGraspSets().size(),
              countTags(readText(kObjects / "box_with_grasps.xml"), "GraspSet"));
    EXPECT_EQ(o->getVisualization()->getNumFaces(), 12);
}

TEST(ObjectIO, FromString)
{
    ObstaclePtr o = ObjectIO::createObstacleFromString(
        "<Obstacle name='Ball'><Visualization><Primitives><Sphere radius='0.05' "
        "unit='m'/></Primitives>"
        "<UseAsCollisionModel/></Visualization></Obstacle>");
    EXPECT_EQ(o->getName(), "Ball");
    ASSERT_TRUE(o->getCollisionModel());
    const auto& mesh = *o->getCollisionModel()->getTriMeshModel();
    ASSERT_FALSE(mesh.vertices.empty());
    EXPECT_NEAR(mesh.vertices.front().norm(), 50.0f, 1e-3);
    ManipulationObjectPtr m = ObjectIO::createManipulationObjectFromString(
        "<ManipulationObject name='M'><GraspSet name='s' RobotType='R' EndEffector='E'><Grasp "
        "name='g'/></GraspSet>"
        "</ManipulationObject>");
    ASSERT_TRUE(m->getGrasp("g"));
    EXPECT_FLOAT_EQ(m->getGrasp("g")->getQuality(), 0.0f);
}

TEST(ObjectIO, MissingMeshWarnsNamingObjectAndFileUnlessStrict)
{
    const std::string xml =
        "<ManipulationObject name='Ghost'><Visualization><File>no/such/mesh.stl</File>"
        "</Visualization></ManipulationObject>";
    std::vector<simox::Warning> warnings;
    TempDir dir;
    const fs::path file = dir.path / "ghost.xml";
    std::ofstream(file) << xml;
    ManipulationObjectPtr o =
        ObjectIO::loadManipulationObject(file.string(), quietOptions(&warnings));
    ASSERT_TRUE(o);
    bool named = false;
    for (const simox::Warning& w : warnings)
        named = named || (w.message.find("Ghost") != std::string::npos &&
                          w.message.find("no/such/mesh.stl") != std::string::npos);
    EXPECT_TRUE(named) << "no warning naming the object and the mesh";
    ObjectIO::LoadOptions strict = quietOptions();
    strict.strict = true;
    EXPECT_THROW(ObjectIO::loadManipulationObject(file.string(), strict), VirtualRobotException);
}

TEST(ObjectIO, SaveFailsCleanlyForAnUnwritableFolder)
{
    ObstaclePtr box = Obstacle::createBox(1, 1, 1);
    EXPECT_FALSE(ObjectIO::saveObstacle(box, "/nonexistent_folder_for_simox_tests/box.xml"));
    EXPECT_FALSE(ObjectIO::saveObstacle(nullptr, "unused.xml"));
}

// Spec 11: each bad input names its file and line.
TEST(ObjectIOBadInput, WrongRootCase)
{
    const fs::path f = kObjects / "bad" / "wrong_root_case.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<manipulationobject"), "No <ManipulationObject> tag");
}

TEST(ObjectIOBadInput, UnknownAttribute)
{
    const fs::path f = kObjects / "bad" / "unknown_attribute.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "color="), "unknown attribute 'color'");
}

TEST(ObjectIOBadInput, UnknownChild)
{
    const fs::path f = kObjects / "bad" / "unknown_child.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Colour"),
                    "XML definition <Colour> not supported in ManipulationObject <Box>");
}

TEST(ObjectIOBadInput, GraspSetMissingRobotType)
{
    const fs::path f = kObjects / "bad" / "graspset_missing_robottype.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<GraspSet"), "attribute 'RobotType'");
}

TEST(ObjectIOBadInput, SecondConfigurationInAGrasp)
{
    const fs::path f = kObjects / "bad" / "grasp_two_configurations.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Configuration name=\"second\""), "second <Configuration>");
}

TEST(ObjectIOBadInput, MissingIncludedFile)
{
    const fs::path f = kObjects / "bad" / "missing_include.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<File>"), "objects/this_file_does_not_exist.xml");
}

TEST(ObjectIOBadInput, MissingName)
{
    const fs::path f = kObjects / "bad" / "missing_name.xml";
    expectLoadError([&] { ObjectIO::loadObstacle(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Obstacle>"), "Obstacle definition expects attribute 'name'");
}

TEST(ObjectIOBadInput, ObstacleWithGraspSet)
{
    const fs::path f = kObjects / "bad" / "obstacle_with_graspset.xml";
    expectLoadError([&] { ObjectIO::loadObstacle(f.string(), quietOptions()); }, f,
                    lineOf(f, "<GraspSet"), "not supported in Obstacle <Wall>");
}

TEST(ObjectIOBadInput, ObstacleFileLoadedAsManipulationObject)
{
    const fs::path f = kObjects / "primitives_obstacle.xml";
    expectLoadError([&] { ObjectIO::loadManipulationObject(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Obstacle"), "No <ManipulationObject> tag");
}

TEST(ObjectIOBadInput, MissingFile)
{
    try
    {
        ObjectIO::loadObstacle("no/such/object.xml", quietOptions());
        ADD_FAILURE() << "no exception";
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_EQ(e.file(), "no/such/object.xml");
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
    }
}
