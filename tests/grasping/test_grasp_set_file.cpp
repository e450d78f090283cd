// Grasp sets written into an object's XML file: added before the end tag or in place of the set
// of the same name, every other byte kept, read back equal; refused (file untouched) for a file
// that is no ManipulationObject, that only names another file, or that does not parse.

#include <gtest/gtest.h>

#include <simox/core/exception.hpp>
#include <simox/grasping/grasp_set_file.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace simox;

namespace
{

const std::string kObject = "<?xml version='1.0'?>\n"
                            "<!-- a hand-written object; this comment stays -->\n"
                            "<ManipulationObject name='Box'>\n"
                            "    <Visualization>\n"
                            "        <File type='stl'>box.stl</File>\n"
                            "    </Visualization>\n"
                            "    <GraspSet name='old' RobotType='Other' EndEffector='Hand'>\n"
                            "        <Grasp name='g' quality='0.5'>\n"
                            "            <Transform><Translation x='1' y='2' z='3'/></Transform>\n"
                            "        </Grasp>\n"
                            "    </GraspSet>\n"
                            "    <!-- <GraspSet name='planned'> in a comment is not a set -->\n"
                            "</ManipulationObject>\n";

std::filesystem::path scratchFile(const std::string& name, const std::string& text)
{
    const auto dir = std::filesystem::temp_directory_path() /
                     ("simox-grasp-set-" + std::to_string(::getpid()) + "-" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
}

std::string contents(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<grasping::Grasp> twoGrasps(double shift)
{
    grasping::Grasp a;
    a.name = "Grasp 0";
    a.quality = 0.25;
    a.creationMethod = "Simox - GraspStudio - wrench-space";
    a.preshape = "Power Preshape";
    a.objectInTcp = Pose(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 2).normalized()));
    a.objectInTcp.translation() = Eigen::Vector3d(10.125 + shift, -20.5, 33.0);
    a.configuration = {{"Finger J0", 0.5}, {"Finger J1", 1.25}};
    grasping::Grasp b = a;
    b.name = "Grasp 1";
    b.quality = 0.125;
    b.configuration.clear();
    return {a, b};
}

} // namespace

TEST(GraspSetFile, ASetIsAddedBeforeTheEndTagAndEverythingElseStays)
{
    const auto file = scratchFile("box.xml", kObject);
    const io::GraspSetSpec set = grasping::toGraspSetSpec("planned", "Armar", "Hand L", twoGrasps(0));
    grasping::writeGraspSetIntoObjectFile(file.string(), set);
    const std::string written = contents(file);
    // The old text is the new one without the inserted block.
    // Indented like the object's other children (four spaces).
    const std::size_t at2 = written.find("\n    <GraspSet name=\"planned\"") + 1;
    ASSERT_NE(at2, 0u) << written;
    const std::size_t end = written.find("</GraspSet>\n", at2) + std::string("</GraspSet>\n").size();
    EXPECT_EQ(written.substr(0, at2) + written.substr(end), kObject);
    EXPECT_LT(at2, written.find("</ManipulationObject>"));
    EXPECT_GT(at2, written.find("in a comment is not a set"));

    const std::vector<io::GraspSetSpec> sets = grasping::readGraspSets(file.string());
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[0].name, "old");
    const io::GraspSetSpec& read = sets[1];
    EXPECT_EQ(read.name, "planned");
    EXPECT_EQ(read.robotType, "Armar");
    EXPECT_EQ(read.endEffector, "Hand L");
    ASSERT_EQ(read.grasps.size(), 2u);
    const std::vector<grasping::Grasp> expected = twoGrasps(0);
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_EQ(read.grasps[i].name, expected[i].name);
        EXPECT_DOUBLE_EQ(read.grasps[i].quality, expected[i].quality);
        EXPECT_EQ(read.grasps[i].creation, expected[i].creationMethod);
        EXPECT_EQ(read.grasps[i].preshape, expected[i].preshape);
        EXPECT_TRUE(read.grasps[i].objectInTcp.isApprox(expected[i].objectInTcp, 1e-12));
    }
    ASSERT_TRUE(read.grasps[0].configuration.has_value());
    EXPECT_EQ(read.grasps[0].configuration->values.size(), 2u);
    EXPECT_FALSE(read.grasps[1].configuration.has_value());
}

TEST(GraspSetFile, WritingTheSameSetAgainReplacesIt)
{
    const auto file = scratchFile("box.xml", kObject);
    grasping::writeGraspSetIntoObjectFile(
        file.string(), grasping::toGraspSetSpec("planned", "Armar", "Hand L", twoGrasps(0)));
    const std::string first = contents(file);
    std::vector<grasping::Grasp> three = twoGrasps(5);
    three.push_back(three[1]);
    three[2].name = "Grasp 2";
    grasping::writeGraspSetIntoObjectFile(file.string(),
                                          grasping::toGraspSetSpec("planned", "Armar", "Hand L", three));
    const std::vector<io::GraspSetSpec> sets = grasping::readGraspSets(file.string());
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[1].grasps.size(), 3u);
    EXPECT_NEAR(sets[1].grasps[0].objectInTcp.translation().x(), 15.125, 1e-12);
    // Writing the first set back gives the first file again, byte for byte.
    grasping::writeGraspSetIntoObjectFile(
        file.string(), grasping::toGraspSetSpec("planned", "Armar", "Hand L", twoGrasps(0)));
    EXPECT_EQ(contents(file), first);
}

TEST(GraspSetFile, ASelfClosingObjectIsOpened)
{
    const auto file = scratchFile("empty.xml", "<ManipulationObject name='Empty'/>\n");
    grasping::writeGraspSetIntoObjectFile(
        file.string(), grasping::toGraspSetSpec("s", "R", "E", twoGrasps(0)));
    const std::vector<io::GraspSetSpec> sets = grasping::readGraspSets(file.string());
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].grasps.size(), 2u);
}

TEST(GraspSetFile, RefusedFilesAreLeftUntouched)
{
    const io::GraspSetSpec set = grasping::toGraspSetSpec("s", "R", "E", twoGrasps(0));
    for (const std::string& text :
         {std::string("<Obstacle name='Table'>\n</Obstacle>\n"),
          std::string("<ManipulationObject name='Ref'>\n  <File>other.xml</File>\n</ManipulationObject>\n"),
          std::string("<ManipulationObject name='Broken'>\n  <GraspSet name='x'\n"),
          std::string("")})
    {
        SCOPED_TRACE(text);
        const auto file = scratchFile("bad.xml", text);
        EXPECT_THROW(grasping::writeGraspSetIntoObjectFile(file.string(), set), simox::Exception);
        EXPECT_EQ(contents(file), text);
        // No temporary file left beside it.
        EXPECT_EQ(std::distance(std::filesystem::directory_iterator(file.parent_path()),
                                std::filesystem::directory_iterator()),
                  1);
    }
    const auto good = scratchFile("box.xml", kObject);
    EXPECT_THROW(grasping::writeGraspSetIntoObjectFile(
                     good.string(), grasping::toGraspSetSpec("", "R", "E", twoGrasps(0))),
                 simox::Exception);
    EXPECT_EQ(contents(good), kObject);
    EXPECT_THROW(grasping::writeGraspSetIntoObjectFile((good.parent_path() / "missing.xml").string(), set),
                 simox::Exception);
}
