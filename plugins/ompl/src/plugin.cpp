#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/ompl/ompl_planner.hpp>

SIMOX_PLUGIN(simox::planning::Planner, simox::planning::OmplPlanner, "ompl",
             "OMPL's geometric planners (RRTConnect, RRT, RRT*, PRM, KPIECE1, BIT*, ...): "
             "the algorithm a parameter");
