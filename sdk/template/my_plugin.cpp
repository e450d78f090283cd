// Skeleton of a plugin. Pick the interface of your kind:
//   collision      simox/collision/collision_backend.hpp      simox::collision::CollisionBackend
//   mesh-loader    simox/geometry/mesh_loader.hpp             simox::geometry::MeshLoader
//   visualization  simox/visualization/visualization_backend.hpp
//   simox::visualization::VisualizationBackend ik-solver      simox/ik/ik_solver_plugin.hpp
//   simox::ik::IkSolverPlugin planner        simox/planning/planner.hpp simox::planning::Planner
//   grasp-quality  simox/grasping/grasp_quality_measure.hpp    simox::grasping::GraspQualityMeasure
// and implement its pure virtual functions (the do* hooks and name()).
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

namespace
{

// Keep the class in an anonymous namespace: only the descriptor leaves the library.
class MyPlanner final : public simox::planning::Planner
{
  public:
    // Must be default-constructible: the registry creates it through the descriptor's factory.
    // A constructor may throw; the registry then refuses the plugin and reports the message.
    MyPlanner()
    {
        // Parameters a config sets in [planner.my-planner]: my_option = 2.0
        declareParam("my_option", "what it changes", myOption_);
    }

    std::string name() const override { return "my-planner"; }

  protected:
    simox::planning::PlannerResult doSolve(const simox::planning::ProblemDefinition& problem,
                                           simox::planning::Termination& termination) override
    {
        static_cast<void>(termination); // poll termination.shouldStop(i) in a loop
        // space() describes the problem, isValid() / checkMotion() check through the shared
        // motion validator; report failures in the status.
        const auto* goal = dynamic_cast<const simox::planning::GoalState*>(problem.goal.get());
        if (!goal)
            return {{simox::planning::PlannerStatus::Code::InvalidRequest, "needs a goal state"},
                    {},
                    {}};
        if (!checkMotion(problem.start, goal->state()))
            return {{simox::planning::PlannerStatus::Code::Timeout, "the straight line is blocked"},
                    {},
                    {}};
        return {{simox::planning::PlannerStatus::Code::ExactSolution, ""},
                {problem.start, goal->state()},
                {}};
    }

  private:
    double myOption_ = 1.0;
};

} // namespace

// Exactly once per library: interface, implementation, the NAME of simox_add_plugin, one line.
SIMOX_PLUGIN(simox::planning::Planner, MyPlanner, "my-planner",
             "Goes straight if it can (template)");
