// Declared parameters for every plugin kind, and [KIND.NAME] config tables that reach the
// created objects (createConfigured, createSelected, CollisionChecker::fromConfig).
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <skip_policy.hpp>
#include <simox/collision/collision_backend.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/core/exception.hpp>
#include <simox/geometry/mesh_loader.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/visualization/visualization_backend.hpp>
#include <unistd.h>

namespace plugin = simox::plugin;
namespace ik = simox::ik;
using simox::plugin::OptionValue;

// The one mechanism, on every interface.
static_assert(std::is_base_of_v<plugin::Parameterized<simox::collision::CollisionBackend>,
                                simox::collision::CollisionBackend>);
static_assert(std::is_base_of_v<plugin::Parameterized<simox::geometry::MeshLoader>,
                                simox::geometry::MeshLoader>);
static_assert(std::is_base_of_v<plugin::Parameterized<simox::visualization::VisualizationBackend>,
                                simox::visualization::VisualizationBackend>);
static_assert(std::is_base_of_v<plugin::Parameterized<ik::IkSolverPlugin>, ik::IkSolverPlugin>);
static_assert(
    std::is_base_of_v<plugin::Parameterized<simox::planning::Planner>, simox::planning::Planner>);
static_assert(std::is_base_of_v<plugin::Parameterized<simox::grasping::GraspQualityMeasure>,
                                simox::grasping::GraspQualityMeasure>);

namespace
{

struct Members
{
    bool flag = false;
    int count = 3;
    std::size_t size = 4;
    float ratio = 0.5f;
    double length = 1.5;
    std::string label = "a";
};

std::string errorOf(const std::function<void()>& call)
{
    try
    {
        call();
    }
    catch (const simox::Exception& e)
    {
        return e.what();
    }
    return "(no error)";
}

/// A grasp-quality measure with one declared parameter that changes its result.
class ScaledMeasure final : public simox::grasping::GraspQualityMeasure
{
  public:
    ScaledMeasure() { declareParam("scale", "factor on the contact count", scale, {0.0, 10.0}); }
    std::string name() const override { return "scaled"; }
    double scale = 1.0;

  protected:
    simox::grasping::GraspQualityResult
    doEvaluate(const simox::grasping::GraspQualityInput& input) const override
    {
        return {scale * static_cast<double>(input.contacts.size()), true, ""};
    }
};

/// A scratch folder per process (the tests of this file run in parallel processes).
std::filesystem::path writeConfig(const std::string& name, const std::string& text)
{
    const auto dir = std::filesystem::temp_directory_path() /
                     ("simox-options-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

plugin::Config configFrom(const std::filesystem::path& file)
{
    plugin::Config config;
    config.mergeFile(file);
    return config;
}

/// The demo arm's Arm set reaching the pose of a known configuration, from a seed 0.15 rad away
/// per joint: the default solvers reach it within their budgets.
struct ArmProblem
{
    std::shared_ptr<const simox::model::RobotModel> model;
    std::unique_ptr<simox::model::RobotData> data;
    ik::IkProblem problem;

    ArmProblem()
    {
        VirtualRobot::RobotIO::LoadOptions options;
        options.description = VirtualRobot::RobotIO::eStructure;
        options.warnings = [](const simox::Warning&) {};
        model = VirtualRobot::RobotIO::loadRobotModel(
            std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml", options);
        const simox::model::NodeSetSpec* set = model->findNodeSet("Arm");
        const simox::kinematics::JointGroup group(*model, set->nodes);
        data = std::make_unique<simox::model::RobotData>(*model);
        problem.dof = set->nodes.size();
        problem.lowerLimits = group.lo;
        problem.upperLimits = group.hi;
        problem.model = model.get();
        problem.data = data.get();
        problem.jointNodes = set->nodes;
        problem.tcp = set->tcp;
        const simox::model::RobotModel* m = model.get();
        const simox::model::RobotData start = *data;
        const simox::model::NodeIndex tcp = set->tcp;
        problem.forwardKinematics = [m, start, group, tcp](const Eigen::VectorXd& q)
        {
            simox::model::RobotData d = start;
            d.enforceJointLimits = false;
            group.setValues(*m, d, q);
            return d.globalPose(tcp);
        };
        Eigen::VectorXd reference(7);
        reference << 0.3, 0.5, -0.2, 1.1, 0.4, 0.3, -0.5;
        problem.target = problem.forwardKinematics(reference);
        problem.seed = reference + Eigen::VectorXd::Constant(7, 0.15);
        problem.positionTolerance = 0.1;
        problem.orientationTolerance = 1e-3;
    }
};

} // namespace

TEST(ParameterSet, SetsAndReadsEachTypeThroughTheMemberItIsBoundTo)
{
    Members m;
    plugin::ParameterSet set;
    set.declare("flag", "a switch", m.flag);
    set.declare("count", "a count", m.count);
    set.declare("size", "a size", m.size);
    set.declare("ratio", "a ratio", m.ratio);
    set.declare("length", "a length", m.length);
    set.declare("label", "a label", m.label);
    set.set("t 'x'", "flag", true);
    set.set("t 'x'", "count", std::int64_t{-7});
    set.set("t 'x'", "size", std::int64_t{9});
    set.set("t 'x'", "ratio", 0.25);
    set.set("t 'x'", "length", std::int64_t{2}); // an integer is a float too
    set.set("t 'x'", "label", std::string("b"));
    EXPECT_TRUE(m.flag);
    EXPECT_EQ(m.count, -7);
    EXPECT_EQ(m.size, 9u);
    EXPECT_FLOAT_EQ(m.ratio, 0.25f);
    EXPECT_DOUBLE_EQ(m.length, 2.0);
    EXPECT_EQ(m.label, "b");
    m.count = 11; // reads see the member, not a copy
    EXPECT_EQ(std::get<std::int64_t>(set.get("t 'x'", "count")), 11);
    const auto list = set.list();
    ASSERT_EQ(list.size(), 6u);
    EXPECT_EQ(list[0].name, "count"); // sorted by name
    EXPECT_EQ(std::get<std::int64_t>(list[0].defaultValue), 3);
    EXPECT_EQ(std::get<std::int64_t>(list[0].value), 11);
}

TEST(ParameterSet, RefusesWrongTypesRangesAndUnknownKeysNamingOwnerAndKey)
{
    Members m;
    plugin::ParameterSet set;
    set.declare("count", "a count", m.count, {1.0, 100.0});
    set.declare("size", "a size", m.size);
    set.declare("flag", "a switch", m.flag);
    set.declare("length", "a length", m.length, {0.0, 5.0});
    const std::string owner = "ik-solver 'lm'";
    EXPECT_EQ(errorOf([&] { set.set(owner, "count", 0.5); }),
              "ik-solver 'lm' parameter 'count': expected an integer in [1, 100], got float 0.5");
    EXPECT_EQ(errorOf([&] { set.set(owner, "count", std::int64_t{0}); }),
              "ik-solver 'lm' parameter 'count': expected an integer in [1, 100], got integer 0");
    EXPECT_EQ(errorOf([&] { set.set(owner, "size", std::int64_t{-1}); }),
              "ik-solver 'lm' parameter 'size': expected a non-negative integer, got integer -1");
    EXPECT_EQ(errorOf([&] { set.set(owner, "flag", std::string("yes")); }),
              "ik-solver 'lm' parameter 'flag': expected a boolean, got string \"yes\"");
    EXPECT_EQ(errorOf([&] { set.set(owner, "length", 6.0); }),
              "ik-solver 'lm' parameter 'length': expected a float in [0.0, 5.0], got float 6.0");
    EXPECT_EQ(errorOf([&] { set.set(owner, "lenght", 1.0); }),
              "ik-solver 'lm' has no parameter 'lenght'; it has: count, flag, length, size");
    EXPECT_EQ(m.count, 3); // refused values change nothing
    EXPECT_DOUBLE_EQ(m.length, 1.5);
}

TEST(PluginParameters, TheBuiltInJacobianSolverDeclaresItsSettings)
{
    ik::JacobianIkSolver solver;
    std::vector<std::string> names;
    for (const auto& info : solver.params())
        names.push_back(info.name);
    EXPECT_EQ(names, (std::vector<std::string>{"max_iterations", "orientation_tolerance",
                                               "position_tolerance", "stall_steps", "step_size"}));
    solver.setParam("step_size", 0.1);
    EXPECT_DOUBLE_EQ(solver.stepSize, 0.1);
    EXPECT_EQ(errorOf([&] { solver.setParam("step_size", std::string("big")); }),
              "ik-solver 'jacobian' parameter 'step_size': expected a float in [0.000001, 1.0], "
              "got string \"big\"");
}

TEST(PluginOptions, ATomlTableChangesAGraspQualityMeasure)
{
    const auto file = writeConfig("measure.toml", "[grasp-quality.scaled]\nscale = 2.5\n");
    ScaledMeasure measure;
    simox::grasping::GraspQualityInput input;
    input.contacts.resize(2);
    EXPECT_DOUBLE_EQ(measure.evaluate(input).quality, 2.0);
    plugin::applyOptions(measure, configFrom(file));
    EXPECT_DOUBLE_EQ(measure.evaluate(input).quality, 5.0);
}

TEST(PluginOptions, JacobianWithMaxIterationsOneFromTomlFailsATargetItSolvesByDefault)
{
    ArmProblem arm;
    plugin::PluginRegistry registry;
    plugin::registerBuiltinPlugins(registry);

    const auto defaults = plugin::createSelected<ik::IkSolverPlugin>(registry, plugin::Config());
    const ik::IkResult solved = defaults->solve(arm.problem);
    ASSERT_TRUE(solved.success) << solved.message;
    EXPECT_GT(solved.iterations, 1);

    const auto file = writeConfig("jacobian.toml", "[ik-solver]\nbackend = \"jacobian\"\n\n"
                                                   "[ik-solver.jacobian]\nmax_iterations = 1\n");
    const auto limited = plugin::createSelected<ik::IkSolverPlugin>(registry, configFrom(file));
    EXPECT_EQ(std::get<std::int64_t>(limited->param("max_iterations")), 1);
    const ik::IkResult failed = limited->solve(arm.problem);
    EXPECT_FALSE(failed.success);
    EXPECT_LE(failed.iterations, 1);
}

TEST(PluginOptions, LmWithMaxIterationsOneFromTomlFailsATargetItSolvesByDefault)
{
    const plugin::Config none;
    plugin::PluginRegistry registry = plugin::discoverPlugins(none);
    SIMOX_REQUIRE_PLUGIN(registry, "ik-solver", "lm", "the solver under test");
    ArmProblem arm;
    const ik::IkResult solved =
        plugin::createConfigured<ik::IkSolverPlugin>(registry, none, "lm")->solve(arm.problem);
    ASSERT_TRUE(solved.success) << solved.message;
    EXPECT_GT(solved.iterations, 1);

    const auto file = writeConfig("lm.toml", "[ik-solver.lm]\nmax_iterations = 1\n"
                                             "initial_damping = 0.5\n");
    const auto lm = plugin::createConfigured<ik::IkSolverPlugin>(registry, configFrom(file), "lm");
    EXPECT_DOUBLE_EQ(std::get<double>(lm->param("initial_damping")), 0.5);
    const ik::IkResult failed = lm->solve(arm.problem);
    EXPECT_FALSE(failed.success);
    EXPECT_LE(failed.iterations, 1);
}

TEST(PluginOptions, AnUnknownKeyIsRefusedWithFileLinePluginAndKey)
{
    plugin::PluginRegistry registry;
    plugin::registerBuiltinPlugins(registry);
    const auto file = writeConfig("typo.toml", "[ik-solver.jacobian]\nstep_size = 0.2\n"
                                               "max_iteration = 1\n");
    try
    {
        plugin::createConfigured<ik::IkSolverPlugin>(registry, configFrom(file), "jacobian");
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.message(), "ik-solver 'jacobian' has no parameter 'max_iteration'; it has: "
                               "max_iterations, orientation_tolerance, position_tolerance, "
                               "stall_steps, step_size");
    }
}

TEST(PluginOptions, AWrongTypeIsRefusedWithFileLinePluginAndKey)
{
    plugin::PluginRegistry registry;
    plugin::registerBuiltinPlugins(registry);
    const auto file = writeConfig("type.toml", "[ik-solver]\nbackend = \"jacobian\"\n"
                                               "[ik-solver.jacobian]\nmax_iterations = \"ten\"\n");
    EXPECT_EQ(
        errorOf([&] { plugin::createSelected<ik::IkSolverPlugin>(registry, configFrom(file)); }),
        file.string() + ":4: ik-solver 'jacobian' parameter 'max_iterations': expected an "
                        "integer in [0, 1000000000], got string \"ten\"");
}

TEST(PluginOptions, CollisionCheckerFromConfigAppliesTheBackendTable)
{
    const auto file = writeConfig("pqp.toml", "[collision.pqp]\nleaf_size = 4\n");
    EXPECT_EQ(errorOf([&] { VirtualRobot::CollisionChecker::fromConfig(configFrom(file)); }),
              file.string() + ":2: collision 'pqp' has no parameter 'leaf_size'; it has: (none)");
}

TEST(PluginOptions, BulletMarginFromTomlMakesNearObjectsCollide)
{
    const plugin::Config none;
    plugin::PluginRegistry registry = plugin::discoverPlugins(none);
    SIMOX_REQUIRE_PLUGIN(registry, "collision", "bullet", "the backend under test");
    const auto file = writeConfig("bullet.toml", "[collision]\nbackend = \"bullet\"\n"
                                                 "[collision.bullet]\nmargin = 5\n");
    auto check = [&](const plugin::Config& config)
    {
        const auto backend =
            plugin::createSelected<simox::collision::CollisionBackend>(registry, config);
        const std::vector<simox::geometry::PlacedPrimitive> cube{
            {simox::geometry::Box{20.0f, 20.0f, 20.0f}, Eigen::Isometry3d::Identity()}};
        const auto a = backend->createModel(cube);
        const auto b = backend->createModel(cube);
        Eigen::Isometry3d apart = Eigen::Isometry3d::Identity();
        apart.translation() = Eigen::Vector3d(23.0, 0.0, 0.0); // a 3 mm gap
        return backend->collide(*a, Eigen::Isometry3d::Identity(), *b, apart, {}).collision;
    };
    plugin::Config selectBullet;
    selectBullet.mergeText("[collision]\nbackend = \"bullet\"\n", "select.toml");
    EXPECT_FALSE(check(selectBullet));
    EXPECT_TRUE(check(configFrom(file)));
}

TEST(PluginOptions, FclNativePrimitivesFromTomlSwitchesToTessellatedShapes)
{
    const plugin::Config none;
    plugin::PluginRegistry registry = plugin::discoverPlugins(none);
    SIMOX_REQUIRE_PLUGIN(registry, "collision", "fcl", "the backend under test");
    auto gap = [&](const plugin::Config& config)
    {
        const auto backend =
            plugin::createConfigured<simox::collision::CollisionBackend>(registry, config, "fcl");
        const std::vector<simox::geometry::PlacedPrimitive> sphere{
            {simox::geometry::Sphere{10.0f}, Eigen::Isometry3d::Identity()}};
        const auto a = backend->createModel(sphere);
        Eigen::Isometry3d apart = Eigen::Isometry3d::Identity();
        // Off the axes, where the tessellation has no vertex on the sphere.
        apart.translation() = 30.0 * Eigen::Vector3d(1.0, 0.37, 0.21).normalized();
        return backend->distance(*a, Eigen::Isometry3d::Identity(), *a, apart, {}).distance;
    };
    EXPECT_NEAR(gap(none), 10.0, 1e-6); // exact spheres
    const auto file = writeConfig("fcl.toml", "[collision.fcl]\nnative_primitives = false\n");
    const double tessellated = gap(configFrom(file));
    EXPECT_GT(tessellated, 10.0 + 1e-3) << "inscribed polyhedra are farther apart";
    EXPECT_LT(tessellated, 12.0);
}

TEST(PluginOptions, DescribeListsParametersWithValuesAndOrigins)
{
    plugin::PluginRegistry registry;
    plugin::registerBuiltinPlugins(registry);
    const auto file = writeConfig("describe.toml", "[ik-solver.jacobian]\nstall_steps = 7\n"
                                                   "[planner.saba]\nsampling_size = 0.05\n");
    const auto described = plugin::describePluginParameters(registry, configFrom(file));
    bool sawJacobian = false, sawSaba = false;
    for (const plugin::PluginParameters& p : described)
    {
        if (p.kind == "ik-solver" && p.name == "jacobian")
        {
            sawJacobian = true;
            EXPECT_TRUE(p.available);
            for (const plugin::PluginParameter& parameter : p.parameters)
                if (parameter.info.name == "stall_steps")
                {
                    EXPECT_EQ(std::get<std::int64_t>(parameter.info.value), 7);
                    EXPECT_EQ(std::get<std::int64_t>(parameter.info.defaultValue), 50);
                    EXPECT_EQ(parameter.origin.toString(), file.string() + ":2");
                }
                else
                    EXPECT_TRUE(parameter.origin.builtInDefault()) << parameter.info.name;
        }
        if (p.kind == "planner" && p.name == "saba")
        {
            // Not available here: listed, its values unchecked.
            sawSaba = true;
            EXPECT_FALSE(p.available);
            ASSERT_EQ(p.parameters.size(), 1u);
            EXPECT_EQ(p.parameters[0].origin.toString(), file.string() + ":4");
        }
    }
    EXPECT_TRUE(sawJacobian);
    EXPECT_TRUE(sawSaba);

    const auto bad = writeConfig("bad.toml", "[ik-solver.jacobian]\nstall_steps = true\n");
    EXPECT_EQ(errorOf([&] { plugin::describePluginParameters(registry, configFrom(bad)); }),
              bad.string() + ":2: ik-solver 'jacobian' parameter 'stall_steps': expected an "
                             "integer in [1, 1000000000], got boolean true");
}

TEST(PluginOptions, MeshLoaderSetsApplyTheLoaderTablesBuiltInsIncluded)
{
    plugin::PluginRegistry registry;
    const plugin::Config none;
    EXPECT_NE(simox::geometry::MeshLoaderSet::withPlugins(registry, none).find("stl"), nullptr);
    const auto file = writeConfig("stl.toml", "[mesh-loader.stl]\nweld = false\n");
    EXPECT_EQ(
        errorOf([&] { simox::geometry::MeshLoaderSet::withPlugins(registry, configFrom(file)); }),
        file.string() + ":2: mesh-loader 'stl' has no parameter 'weld'; it has: (none)");
}
