// Must not compile against the engine's include path alone (tests/layers/CMakeLists.txt).
#include <simox/model/robot_model.hpp>
#include <VirtualRobot/Robot.h>
