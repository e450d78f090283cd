#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>

SIMOX_PLUGIN(simox::ik::IkSolverPlugin, simox::ik::AnalyticIkSolver, "analytic",
             "Closed-form IK for arms of known geometry (UR type, Panda type), nearest the seed");
