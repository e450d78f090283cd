#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <iostream>
#include <sstream>

namespace VirtualRobot
{

namespace
{

template <typename T>
std::shared_ptr<T> findByName(const std::vector<std::shared_ptr<T>>& items, const std::string& name)
{
    for (const auto& item : items)
        if (item->getName() == name)
            return item;
    return nullptr;
}

template <typename T>
bool eraseItem(std::vector<std::shared_ptr<T>>& items, const std::shared_ptr<T>& item)
{
    auto it = std::find(items.begin(), items.end(), item);
    if (it == items.end())
        return false;
    items.erase(it);
    return true;
}

template <typename T>
void addUnique(std::vector<std::shared_ptr<T>>& items, const std::shared_ptr<T>& item,
               const std::string& what, const std::string& scene)
{
    THROW_VR_EXCEPTION_IF(!item, "Scene <" + scene + ">: add" + what + " with null");
    if (std::find(items.begin(), items.end(), item) == items.end())
        items.push_back(item);
}

} // namespace

Scene::Scene(const std::string& name) : name_(name) {}

void Scene::addRobot(const RobotPtr& robot)
{
    addUnique(robots_, robot, "Robot", name_);
}

bool Scene::removeRobot(const RobotPtr& robot)
{
    robotConfigs_.erase(std::remove_if(robotConfigs_.begin(), robotConfigs_.end(),
                                       [&](const auto& e) { return e.first == robot; }),
                        robotConfigs_.end());
    trajectories_.erase(std::remove_if(trajectories_.begin(), trajectories_.end(),
                                       [&](const TrajectoryPtr& t)
                                       { return t->getRobotNodeSet()->getRobot() == robot; }),
                        trajectories_.end());
    return eraseItem(robots_, robot);
}

bool Scene::hasRobot(const RobotPtr& robot) const
{
    return std::find(robots_.begin(), robots_.end(), robot) != robots_.end();
}

bool Scene::hasRobot(const std::string& name) const
{
    return getRobot(name) != nullptr;
}

RobotPtr Scene::getRobot(const std::string& name) const
{
    if (RobotPtr r = findByName(robots_, name))
        return r;
    for (const RobotPtr& r : robots_)
        if (r->getType() == name)
            return r;
    return nullptr;
}

void Scene::addRobotConfig(const RobotPtr& robot, const RobotConfigPtr& config)
{
    THROW_VR_EXCEPTION_IF(!robot || !config, "Scene <" + name_ + ">: addRobotConfig with null");
    auto it = std::find_if(robotConfigs_.begin(), robotConfigs_.end(),
                           [&](const auto& e) { return e.first == robot; });
    if (it == robotConfigs_.end())
    {
        robotConfigs_.emplace_back(robot, std::vector<RobotConfigPtr>{config});
        return;
    }
    for (RobotConfigPtr& c : it->second)
        if (c->getName() == config->getName())
        {
            c = config;
            return;
        }
    it->second.push_back(config);
}

std::vector<RobotConfigPtr> Scene::getRobotConfigs(const RobotPtr& robot) const
{
    for (const auto& [r, configs] : robotConfigs_)
        if (r == robot)
            return configs;
    return {};
}

RobotConfigPtr Scene::getRobotConfig(const std::string& robotName, const std::string& name) const
{
    const RobotPtr robot = getRobot(robotName);
    if (!robot)
        return nullptr;
    for (const RobotConfigPtr& c : getRobotConfigs(robot))
        if (c->getName() == name)
            return c;
    return nullptr;
}

void Scene::addObstacle(const ObstaclePtr& obstacle)
{
    addUnique(obstacles_, obstacle, "Obstacle", name_);
}

bool Scene::removeObstacle(const ObstaclePtr& obstacle)
{
    return eraseItem(obstacles_, obstacle);
}

bool Scene::hasObstacle(const std::string& name) const
{
    return getObstacle(name) != nullptr;
}

ObstaclePtr Scene::getObstacle(const std::string& name) const
{
    return findByName(obstacles_, name);
}

void Scene::addManipulationObject(const ManipulationObjectPtr& object)
{
    addUnique(manipulationObjects_, object, "ManipulationObject", name_);
}

bool Scene::removeManipulationObject(const ManipulationObjectPtr& object)
{
    return eraseItem(manipulationObjects_, object);
}

bool Scene::hasManipulationObject(const std::string& name) const
{
    return getManipulationObject(name) != nullptr;
}

ManipulationObjectPtr Scene::getManipulationObject(const std::string& name) const
{
    return findByName(manipulationObjects_, name);
}

void Scene::addSceneObjectSet(const SceneObjectSetPtr& set)
{
    addUnique(sceneObjectSets_, set, "SceneObjectSet", name_);
}

bool Scene::hasSceneObjectSet(const std::string& name) const
{
    return getSceneObjectSet(name) != nullptr;
}

SceneObjectSetPtr Scene::getSceneObjectSet(const std::string& name) const
{
    return findByName(sceneObjectSets_, name);
}

void Scene::addTrajectory(const TrajectoryPtr& trajectory)
{
    addUnique(trajectories_, trajectory, "Trajectory", name_);
}

bool Scene::hasTrajectory(const std::string& name) const
{
    return getTrajectory(name) != nullptr;
}

TrajectoryPtr Scene::getTrajectory(const std::string& name) const
{
    return findByName(trajectories_, name);
}

std::vector<TrajectoryPtr> Scene::getTrajectories(const std::string& robotName) const
{
    const RobotPtr robot = getRobot(robotName);
    std::vector<TrajectoryPtr> result;
    for (const TrajectoryPtr& t : trajectories_)
        if (robot && t->getRobotNodeSet()->getRobot() == robot)
            result.push_back(t);
    return result;
}

std::string Scene::toString() const
{
    std::ostringstream s;
    s << "Scene <" << name_ << ">: " << robots_.size() << " robots, " << obstacles_.size()
      << " obstacles, " << manipulationObjects_.size() << " manipulation objects, "
      << sceneObjectSets_.size() << " object sets, " << trajectories_.size() << " trajectories\n";
    for (const RobotPtr& r : robots_)
    {
        s << "  robot <" << r->getName() << "> (" << r->getType() << ")";
        for (const RobotConfigPtr& c : getRobotConfigs(r))
            s << " config <" << c->getName() << ">";
        s << "\n";
    }
    for (const ObstaclePtr& o : obstacles_)
        s << "  obstacle <" << o->getName() << ">\n";
    for (const ManipulationObjectPtr& o : manipulationObjects_)
        s << "  manipulation object <" << o->getName() << ">\n";
    for (const SceneObjectSetPtr& o : sceneObjectSets_)
        s << "  object set <" << o->getName() << "> (" << o->getSize() << " objects)\n";
    for (const TrajectoryPtr& t : trajectories_)
        s << "  trajectory <" << t->getName() << "> (" << t->getNumberOfPoints() << " points)\n";
    return s.str();
}

void Scene::print() const
{
    std::cout << toString();
}

} // namespace VirtualRobot
