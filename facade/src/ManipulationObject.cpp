#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <sstream>

namespace VirtualRobot
{

ManipulationObject::ManipulationObject(const std::string& name, VisualizationNodePtr visualization,
                                       CollisionModelPtr collisionModel, const Physics& physics)
    : Obstacle(name, std::move(visualization), std::move(collisionModel), physics)
{
}

ManipulationObject::~ManipulationObject() = default;

void ManipulationObject::addGraspSet(const GraspSetPtr& graspSet)
{
    THROW_VR_EXCEPTION_IF(!graspSet,
                          "ManipulationObject <" + getName() + ">: addGraspSet with a null set");
    THROW_VR_EXCEPTION_IF(hasGraspSet(graspSet), "ManipulationObject <" + getName() +
                                                     ">: grasp set <" + graspSet->getName() +
                                                     "> already added");
    THROW_VR_EXCEPTION_IF(getGraspSet(graspSet->getName()) != nullptr,
                          "ManipulationObject <" + getName() + ">: a grasp set named <" +
                              graspSet->getName() + "> already exists");
    graspSets_.push_back(graspSet);
}

bool ManipulationObject::removeGraspSet(const GraspSetPtr& graspSet)
{
    auto it = std::find(graspSets_.begin(), graspSets_.end(), graspSet);
    if (it == graspSets_.end())
        return false;
    graspSets_.erase(it);
    return true;
}

bool ManipulationObject::hasGraspSet(const GraspSetPtr& graspSet) const
{
    return std::find(graspSets_.begin(), graspSets_.end(), graspSet) != graspSets_.end();
}

bool ManipulationObject::hasGraspSet(const std::string& robotType, const std::string& eefName) const
{
    return getGraspSet(robotType, eefName) != nullptr;
}

GraspSetPtr ManipulationObject::getGraspSet(const std::string& robotType,
                                            const std::string& eefName) const
{
    for (const GraspSetPtr& g : graspSets_)
        if (g->getRobotType() == robotType && g->getEndEffector() == eefName)
            return g;
    return nullptr;
}

GraspSetPtr ManipulationObject::getGraspSet(const EndEffectorPtr& eef) const
{
    return eef ? getGraspSet(eef->getRobotType(), eef->getName()) : nullptr;
}

GraspSetPtr ManipulationObject::getGraspSet(const std::string& name) const
{
    for (const GraspSetPtr& g : graspSets_)
        if (g->getName() == name)
            return g;
    return nullptr;
}

GraspPtr ManipulationObject::getGrasp(const std::string& name) const
{
    for (const GraspSetPtr& set : graspSets_)
        if (GraspPtr g = set->getGrasp(name))
            return g;
    return nullptr;
}

ManipulationObjectPtr ManipulationObject::clone(const std::string& newName) const
{
    auto copy = std::make_shared<ManipulationObject>(newName.empty() ? getName() : newName);
    copyInto(*copy);
    for (const GraspSetPtr& g : graspSets_)
        copy->addGraspSet(g->clone());
    return copy;
}

std::string ManipulationObject::toString() const
{
    std::ostringstream s;
    s << "Manipulation" << SceneObject::toString() << ", " << graspSets_.size() << " grasp sets";
    return s.str();
}

} // namespace VirtualRobot
