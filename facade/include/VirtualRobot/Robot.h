#pragma once

#include <Eigen/Core>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/Visualization/Visualization.h>
#include <map>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// A robot as the manual uses it: a shared, immutable simox::model::RobotModel and this robot's
/// own joint state (simox::model::RobotData).
///
/// Always created through create() and held by a RobotPtr. The robot owns its nodes, node sets,
/// end effectors and sensors; the pointers the accessors return share ownership of the robot
/// (aliasing shared_ptrs), so a RobotNodePtr keeps its robot alive and there are no cycles.
/// clone() copies only the joint state and shares the model. Not thread-safe: use one Robot
/// (or one clone) per thread, or the engine's (model, data) functions directly.
class SIMOX_FACADE_EXPORT Robot : public SceneObject
{
  public:
    /// Builds the facade objects for every node, node set, end effector and sensor of `model`,
    /// with joints at their initial values.
    static RobotPtr create(std::shared_ptr<const simox::model::RobotModel> model);
    ~Robot() override;

    /// An independent joint state (and base pose) sharing the model.
    RobotPtr clone() const;
    RobotPtr clone(const std::string& newName) const;

    // Engine access.
    const simox::model::RobotModel& model() const { return *model_; }
    std::shared_ptr<const simox::model::RobotModel> modelPtr() const { return model_; }
    const simox::model::RobotData& data() const { return data_; }
    /// After changing q or basePose directly, call applyJointValues() to update the poses.
    simox::model::RobotData& data() { return data_; }
    /// Replaces the model by one with the same nodes (e.g. from simox::model::withNodeSet), keeping
    /// joint values, node objects and existing node set / end effector objects.
    void setModel(std::shared_ptr<const simox::model::RobotModel> model);
    /// Recomputes all poses from the current joint values and base pose.
    void applyJointValues();

    const std::string& getType() const { return model_->type(); }
    /// The file the model came from ("" when built in code).
    const std::string& getFilename() const { return model_->filename(); }

    RobotNodePtr getRootNode() const;
    /// Null when there is no node of that name.
    RobotNodePtr getRobotNode(const std::string& name) const;
    /// The node at an engine index (preorder); null when out of range.
    RobotNodePtr getRobotNodeAt(simox::model::NodeIndex index) const;
    bool hasRobotNode(const std::string& name) const;
    bool hasRobotNode(const RobotNodePtr& node) const;
    /// All nodes in depth-first preorder from the root.
    std::vector<RobotNodePtr> getRobotNodes() const;
    std::size_t getNumberOfRobotNodes() const { return nodes_.size(); }

    /// Null when there is no node set of that name.
    RobotNodeSetPtr getRobotNodeSet(const std::string& name) const;
    bool hasRobotNodeSet(const std::string& name) const;
    std::vector<RobotNodeSetPtr> getRobotNodeSets() const;

    /// Null when there is no end effector of that name.
    EndEffectorPtr getEndEffector(const std::string& name) const;
    bool hasEndEffector(const std::string& name) const;
    std::vector<EndEffectorPtr> getEndEffectors() const;

    /// The nodes of the named node set as a SceneObjectSet (null when the set does not exist).
    SceneObjectSetPtr getSceneObjectSet(const std::string& robotNodeSetName) const;

    std::vector<SensorPtr> getSensors() const;
    SensorPtr getSensor(const std::string& name) const;
    bool hasSensor(const std::string& name) const;

    /// A configuration holding every joint's current value.
    RobotConfigPtr getConfig() const;
    /// Applies the configuration's values (names unknown to this robot are skipped).
    bool setConfig(const RobotConfigPtr& config);
    void setJointValue(const RobotNodePtr& node, float value);
    void setJointValue(const std::string& nodeName, float value);
    /// Sets all given joints, updating the poses once. Throws for an unknown node name.
    void setJointValues(const std::map<std::string, float>& values);
    void setJointValues(const std::map<RobotNodePtr, float>& values);
    void setJointValues(const RobotConfigPtr& config);
    /// Clamp (or wrap) joint values to their limits when set (default true).
    void setEnforceJointLimits(bool enforce) { data_.enforceJointLimits = enforce; }
    bool getEnforceJointLimits() const { return data_.enforceJointLimits; }

    /// The base pose (the root node's parent frame).
    Eigen::Matrix4f getGlobalPose() const override;
    void setGlobalPose(const Eigen::Matrix4f& pose) override;
    /// Moves the base so that `node` lands at `globalPoseNode` (joint values unchanged).
    void setGlobalPoseForRobotNode(const RobotNodePtr& node, const Eigen::Matrix4f& globalPoseNode);

    /// Sum of the node masses (kg).
    float getMass() const override;
    /// Mass-weighted CoM of the nodes with mass, global; the root position when no node has mass.
    Eigen::Vector3f getCoMGlobal() const override;
    /// getCoMGlobal() in the base frame.
    Eigen::Vector3f getCoMLocal() const override;

    /// The collision models of all nodes that have one, in node order.
    std::vector<CollisionModelPtr> getCollisionModels() const;
    /// The visualization nodes of all nodes for the type (Full: visual meshes; Collision and
    /// CollisionData: collision meshes), in node order.
    std::vector<VisualizationNodePtr> getVisualizationNodes(VisualizationType type = Full) const;
    /// The robot's visualization for a viewer type T (see Visualization).
    template <typename T = Visualization>
    std::shared_ptr<T> getVisualization(VisualizationType type = Full) const
    {
        return T::create(getVisualizationNodes(type));
    }

    std::string toString() const override;

  private:
    explicit Robot(std::shared_ptr<const simox::model::RobotModel> model);
    RobotPtr self() const;
    void buildNodeSetsAndEndEffectors();

    std::shared_ptr<const simox::model::RobotModel> model_;
    simox::model::RobotData data_;
    // Declared after data_: nodes are destroyed first and can still read their poses.
    std::vector<std::unique_ptr<RobotNode>> nodes_;
    std::vector<std::unique_ptr<RobotNodeSet>> nodeSets_;
    std::vector<std::unique_ptr<EndEffector>> endEffectors_;
    std::vector<std::unique_ptr<Sensor>> sensors_;
};

} // namespace VirtualRobot
