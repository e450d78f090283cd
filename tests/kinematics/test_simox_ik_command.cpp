// `simox ik` run as a user runs it: the agreed JSON keys, a solution that an independent FK pass
// confirms, for the lm and analytic plugins and the built-in jacobian solver, exit status 1 when
// the target is out of reach, and the reason when the analytic solver has no closed form.
#include "kinematics_test_support.hpp"
#include "tool_run.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace simox::test
{
namespace
{
namespace fs = std::filesystem;
using nlohmann::json;

ToolRun simoxIk(const std::string& arguments)
{
    const fs::path dir = fs::temp_directory_path() / ("simox-ik-command-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return runCommand(std::string(SIMOX_TOOL) + " ik " + arguments, dir);
}

std::string targetArgument(const Pose& pose)
{
    const Eigen::Quaterniond q(pose.linear());
    std::ostringstream out;
    out.precision(17);
    out << pose.translation().x() << ' ' << pose.translation().y() << ' ' << pose.translation().z()
        << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
    return out.str();
}

TEST(SimoxIkCommand, SolutionsReachTheTargetByFk)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    const std::string file = sharedPath("bench/robots/panda.xml").string();
    const auto m = loadStructure(file);
    const model::NodeSetSpec* set = m->findNodeSet("Arm");
    ASSERT_NE(set, nullptr);
    const kinematics::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    Eigen::VectorXd reference(7);
    reference << 0.4, -0.3, 0.2, -2.0, 0.3, 1.6, 0.5;
    group.setValues(*m, data, reference);
    const Pose target = data.globalPose(set->tcp);
    for (const std::string solver : {"lm", "jacobian", "analytic"})
    {
        const ToolRun run = simoxIk(file + " --rns Arm --target " + targetArgument(target) +
                                    " --solver " + solver + " --seed 5 --json");
        ASSERT_EQ(run.status, 0) << solver << ": " << run.out;
        const json j = json::parse(run.out);
        for (const char* key : {"success", "q", "pos_error_mm", "rot_error_rad", "time_us"})
            EXPECT_TRUE(j.contains(key)) << key;
        EXPECT_TRUE(j.at("success").get<bool>());
        EXPECT_EQ(j.at("solver"), solver);
        const std::vector<double> q = j.at("q").get<std::vector<double>>();
        ASSERT_EQ(q.size(), 7u);
        model::RobotData check(*m);
        check.enforceJointLimits = false;
        group.setValues(*m, check, Eigen::Map<const Eigen::VectorXd>(q.data(), 7));
        EXPECT_TRUE(group.withinLimits(Eigen::Map<const Eigen::VectorXd>(q.data(), 7)));
        const Pose& reached = check.globalPose(set->tcp);
        const double positionError = (reached.translation() - target.translation()).norm();
        EXPECT_LT(positionError, 0.1) << solver;
        EXPECT_LT(kinematics::rotationAngle(reached.linear(), target.linear()), 1e-3) << solver;
        EXPECT_NEAR(j.at("pos_error_mm").get<double>(), positionError, 1e-6);
        EXPECT_GT(j.at("time_us").get<double>(), 0.0);
    }
    // 5 m away: out of the Panda's reach (about 0.9 m).
    Pose far = target;
    far.translation().x() += 5000.0;
    const ToolRun run = simoxIk(file + " --rns Arm --target " + targetArgument(far) +
                                " --solver lm --restarts 2 --json");
    EXPECT_EQ(run.status, 1) << run.out;
    const json j = json::parse(run.out);
    EXPECT_FALSE(j.at("success").get<bool>());
    EXPECT_GT(j.at("pos_error_mm").get<double>(), 4000.0);
}

TEST(SimoxIkCommand, AnalyticSolverSaysWhyAChainHasNoClosedForm)
{
    // The manual's 3-joint node-set example is neither UR type nor Panda type.
    const std::string file = std::string(SIMOX_TEST_DATA_DIR) + "/manual/3_1_9_robot_node_sets.xml";
    const ToolRun run = simoxIk(file + " --rns my_kinematic_chain --target 100 0 100 1 0 0 0 --solver analytic --json");
    EXPECT_EQ(run.status, 1) << run.out;
    const json j = json::parse(run.out);
    EXPECT_FALSE(j.at("success").get<bool>());
    const std::string message = j.at("message").get<std::string>();
    EXPECT_NE(message.find("no closed form"), std::string::npos) << message;
    EXPECT_NE(message.find("ur-type"), std::string::npos) << message;
    EXPECT_NE(message.find("panda-type"), std::string::npos) << message;
}

} // namespace
} // namespace simox::test
