#pragma once
// Forward declarations of the grasping module (simox::grasping).

#include <memory>

namespace simox::grasping
{

struct ContactInfo;
struct GraspContact;
struct Grasp;
class HandWorld;
class GraspObject;
class ObjectPreparation;
class GraspQualityMeasure;
class SurfaceNormalApproach;
class GraspPlanner;

using HandWorldPtr = std::shared_ptr<const HandWorld>;
using GraspObjectPtr = std::shared_ptr<const GraspObject>;

} // namespace simox::grasping
