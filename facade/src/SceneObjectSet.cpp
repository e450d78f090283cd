#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <algorithm>
#include <sstream>

namespace VirtualRobot
{

SceneObjectSet::SceneObjectSet(const std::string& name) : name_(name) {}

bool SceneObjectSet::addSceneObject(const SceneObjectPtr& object)
{
    if (!object || hasSceneObject(object))
        return false;
    objects_.push_back(object);
    return true;
}

bool SceneObjectSet::addSceneObjects(const SceneObjectSetPtr& set)
{
    if (!set)
        return false;
    bool added = false;
    for (const SceneObjectPtr& o : set->getSceneObjects())
        added = addSceneObject(o) || added;
    return added;
}

bool SceneObjectSet::addSceneObjects(const RobotNodeSetPtr& set)
{
    return set && addSceneObjects(set->getAllRobotNodes());
}

bool SceneObjectSet::addSceneObjects(const std::vector<RobotNodePtr>& nodes)
{
    bool added = false;
    for (const RobotNodePtr& n : nodes)
        added = addSceneObject(n) || added;
    return added;
}

bool SceneObjectSet::removeSceneObject(const SceneObjectPtr& object)
{
    auto it = std::find(objects_.begin(), objects_.end(), object);
    if (it == objects_.end())
        return false;
    objects_.erase(it);
    return true;
}

bool SceneObjectSet::hasSceneObject(const SceneObjectPtr& object) const
{
    return std::find(objects_.begin(), objects_.end(), object) != objects_.end();
}

bool SceneObjectSet::hasSceneObject(const std::string& name) const
{
    return getSceneObject(name) != nullptr;
}

SceneObjectPtr SceneObjectSet::getSceneObject(const std::string& name) const
{
    for (const SceneObjectPtr& o : objects_)
        if (o->getName() == name)
            return o;
    return nullptr;
}

SceneObjectPtr SceneObjectSet::getSceneObject(std::size_t i) const
{
    return i < objects_.size() ? objects_[i] : nullptr;
}

std::vector<CollisionModelPtr> SceneObjectSet::getCollisionModels() const
{
    std::vector<CollisionModelPtr> result;
    for (const SceneObjectPtr& o : objects_)
        if (CollisionModelPtr c = o->getCollisionModel())
            result.push_back(std::move(c));
    return result;
}

SceneObjectSetPtr SceneObjectSet::clone(const std::string& newName) const
{
    auto copy = std::make_shared<SceneObjectSet>(newName.empty() ? name_ : newName);
    copy->objects_ = objects_;
    return copy;
}

std::string SceneObjectSet::toXML(int tabs) const
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s << t << "<SceneObjectSet name='" << name_ << "'>\n";
    for (const SceneObjectPtr& o : objects_)
        s << t << "\t<SceneObject name='" << o->getName() << "'/>\n";
    s << t << "</SceneObjectSet>\n";
    return s.str();
}

} // namespace VirtualRobot
