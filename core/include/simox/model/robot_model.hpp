#pragma once

#include <simox/core/export.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <simox/model/node.hpp>
#include <simox/model/node_set_spec.hpp>
#include <simox/model/sensor.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace simox::model
{

class RobotModelBuilder;
class RobotModel;
struct NodeSetSpec;
/// A copy of `model` with one more node set (used by scenes that add node sets to a robot).
SIMOX_CORE_EXPORT std::shared_ptr<const RobotModel> withNodeSet(const RobotModel& model, NodeSetSpec set);

/// The constant description of a robot: tree, joints, limits, geometry, node sets, end effectors.
///
/// Immutable once built, so any number of RobotData (and threads) share one model without locks.
/// Nodes are stored in depth-first preorder from the root: a node's subtree is a contiguous range.
class SIMOX_CORE_EXPORT RobotModel
{
public:
    const std::string& type() const { return type_; }
    const std::string& name() const { return name_; }
    /// The file the model was loaded from ("" when built in code).
    const std::string& filename() const { return filename_; }

    const std::vector<Node>& nodes() const { return nodes_; }
    const Node& node(NodeIndex i) const { return nodes_[static_cast<std::size_t>(i)]; }
    std::size_t numberOfNodes() const { return nodes_.size(); }
    NodeIndex root() const { return 0; }
    /// The node of that name, else the movable node whose joint has that name (Joint::name, set
    /// by formats that name joints apart from links: URDF, MJCF); kNoIndex when there is none.
    NodeIndex findNode(std::string_view name) const;

    /// Number of joint values (RobotData::q): one per revolute or prismatic joint, more for
    /// planar, spherical and free ones (joint_configuration.hpp). Equals numberOfJoints() when
    /// every joint has one value.
    int nq() const { return nq_; }
    /// Degrees of freedom (Pinocchio's nv): Jacobian columns and velocities of all joints.
    int nv() const { return nv_; }
    /// Number of movable nodes.
    int numberOfJoints() const { return static_cast<int>(jointNodes_.size()); }
    /// The movable nodes, in q order: node jointNodes()[j]'s values start at its jointIndex.
    const std::vector<NodeIndex>& jointNodes() const { return jointNodes_; }
    /// True when some joint has more than one value (planar, spherical, free).
    bool hasMultiDofJoints() const { return nq_ != static_cast<int>(jointNodes_.size()) || nv_ != nq_; }

    const std::vector<NodeSetSpec>& nodeSets() const { return nodeSets_; }
    const NodeSetSpec* findNodeSet(std::string_view name) const;
    const std::vector<EndEffectorSpec>& endEffectors() const { return endEffectors_; }
    const EndEffectorSpec* findEndEffector(std::string_view name) const;
    const std::vector<SensorSpec>& sensors() const { return sensors_; }

    /// True when some joint propagates its value to another (<PropagateJointValue>).
    bool hasPropagations() const { return hasPropagations_; }

    /// True when `ancestor` is `node` or lies on the path from `node` to the root.
    bool isAncestorOrSelf(NodeIndex ancestor, NodeIndex node) const
    {
        return ancestor <= node && node < nodes_[static_cast<std::size_t>(ancestor)].subtreeEnd;
    }

private:
    friend class RobotModelBuilder;
    friend std::shared_ptr<const RobotModel> withNodeSet(const RobotModel& model, NodeSetSpec set);
    std::string type_;
    std::string name_;
    std::string filename_;
    std::vector<Node> nodes_;
    std::vector<NodeIndex> jointNodes_;
    int nq_ = 0;
    int nv_ = 0;
    std::unordered_map<std::string, NodeIndex> nodeByName_;
    std::vector<NodeSetSpec> nodeSets_;
    std::vector<EndEffectorSpec> endEffectors_;
    std::vector<SensorSpec> sensors_;
    bool hasPropagations_ = false;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

/// Assembles a RobotModel from nodes given in any order, then checks and freezes it.
///
/// Nodes, node sets, end effectors and sensors refer to nodes by name here; build() resolves the
/// names, orders the tree, and throws simox::Exception (naming the node and, when known, the
/// file and line it came from) for: no nodes, an unknown root, duplicate names, a child that does
/// not exist, a node with two parents, a cycle, a node not connected to the root, unknown names
/// in node sets / end effectors / propagations / sensors.
class SIMOX_CORE_EXPORT RobotModelBuilder
{
public:
    struct NodeEntry
    {
        Node node;                            ///< parent/children/indices are filled by build()
        std::vector<std::string> childNames;  ///< as listed by <Child>
        std::vector<int> childLines;          ///< line of each <Child>, for messages
    };
    struct NodeSetEntry
    {
        std::string name;
        std::vector<std::string> nodeNames;
        std::string kinematicRoot; ///< "" -> the robot's root
        std::string tcp;           ///< "" -> last node
        std::string sourceFile;
        int sourceLine = 0;
        std::vector<ConfigurationSpec> configurations; ///< node names checked by build()
    };
    struct EndEffectorEntry
    {
        std::string name, base, tcp, gcp;
        std::vector<std::string> statics;
        struct ActorNode
        {
            std::string name;
            double direction = 1.0;
            std::uint8_t considerCollisions = ConsiderAll;
        };
        struct Actor
        {
            std::string name;
            std::vector<ActorNode> nodes;
        };
        std::vector<Actor> actors;
        std::vector<ConfigurationSpec> preshapes;
        std::string sourceFile;
        int sourceLine = 0;
    };
    struct SensorEntry
    {
        SensorSpec sensor; ///< `node` is resolved from nodeName
        std::string nodeName;
    };

    RobotModelBuilder(std::string type, std::string name, std::string rootName);

    void setFilename(std::string filename) { filename_ = std::move(filename); }
    /// Where the robot definition starts, used for robot-level messages.
    void setSource(std::string file, int line);
    void addNode(NodeEntry entry) { nodes_.push_back(std::move(entry)); }
    void addNodeSet(NodeSetEntry entry) { nodeSets_.push_back(std::move(entry)); }
    void addEndEffector(EndEffectorEntry entry) { endEffectors_.push_back(std::move(entry)); }
    void addSensor(SensorEntry entry) { sensors_.push_back(std::move(entry)); }

    /// Warnings (e.g. a kinematic root that is not an ancestor) go to `warn` when set.
    std::shared_ptr<const RobotModel> build(const std::function<void(const std::string& file, int line,
                                                                     const std::string&)>& warn = {}) const;

    const std::vector<NodeEntry>& nodes() const { return nodes_; }
    std::vector<NodeEntry>& nodes() { return nodes_; }
    const std::vector<NodeSetEntry>& nodeSets() const { return nodeSets_; }
    const std::vector<EndEffectorEntry>& endEffectors() const { return endEffectors_; }
    const std::vector<SensorEntry>& sensors() const { return sensors_; }
    std::vector<SensorEntry>& sensors() { return sensors_; }
    const std::string& rootName() const { return rootName_; }
    const std::string& type() const { return type_; }

private:
    std::string type_, name_, rootName_, filename_;
    std::string sourceFile_;
    int sourceLine_ = 0;
    std::vector<NodeEntry> nodes_;
    std::vector<NodeSetEntry> nodeSets_;
    std::vector<EndEffectorEntry> endEffectors_;
    std::vector<SensorEntry> sensors_;
};

} // namespace simox::model
