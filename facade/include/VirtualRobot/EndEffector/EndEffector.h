#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/model/end_effector_spec.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// An end effector of a robot (<Endeffector>): base, TCP, grasp centre point, static nodes,
/// actors and preshapes. Owned by the robot.

class SIMOX_FACADE_EXPORT EndEffector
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

    /// Moves every actor joint to its opening limit, without collision checks.
    void openActors();
    /// Simox's openActors(obstacles, step): closeActors against the joints' directions, so a
    /// finger stops where it would hit an obstacle, another actor or a static part.
    std::vector<ContactInfo> openActors(const SceneObjectSetPtr& obstacles, float stepSize = 0.02f);
    std::vector<ContactInfo> openActors(const SceneObjectPtr& obstacle, float stepSize = 0.02f);
    /// Closes the actors until they collide (simox::grasping::moveActors over this robot's data
    /// and a hand world of the obstacles; see there for the rules): each round steps every
    /// moving joint by `stepSize` * its direction (rad, or mm for prismatic joints) and tests
    /// its actor's bodies against `obstacles` (any considerCollisions but None), the other
    /// actors (Actors bit) and the statics (Static bit). A collision undoes that step and blocks
    /// the joint; the last step ends exactly on the joint limit. When a run took more than two
    /// rounds it is repeated from the reached pose (blocked joints may be free by then).
    /// Returns one contact per (finger body, obstacle), measured with the blocked step undone:
    /// closest points (global, and in the obstacle's frame), their small distance, and the
    /// direction the finger point would move with one more step. Throws
    /// VirtualRobotException for a step size that is not finite and > 0.
    std::vector<ContactInfo> closeActors(const SceneObjectSetPtr& obstacles = {},
                                         float stepSize = 0.02f);
    std::vector<ContactInfo> closeActors(const SceneObjectPtr& obstacle, float stepSize = 0.02f);
    std::vector<ContactInfo> closeActors(const std::vector<SceneObjectPtr>& obstacles,
                                         float stepSize = 0.02f);
    /// Adds a contact for each static part (palm) within `maxDistance` mm of `obstacle`, with
    /// approach direction -approachDir (Simox: approachDir points away from the object, as the
    /// approach movement's surface normal does).
    void addStaticPartContacts(const SceneObjectPtr& obstacle, std::vector<ContactInfo>& contacts,
                               const Eigen::Vector3f& approachDir, float maxDistance = 3.0f);

    /// The checker closeActors() uses; by default one built-in (`pqp`) checker per end effector,
    /// created on first use, so repeated closing reuses its collision models.
    void setCollisionChecker(CollisionCheckerPtr checker);
    CollisionCheckerPtr getCollisionChecker();

    std::string toString() const;
    void print() const;

  private:
    friend class Robot;
    EndEffector(Robot& robot, simox::model::EndEffectorSpec spec);
    void setSpec(simox::model::EndEffectorSpec spec);
    RobotNodePtr nodeAt(simox::model::NodeIndex index) const;
    EndEffectorPtr self() const;
    /// Closes (or opens) through simox::grasping::moveActors with a hand world of `obstacles`.
    std::vector<ContactInfo> moveActors(const std::vector<SceneObjectPtr>& obstacles,
                                        float stepSize, bool close);

    Robot* robot_;
    simox::model::EndEffectorSpec spec_;
    std::vector<std::unique_ptr<EndEffectorActor>> actors_;
    CollisionCheckerPtr checker_;
};

} // namespace VirtualRobot
