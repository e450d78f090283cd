#pragma once
// Simox scene XML (<Scene>) -> a plain description with every robot model, object and mesh
// loaded and every cross reference checked. SceneIO builds the facade Scene from it only when
// everything succeeded. Internal to the library.

#include "object_reader.hpp"

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace VirtualRobot::xmlio
{

/// A scene <Robot>: the loaded model (with the scene's node sets added) and what the scene says
/// about it.
struct SceneRobotSpec
{
    std::string name; ///< the scene's name attribute
    std::shared_ptr<const simox::model::RobotModel> model;
    /// Values only for nodes the robot has (unknown names were dropped with a warning).
    std::vector<simox::model::ConfigurationSpec> configurations;
    std::string initConfig; ///< "" when none
    simox::Pose globalPose = simox::Pose::Identity();
};

struct SceneObjectSetSpec
{
    std::string name;
    std::vector<std::string> members; ///< obstacle / manipulation object names, all checked
};

struct TrajectorySpec
{
    std::string name;
    std::size_t robot = 0; ///< index into SceneSpec::robots
    std::string nodeSet;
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

struct SceneReadOptions
{
    RobotIO::RobotDescription robotDescription = RobotIO::eFull;
    bool strict = false;
    simox::WarningSink warnings;
    const simox::geometry::MeshLoaderSet* meshLoaders = nullptr;
};

/// Reads the <Scene> root of `document` (spec 8, 9); relative names resolve from `context`.
SceneSpec readScene(const simox::xml::Document& document, const PathContext& context,
                    const SceneReadOptions& options);

} // namespace VirtualRobot::xmlio
