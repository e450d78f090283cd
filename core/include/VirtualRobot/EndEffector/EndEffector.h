#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <simox/core/export.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// An end effector of a robot (<Endeffector>): base, TCP, grasp centre point, static nodes,
/// actors and preshapes. Owned by the robot.
///
/// closeActors() needs collision checking and is implemented by the collision issue; until then
/// every closeActors overload throws VirtualRobotException.
class SIMOX_CORE_EXPORT EndEffector
{
  public:
    /// One contact found while closing.
    struct ContactInfo
    {
        EndEffectorPtr eef;
        EndEffectorActorPtr actor;
        RobotNodePtr robotNode;
        SceneObjectPtr obstacle;
        float distance = 0.0f;
        Eigen::Vector3f contactPointFingerLocal = Eigen::Vector3f::Zero();
        Eigen::Vector3f contactPointObstacleLocal = Eigen::Vector3f::Zero();
        Eigen::Vector3f contactPointFingerGlobal = Eigen::Vector3f::Zero();
        Eigen::Vector3f contactPointObstacleGlobal = Eigen::Vector3f::Zero();
        Eigen::Vector3f approachDirectionGlobal = Eigen::Vector3f::Zero();
    };

    ~EndEffector();
    EndEffector(const EndEffector&) = delete;
    EndEffector& operator=(const EndEffector&) = delete;

    const std::string& getName() const { return spec_.name; }
    RobotPtr getRobot() const;
    const std::string& getRobotType() const;
    const simox::model::EndEffectorSpec& getSpec() const { return spec_; }

    RobotNodePtr getBase() const;
    RobotNodePtr getTcp() const;
    RobotNodePtr getTCP() const { return getTcp(); }
    std::string getTcpName() const;
    RobotNodePtr getGCP() const;
    std::vector<RobotNodePtr> getStatics() const;
    std::vector<EndEffectorActorPtr> getActors() const;
    EndEffectorActorPtr getActor(const std::string& name) const;
    bool hasActor(const std::string& name) const;
    /// The nodes of all statics and actors.
    std::vector<RobotNodePtr> getAllNodes() const;
    std::vector<CollisionModelPtr> getCollisionModels() const;

    /// A new configuration with the preshape's values; null when there is no such preshape.
    RobotConfigPtr getPreshape(const std::string& name) const;
    std::vector<RobotConfigPtr> getPreshapes() const;
    std::vector<std::string> getPreshapeNames() const;
    bool hasPreshape(const std::string& name) const;
    /// Applies the preshape's joint values; false when there is no such preshape.
    bool setPreshape(const std::string& name);

    /// The actors' joint values as a configuration.
    RobotConfigPtr getConfiguration() const;

    /// Moves every actor joint to its opening limit.
    void openActors();
    /// Closes the actors until they collide (self-collisions and `obstacles`).
    /// Not available yet: throws VirtualRobotException (collision issue).
    std::vector<ContactInfo> closeActors(const SceneObjectSetPtr& obstacles = {},
                                         float stepSize = 0.02f);
    std::vector<ContactInfo> closeActors(const SceneObjectPtr& obstacle, float stepSize = 0.02f);
    std::vector<ContactInfo> closeActors(const std::vector<SceneObjectPtr>& obstacles,
                                         float stepSize = 0.02f);

    std::string toString() const;
    void print() const;

  private:
    friend class Robot;
    EndEffector(Robot& robot, simox::model::EndEffectorSpec spec);
    void setSpec(simox::model::EndEffectorSpec spec);
    RobotNodePtr nodeAt(simox::model::NodeIndex index) const;
    EndEffectorPtr self() const;

    Robot* robot_;
    simox::model::EndEffectorSpec spec_;
    std::vector<std::unique_ptr<EndEffectorActor>> actors_;
};

} // namespace VirtualRobot
