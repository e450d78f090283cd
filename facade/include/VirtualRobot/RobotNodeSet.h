#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <initializer_list>
#include <VirtualRobot/export.h>
#include <simox/model/node_set_spec.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// An ordered set of a robot's nodes (<RobotNodeSet>): a kinematic chain with a kinematic root
/// and a TCP, or just a group of joints. Sets defined in the model are owned by the robot; a set
/// made with createRobotNodeSet(..., registerToRobot = false) holds its robot itself.
class SIMOX_FACADE_EXPORT RobotNodeSet
{
  public:
    /// A new set of the named nodes. kinematicRoot "" -> the robot's root, tcp "" -> last node.
    /// When `registerToRobot`, the set is added to the robot's model (copy on write) and the
    /// robot's own set object is returned. Throws for unknown node names or a duplicate set.
    static RobotNodeSetPtr createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                              const std::vector<std::string>& nodeNames,
                                              const std::string& kinematicRootName = "",
                                              const std::string& tcpName = "",
                                              bool registerToRobot = false);
    /// For `{"a", "b"}` (which would otherwise also match the node-pointer overload).
    static RobotNodeSetPtr createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                              std::initializer_list<const char*> nodeNames,
                                              const std::string& kinematicRootName = "",
                                              const std::string& tcpName = "",
                                              bool registerToRobot = false);
    static RobotNodeSetPtr createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                              const std::vector<RobotNodePtr>& nodes,
                                              const RobotNodePtr& kinematicRoot = {},
                                              const RobotNodePtr& tcp = {},
                                              bool registerToRobot = false);
    ~RobotNodeSet();
    RobotNodeSet(const RobotNodeSet&) = delete;
    RobotNodeSet& operator=(const RobotNodeSet&) = delete;

    const std::string& getName() const { return spec_.name; }
    RobotPtr getRobot() const;
    /// The engine's description (node indices, kinematic root, tcp).
    const simox::model::NodeSetSpec& getSpec() const { return spec_; }

    unsigned int getSize() const { return static_cast<unsigned int>(spec_.nodes.size()); }
    /// Throws VirtualRobotException when i is out of range.
    RobotNodePtr getNode(int i) const;
    RobotNodePtr operator[](int i) const { return getNode(i); }
    std::vector<RobotNodePtr> getAllRobotNodes() const;
    bool hasRobotNode(const RobotNodePtr& node) const;
    bool hasRobotNode(const std::string& nodeName) const;

    RobotNodePtr getTCP() const;
    RobotNodePtr getTcp() const { return getTCP(); }
    RobotNodePtr getKinematicRoot() const;
    /// True when every node lies below the previous one.
    bool isKinematicChain() const;

    std::vector<float> getJointValues() const;
    void getJointValues(std::vector<float>& fillVector) const;
    void getJointValues(Eigen::VectorXf& fillVector) const;
    Eigen::VectorXf getJointValuesEigen() const;
    /// Writes this set's joint values into `config`.
    void getJointValues(const RobotConfigPtr& config) const;
    /// One value per node, in set order; updates the poses once. Throws VirtualRobotException
    /// ("expected N values, got M") on a size mismatch.
    void setJointValues(const std::vector<float>& values);
    void setJointValues(const Eigen::VectorXf& values);
    /// Sets the nodes of this set that `config` mentions.
    void setJointValues(const RobotConfigPtr& config);

    void getJointLimits(Eigen::VectorXf& lo, Eigen::VectorXf& hi) const;
    bool checkJointLimits(const std::vector<float>& values) const;
    bool checkJointLimits(const Eigen::VectorXf& values) const;

    float getMass() const;
    /// Mass-weighted CoM of the set's nodes (global); the kinematic root's position without mass.
    Eigen::Vector3f getCoM() const;
    std::vector<CollisionModelPtr> getCollisionModels() const;

    std::string toString() const;
    void print() const;

  private:
    friend class Robot;
    RobotNodeSet(Robot& robot, simox::model::NodeSetSpec spec, RobotPtr keepAlive);
    RobotNodePtr nodeAt(simox::model::NodeIndex index) const;

    Robot* robot_;
    RobotPtr keepAlive_; ///< only for sets the robot does not own
    simox::model::NodeSetSpec spec_;
};

} // namespace VirtualRobot
