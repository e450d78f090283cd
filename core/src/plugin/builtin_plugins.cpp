#include <simox/collision/pqp_backend.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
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
    grasping::registerBuiltinQualityMeasures(registry);
}

} // namespace simox::plugin
