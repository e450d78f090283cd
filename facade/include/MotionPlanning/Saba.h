#pragma once
// Saba, the manual's motion-planning library (chapter 4): the classes at their original headers,
// a thin layer over the engine's robot-agnostic planners (simox::planning).

#include <VirtualRobot/VirtualRobot.h>

#include <memory>

namespace Saba
{

class CSpace;
class CSpaceSampled;
class CSpacePath;
class CSpaceTree;
class MotionPlanner;
class Rrt;
class BiRrt;
class GraspIkRrt;
class ShortcutProcessor;

using CSpacePtr = std::shared_ptr<CSpace>;
using CSpaceSampledPtr = std::shared_ptr<CSpaceSampled>;
using CSpacePathPtr = std::shared_ptr<CSpacePath>;
using CSpaceTreePtr = std::shared_ptr<CSpaceTree>;
using MotionPlannerPtr = std::shared_ptr<MotionPlanner>;
using RrtPtr = std::shared_ptr<Rrt>;
using BiRrtPtr = std::shared_ptr<BiRrt>;
using GraspIkRrtPtr = std::shared_ptr<GraspIkRrt>;
using ShortcutProcessorPtr = std::shared_ptr<ShortcutProcessor>;

} // namespace Saba
