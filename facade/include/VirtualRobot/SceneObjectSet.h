#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// A named group of scene objects (obstacles, manipulation objects, robot nodes), e.g. the
/// environment a planner checks against.
class SIMOX_FACADE_EXPORT SceneObjectSet
{
  public:
    explicit SceneObjectSet(const std::string& name = "");

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }

    /// False (and no change) when the object is null or already in the set.
    bool addSceneObject(const SceneObjectPtr& object);
    bool addSceneObjects(const SceneObjectSetPtr& set);
    bool addSceneObjects(const RobotNodeSetPtr& set);
    bool addSceneObjects(const std::vector<RobotNodePtr>& nodes);
    bool removeSceneObject(const SceneObjectPtr& object);
    bool hasSceneObject(const SceneObjectPtr& object) const;
    bool hasSceneObject(const std::string& name) const;
    /// Null when no object has that name.
    SceneObjectPtr getSceneObject(const std::string& name) const;
    SceneObjectPtr getSceneObject(std::size_t i) const;

    const std::vector<SceneObjectPtr>& getSceneObjects() const { return objects_; }
    unsigned int getSize() const { return static_cast<unsigned int>(objects_.size()); }
    /// The collision models of the objects that have one.
    std::vector<CollisionModelPtr> getCollisionModels() const;

    SceneObjectSetPtr clone(const std::string& newName = "") const;
    std::string toXML(int tabs = 0) const;

  private:
    std::string name_;
    std::vector<SceneObjectPtr> objects_;
};

} // namespace VirtualRobot
