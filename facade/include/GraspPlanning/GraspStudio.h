#pragma once
// The manual's GraspStudio (chapter 5): forward declarations and the `XxxPtr` aliases. The
// classes are thin wrappers over the engine's simox::grasping; include their headers
// (GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h, ...) for the definitions.

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <memory>

namespace GraspStudio
{

class BasicGraspQualityMeasure;
class GraspQualityMeasure;
class GraspQualityMeasureWrenchSpace;
class GraspQualityMeasureWrenchSpaceNotNormalized;
class ApproachMovementGenerator;
class ApproachMovementSurfaceNormal;
class GraspPlanner;
class GenericGraspPlanner;
struct GraspPlannerEvaluation;

using BasicGraspQualityMeasurePtr = std::shared_ptr<BasicGraspQualityMeasure>;
using GraspQualityMeasurePtr = std::shared_ptr<GraspQualityMeasure>;
using GraspQualityMeasureWrenchSpacePtr = std::shared_ptr<GraspQualityMeasureWrenchSpace>;
using GraspQualityMeasureWrenchSpaceNotNormalizedPtr =
    std::shared_ptr<GraspQualityMeasureWrenchSpaceNotNormalized>;
using ApproachMovementGeneratorPtr = std::shared_ptr<ApproachMovementGenerator>;
using ApproachMovementSurfaceNormalPtr = std::shared_ptr<ApproachMovementSurfaceNormal>;
using GraspPlannerPtr = std::shared_ptr<GraspPlanner>;
using GenericGraspPlannerPtr = std::shared_ptr<GenericGraspPlanner>;

} // namespace GraspStudio
