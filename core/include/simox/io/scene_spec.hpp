#pragma once
// What a Simox scene (<Scene>; spec sections 8, 9) declares, as plain data: what the scene
// reader returns (every model, object and mesh loaded, every cross reference checked) and the
// scene writer takes. The facade builds its Scene from a finished description.

#include <simox/io/object_spec.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace simox::io
{

/// A scene <Robot>: the loaded model (with the scene's node sets added) and what the scene says
/// about it.
struct SceneRobotSpec
{
    std::string name; ///< the scene's name attribute
    /// The robot file's model with the scene's node sets added; its filename() is the <File>.
    std::shared_ptr<const model::RobotModel> model;
    /// The node sets the scene adds to the file's robot (also in the model), in file order.
    std::vector<std::string> sceneNodeSets;
    /// Values only for nodes the robot has (unknown names were dropped with a warning).
    std::vector<model::ConfigurationSpec> configurations;
    std::string initConfig; ///< "" when none
    Pose globalPose = Pose::Identity();
};

struct SceneObjectSetSpec
{
    std::string name;
    std::vector<std::string> members; ///< obstacle / manipulation object names, all checked
};

struct TrajectorySpec
{
    std::string name;
    /// Index into SceneSpec::robots (robots.size() when the robot is not in the scene).
    std::size_t robot = 0;
    /// The <Trajectory Robot> attribute, what the writer writes: the robot's type.
    std::string robotType;
    std::string nodeSet;
    /// The size of the node set, which every point has.
    std::size_t dimension = 0;
    std::vector<Eigen::VectorXd> points;
};

struct SceneSpec
{
    std::string name;
    std::vector<SceneRobotSpec> robots;
    std::vector<ObjectSpec> obstacles;
    std::vector<ObjectSpec> manipulationObjects;
    std::vector<SceneObjectSetSpec> sceneObjectSets;
    std::vector<TrajectorySpec> trajectories;
};

} // namespace simox::io
