// The behaviour the interface headers add around plugin code: exception conversion, lifetime of
// objects a backend hands out, planner parameters and statuses.
#include <simox/core/exception.hpp>
#include <gtest/gtest.h>
#include <simox/collision/collision_backend.hpp>
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <stdexcept>

namespace
{

int liveBackends = 0;

class CountingModel final : public simox::collision::CollisionModel
{
};

/// A backend that counts its instances and throws a std::exception from distance().
class CountingBackend final : public simox::collision::CollisionBackend
{
  public:
    CountingBackend() { ++liveBackends; }
    ~CountingBackend() override { --liveBackends; }
    std::string name() const override { return "counting"; }

  protected:
    std::shared_ptr<const simox::collision::CollisionModel>
    doCreateModel(const simox::geometry::TriMesh&) const override
    {
        return std::make_shared<CountingModel>();
    }
    simox::collision::CollisionResult
    doCollide(const simox::collision::CollisionModel&, const Eigen::Isometry3d&,
              const simox::collision::CollisionModel&, const Eigen::Isometry3d&,
              const simox::collision::CollisionRequest&) const override
    {
        return {true, {}};
    }
    simox::collision::DistanceResult
    doDistance(const simox::collision::CollisionModel&, const Eigen::Isometry3d&,
               const simox::collision::CollisionModel&, const Eigen::Isometry3d&,
               const simox::collision::DistanceRequest&) const override
    {
        throw std::out_of_range("witness index 7");
    }
};

constexpr simox::plugin::PluginDescriptor kCounting =
    simox::plugin::makeDescriptor<simox::collision::CollisionBackend, CountingBackend>("counting",
                                                                                       "test");

using simox::planning::PlannerStatus;
using simox::planning::State;

/// Goes straight to the goal; declares one parameter of each type.
class StraightPlanner final : public simox::planning::Planner
{
  public:
    StraightPlanner()
    {
        declareParam("step", "segment length", step);
        declareParam("max_iterations", "iteration cap", maxIterations);
        declareParam("shortcut", "whether to shortcut", shortcut);
        declareParam("label", "a name", label);
    }
    std::string name() const override { return "straight"; }

    double step = 0.1;
    int maxIterations = 10;
    bool shortcut = false;
    std::string label = "none";
    bool throwInSolve = false;

  protected:
    simox::planning::PlannerResult doSolve(const simox::planning::ProblemDefinition& problem,
                                           simox::planning::Termination&) override
    {
        if (throwInSolve)
            throw std::runtime_error("out of memory, pretend");
        const auto& goal = dynamic_cast<const simox::planning::GoalState&>(*problem.goal);
        return {{PlannerStatus::Code::ExactSolution, ""}, {problem.start, goal.state()}, {}};
    }
};

std::shared_ptr<const simox::planning::StateSpace> unitSquare()
{
    return std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                         Eigen::Vector2d(1, 1));
}

std::shared_ptr<const simox::planning::StateValidityChecker> leftHalfFree()
{
    return std::make_shared<simox::planning::FunctionValidityChecker>([](const State& s)
                                                                      { return s[0] < 0.5; });
}

} // namespace

TEST(CollisionBackendInterface, AModelKeepsItsBackendAliveAfterRegistryAndBackendAreDropped)
{
    std::shared_ptr<const simox::collision::CollisionModel> model;
    {
        simox::plugin::PluginRegistry registry;
        registry.addBuiltin(kCounting);
        auto backend = registry.create<simox::collision::CollisionBackend>("counting");
        model = backend->createModel(simox::geometry::TriMesh{});
        EXPECT_EQ(liveBackends, 1);
    }
    EXPECT_EQ(liveBackends, 1);
    EXPECT_NE(dynamic_cast<const CountingModel*>(model.get()), nullptr);
    model.reset();
    EXPECT_EQ(liveBackends, 0);
}

TEST(CollisionBackendInterface, ABackendOutsideASharedPtrStillMakesModels)
{
    CountingBackend backend;
    EXPECT_NE(backend.createModel(simox::geometry::TriMesh{}), nullptr);
}

TEST(CollisionBackendInterface, ConvertsABackendsStdExceptionNamingTheBackend)
{
    CountingBackend backend;
    auto model = backend.createModel(simox::geometry::TriMesh{});
    try
    {
        backend.distance(*model, Eigen::Isometry3d::Identity(), *model,
                         Eigen::Isometry3d::Identity(), {});
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(), "collision plugin 'counting': witness index 7");
    }
}

TEST(PlannerInterface, SetsDeclaredParametersOfEachTypeAndWidensIntegersToFloats)
{
    StraightPlanner planner;
    planner.setup(unitSquare(), leftHalfFree(),
                  {{"step", std::int64_t{2}},
                   {"max_iterations", std::int64_t{500}},
                   {"shortcut", true},
                   {"label", std::string("fast")}});
    EXPECT_DOUBLE_EQ(planner.step, 2.0);
    EXPECT_EQ(planner.maxIterations, 500);
    EXPECT_TRUE(planner.shortcut);
    EXPECT_EQ(planner.label, "fast");
    EXPECT_EQ(std::get<std::int64_t>(planner.param("max_iterations")), 500);
    ASSERT_EQ(planner.params().size(), 4u);
    EXPECT_EQ(planner.params()[0].name, "label"); // sorted by name
}

TEST(PlannerInterface, RejectsAWrongTypeAndAnUnknownParameterWithClearMessages)
{
    StraightPlanner planner;
    try
    {
        planner.setParam("max_iterations", 0.5);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(
            e.what(),
            "planner 'straight' parameter 'max_iterations': expected an integer, got float 0.5");
    }
    try
    {
        planner.setParam("sampling_size", 0.5);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_STREQ(e.what(), "planner 'straight' has no parameter 'sampling_size'; it has: "
                               "label, max_iterations, shortcut, step");
    }
}

TEST(PlannerInterface, ReportsFailuresAsStatusesNotExceptions)
{
    StraightPlanner planner;
    EXPECT_EQ(planner.solve(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.2), 1.0).status.code,
              PlannerStatus::Code::NotSetUp);
    planner.setup(unitSquare(), leftHalfFree());
    EXPECT_EQ(planner.solve(Eigen::Vector2d(0.9, 0.1), Eigen::Vector2d(0.2, 0.2), 1.0).status.code,
              PlannerStatus::Code::InvalidStart);
    EXPECT_EQ(planner.solve(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 1.5), 1.0).status.code,
              PlannerStatus::Code::InvalidGoal);
    auto solved = planner.solve(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.2), 1.0);
    EXPECT_TRUE(solved.status.solved());
    EXPECT_EQ(solved.path.size(), 2u);
    planner.throwInSolve = true;
    auto crashed = planner.solve(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.2, 0.2), 1.0);
    EXPECT_EQ(crashed.status.code, PlannerStatus::Code::Error);
    EXPECT_EQ(crashed.status.toString(), "error: planner plugin 'straight': out of memory, pretend");
}

TEST(StateSpace, MeasuresWeightedDistanceAndInterpolates)
{
    simox::planning::StateSpace space(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10),
                                      Eigen::Vector2d(1, 2));
    EXPECT_DOUBLE_EQ(space.distance(Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 2)), 5.0);
    EXPECT_TRUE(space.interpolate(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 8), 0.25)
                    .isApprox(Eigen::Vector2d(1, 2)));
    EXPECT_FALSE(space.satisfiesBounds(Eigen::Vector2d(11, 0)));
    EXPECT_THROW(simox::planning::StateSpace(Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)),
                 simox::Exception);
}
