#include <simox/collision/pqp_backend.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/planning/planners/birrt.hpp>
#include <simox/planning/planners/rrt.hpp>
#include <simox/plugin/plugin_discovery.hpp>

namespace simox::plugin
{

// The implementations linked into libsimox-core, registered explicitly (no static-initialisation
// registry). A module that adds a built-in implementation adds one line here:
//     static constexpr PluginDescriptor kPqp = makeDescriptor<collision::CollisionBackend,
//                                                            collision::PqpBackend>("pqp", "...");
//     registry.addBuiltin(kPqp);
void registerBuiltinPlugins(PluginRegistry& registry)
{
    static constexpr PluginDescriptor kPqp =
        makeDescriptor<collision::CollisionBackend, collision::PqpBackend>(
            "pqp", "built-in OBB-tree collision and distance (after PQP)");
    registry.addBuiltin(kPqp);
    static constexpr PluginDescriptor kJacobianIk = makeDescriptor<ik::IkSolverPlugin, ik::JacobianIkSolver>(
        "jacobian", "GenericIK: damped pseudo-inverse gradient descent with random restarts");
    registry.addBuiltin(kJacobianIk);
    static constexpr PluginDescriptor kRrt = makeDescriptor<planning::Planner, planning::Rrt>(
        "rrt", "RRT: one tree from the start with goal bias (Simox's Saba::Rrt)");
    registry.addBuiltin(kRrt);
    static constexpr PluginDescriptor kBiRrt = makeDescriptor<planning::Planner, planning::BiRrt>(
        "birrt", "bidirectional RRT, trees from start and goal (Simox's Saba::BiRrt)");
    registry.addBuiltin(kBiRrt);
    static constexpr PluginDescriptor kIkRrt = makeDescriptor<planning::Planner, planning::IkRrt>(
        "ik-rrt", "IK-RRT: a BiRRT with goal roots sampled by IK (Simox's Saba::GraspIkRrt)");
    registry.addBuiltin(kIkRrt);
    grasping::registerBuiltinQualityMeasures(registry);
}

} // namespace simox::plugin
