#pragma once
// Forward declarations of the io module, so headers that only pass these around need not
// include their definitions.

namespace simox::io
{
enum class RobotDescription;
struct LoadOptions;
enum class ObjectKind;
struct GraspSpec;
struct GraspSetSpec;
struct ObjectSpec;
struct SceneRobotSpec;
struct SceneObjectSetSpec;
struct TrajectorySpec;
struct SceneSpec;
struct RobotWriteOptions;
} // namespace simox::io
