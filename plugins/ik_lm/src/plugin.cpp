#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/ik_lm/lm_ik_solver.hpp>

SIMOX_PLUGIN(simox::ik::IkSolverPlugin, simox::ik::LmIkSolver, "lm",
             "Levenberg-Marquardt IK with joint limits and random restarts (analytic Jacobian)");
