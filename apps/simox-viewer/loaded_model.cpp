#include "loaded_model.hpp"

#include "model_files.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <simox/core/exception.hpp>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>

namespace simox::viewer
{

std::string GraspSetEntry::label() const
{
    return object->getName() + ": " + graspSet->getName() + " (" + graspSet->getRobotType() + "/" +
           graspSet->getEndEffector() + ")";
}

std::unique_ptr<LoadedModel> LoadedModel::load(const std::string& file)
{
    auto model = std::make_unique<LoadedModel>();
    model->file_ = file;
    switch (tool::detectModelFileKind(file))
    {
    case tool::ModelFileKind::Robot:
        model->kind_ = ModelKind::Robot;
        model->robots_.push_back(VirtualRobot::RobotIO::loadRobot(file));
        break;
    case tool::ModelFileKind::ManipulationObject:
        model->kind_ = ModelKind::ManipulationObject;
        model->objects_.push_back(VirtualRobot::ObjectIO::loadManipulationObject(file));
        break;
    case tool::ModelFileKind::Obstacle:
        model->kind_ = ModelKind::Obstacle;
        model->obstacles_.push_back(VirtualRobot::ObjectIO::loadObstacle(file));
        break;
    case tool::ModelFileKind::Scene:
        model->kind_ = ModelKind::Scene;
        model->scene_ = VirtualRobot::SceneIO::loadScene(file);
        model->robots_ = model->scene_->getRobots();
        model->obstacles_ = model->scene_->getObstacles();
        model->objects_ = model->scene_->getManipulationObjects();
        break;
    }
    return model;
}

std::string LoadedModel::name() const
{
    if (scene_)
        return scene_->getName();
    if (!robots_.empty())
        return robots_.front()->getName();
    if (!objects_.empty())
        return objects_.front()->getName();
    if (!obstacles_.empty())
        return obstacles_.front()->getName();
    return file_;
}

std::vector<VirtualRobot::SceneObjectPtr> LoadedModel::closingObstacles() const
{
    std::vector<VirtualRobot::SceneObjectPtr> result(obstacles_.begin(), obstacles_.end());
    result.insert(result.end(), objects_.begin(), objects_.end());
    return result;
}

std::vector<GraspSetEntry> LoadedModel::graspSets() const
{
    std::vector<GraspSetEntry> result;
    for (const auto& object : objects_)
    {
        for (const auto& set : object->getGraspSets())
            result.push_back({object, set});
    }
    return result;
}

VirtualRobot::EndEffectorPtr
LoadedModel::endEffectorFor(const VirtualRobot::GraspSet& graspSet) const
{
    for (const auto& robot : robots_)
    {
        if (robot->getType() == graspSet.getRobotType() &&
            robot->hasEndEffector(graspSet.getEndEffector()))
            return robot->getEndEffector(graspSet.getEndEffector());
    }
    return nullptr;
}

void LoadedModel::setJointValue(const std::string& nodeName, float value)
{
    std::string searched;
    for (const auto& robot : robots_)
    {
        if (robot->hasRobotNode(nodeName))
        {
            robot->setJointValue(nodeName, value);
            return;
        }
        searched += (searched.empty() ? "" : ", ") + robot->getName();
    }
    throw simox::Exception(
        "no robot node '" + nodeName + "' in " +
        (searched.empty() ? std::string("a model without robots") : "robot(s) " + searched));
}

simox::visualization::DrawList LoadedModel::draw(const ViewSettings& settings) const
{
    simox::visualization::DrawList list;
    for (const auto& robot : robots_)
        simox::visualization::addRobot(list, *robot, settings.drawing);
    for (const auto& obstacle : obstacles_)
        simox::visualization::addSceneObject(list, *obstacle, settings.drawing);
    for (const auto& object : objects_)
        simox::visualization::addSceneObject(list, *object, settings.drawing);

    if (settings.graspSet == ViewSettings::kNoGraspSets)
        return list;
    const std::vector<GraspSetEntry> entries = graspSets();
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
        if (settings.graspSet != ViewSettings::kAllGraspSets &&
            settings.graspSet != static_cast<int>(i))
            continue;
        const GraspSetEntry& entry = entries[i];
        const Eigen::Matrix4f objectPose = entry.object->getGlobalPose();
        simox::visualization::addGraspFrames(list, *entry.graspSet, objectPose);
        if (!settings.showHand)
            continue;
        if (const VirtualRobot::EndEffectorPtr eef = endEffectorFor(*entry.graspSet))
        {
            for (const auto& grasp : entry.graspSet->getGrasps())
                simox::visualization::addHandAtGrasp(list, *eef, *grasp, objectPose,
                                                     settings.drawing);
        }
    }
    return list;
}

} // namespace simox::viewer
