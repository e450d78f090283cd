// Must not compile against the engine's include path alone (tests/layers/CMakeLists.txt): the
// manual's GraspStudio headers are the facade's, like VirtualRobot's.
#include <simox/grasping/grasp_planner.hpp>
#include <GraspPlanning/GraspStudio.h>
