#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// The grasps of one object for one end effector of one robot type.
class SIMOX_FACADE_EXPORT GraspSet
{
  public:
    GraspSet(const std::string& name, const std::string& robotType, const std::string& eef,
             const std::vector<GraspPtr>& grasps = {});

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    const std::string& getRobotType() const { return robotType_; }
    const std::string& getEndEffector() const { return eef_; }

    /// Throws VirtualRobotException for null, a duplicate name, or a grasp for another robot
    /// type or end effector.
    void addGrasp(const GraspPtr& grasp);
    /// Adds the compatible grasps of `other` whose names are not taken yet.
    void includeGrasps(const GraspSetPtr& other);
    bool hasGrasp(const GraspPtr& grasp) const;
    bool hasGrasp(const std::string& name) const;
    bool isCompatibleGrasp(const GraspPtr& grasp) const;
    bool removeGrasp(const GraspPtr& grasp);
    void removeAllGrasps() { grasps_.clear(); }

    /// Throws VirtualRobotException when i is out of range.
    GraspPtr getGrasp(unsigned int i) const;
    /// Null when no grasp has that name.
    GraspPtr getGrasp(const std::string& name) const;
    const std::vector<GraspPtr>& getGrasps() const { return grasps_; }
    unsigned int getSize() const { return static_cast<unsigned int>(grasps_.size()); }

    /// A deep copy (grasps cloned).
    GraspSetPtr clone() const;
    std::string toXML(int tabs = 0) const;
    void print() const;

  private:
    std::string name_;
    std::string robotType_;
    std::string eef_;
    std::vector<GraspPtr> grasps_;
};

} // namespace VirtualRobot
