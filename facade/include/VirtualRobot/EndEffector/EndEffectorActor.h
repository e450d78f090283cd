#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <simox/model/end_effector_spec.hpp>
#include <string>
#include <utility>
#include <vector>

namespace VirtualRobot
{

/// A group of an end effector's joints that close together (<Actor>), e.g. one finger.
/// Owned by its EndEffector (and so by the robot).
class SIMOX_FACADE_EXPORT EndEffectorActor
{
  public:
    /// Which collisions stop a node while closing (bit flags, <Node considerCollisions>).
    enum CollisionMode
    {
        eNone = simox::model::ConsiderNone,
        eActors = simox::model::ConsiderActors,
        eStatic = simox::model::ConsiderStatic,
        eAll = simox::model::ConsiderAll
    };
    struct ActorDefinition
    {
        RobotNodePtr robotNode;
        /// Signed closing speed factor (1: close towards the upper limit, -1: the lower one).
        float directionAndSpeed = 1.0f;
        int colMode = eAll;
    };

    const std::string& getName() const { return spec_.name; }
    std::vector<RobotNodePtr> getRobotNodes() const;
    std::vector<ActorDefinition> getDefinition() const;
    bool hasNode(const RobotNodePtr& node) const;
    /// The closing factor of `node`; 0 when the node is not part of this actor.
    float getDirection(const RobotNodePtr& node) const;
    /// True when `node` is stopped by collisions with actors (resp. statics).
    bool isColliding(const RobotNodePtr& node, CollisionMode mode) const;
    const simox::model::ActorSpec& getSpec() const { return spec_; }

    /// Moves every joint to its opening limit (lo when it closes upwards, hi otherwise).
    void open();

  private:
    friend class EndEffector;
    EndEffectorActor(Robot& robot, simox::model::ActorSpec spec)
        : robot_(&robot), spec_(std::move(spec))
    {
    }
    const simox::model::ActorNodeSpec* find(const RobotNodePtr& node) const;

    Robot* robot_;
    simox::model::ActorSpec spec_;
};

} // namespace VirtualRobot
