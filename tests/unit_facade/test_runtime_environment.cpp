#include <VirtualRobot/RuntimeEnvironment.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace VirtualRobot;
namespace fs = std::filesystem;

namespace
{

class FacadeRuntimeEnvironment : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        RuntimeEnvironment::cleanup();
        root_ = fs::temp_directory_path() / ("simox_facade_env_" + std::to_string(::getpid()));
        fs::create_directories(root_ / "robots" / "Arm");
        std::ofstream(root_ / "robots" / "Arm" / "arm.xml") << "<Robot/>";
    }
    void TearDown() override
    {
        RuntimeEnvironment::cleanup();
        fs::remove_all(root_);
    }
    fs::path root_;
};

} // namespace

TEST_F(FacadeRuntimeEnvironment, DataFileWithLeadingSlashIsFoundInADataPath)
{
    EXPECT_TRUE(RuntimeEnvironment::addDataPath(root_.string()));
    EXPECT_FALSE(RuntimeEnvironment::addDataPath((root_ / "missing").string(), true));
    const auto paths = RuntimeEnvironment::getDataPaths();
    EXPECT_NE(std::find(paths.begin(), paths.end(), root_.string()), paths.end());

    std::string name = "/robots/Arm/arm.xml";
    ASSERT_TRUE(RuntimeEnvironment::getDataFileAbsolute(name));
    EXPECT_EQ(name, (root_ / "robots" / "Arm" / "arm.xml").string());

    std::string relative = "robots/Arm/arm.xml";
    ASSERT_TRUE(RuntimeEnvironment::getDataFileAbsolute(relative));
    EXPECT_EQ(relative, name);

    // Absolute and existing: taken as is.
    std::string absolute = name;
    ASSERT_TRUE(RuntimeEnvironment::getDataFileAbsolute(absolute));
    EXPECT_EQ(absolute, name);

    std::string missing = "/robots/Arm/none.xml";
    EXPECT_FALSE(RuntimeEnvironment::getDataFileAbsolute(missing));
    EXPECT_EQ(missing, "/robots/Arm/none.xml");
    // A directory is not a data file.
    std::string directory = "robots/Arm";
    EXPECT_FALSE(RuntimeEnvironment::getDataFileAbsolute(directory));
}

TEST_F(FacadeRuntimeEnvironment, CommandLineDataPathsAndConsideredKeys)
{
    RuntimeEnvironment::considerKey("robot");
    RuntimeEnvironment::considerKey("scene");
    const std::string dataPath = root_.string();
    const std::string second = (root_ / "robots").string();
    std::vector<std::string> args = {"prog",    "--data-path",         dataPath,
                                     "--robot", "/robots/Arm/arm.xml", "--unknown",
                                     "x",       "--scene=kitchen.xml", "--data-path=" + second};
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    RuntimeEnvironment::processCommandLine(static_cast<int>(argv.size()), argv.data());

    const auto paths = RuntimeEnvironment::getDataPaths();
    EXPECT_NE(std::find(paths.begin(), paths.end(), dataPath), paths.end());
    EXPECT_NE(std::find(paths.begin(), paths.end(), second), paths.end());
    ASSERT_TRUE(RuntimeEnvironment::hasValue("robot"));
    EXPECT_EQ(RuntimeEnvironment::getValue("robot"), "/robots/Arm/arm.xml");
    EXPECT_EQ(RuntimeEnvironment::getValue("scene"), "kitchen.xml");
    EXPECT_FALSE(RuntimeEnvironment::hasValue("unknown"));

    // The manual's example: the value resolved through the data paths.
    std::string robotFile = RuntimeEnvironment::getValue("robot");
    EXPECT_TRUE(RuntimeEnvironment::getDataFileAbsolute(robotFile));
    RuntimeEnvironment::print();
}

TEST_F(FacadeRuntimeEnvironment, EnvironmentVariableAndProjectDataFolder)
{
    ::setenv("SIMOX_DATA_PATH", root_.c_str(), 1);
    RuntimeEnvironment::cleanup();
    const auto paths = RuntimeEnvironment::getDataPaths();
    ::unsetenv("SIMOX_DATA_PATH");
    ASSERT_FALSE(paths.empty());
    EXPECT_EQ(paths.front(), root_.string());
    EXPECT_NE(std::find(paths.begin(), paths.end(),
                        fs::path(SIMOX_PROJECT_DATA_DIR).lexically_normal().string()),
              paths.end());
}
