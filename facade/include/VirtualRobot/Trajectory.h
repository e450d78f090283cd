#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// A sequence of joint configurations of one node set (rad or mm, in node-set order).
class SIMOX_FACADE_EXPORT Trajectory
{
  public:
    Trajectory(const RobotNodeSetPtr& rns, const std::string& name = "Trajectory");

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    RobotNodeSetPtr getRobotNodeSet() const { return rns_; }
    /// The robot's name.
    std::string getRobotName() const;
    /// The number of values per point (the node set's size).
    unsigned int getDimension() const { return dimension_; }

    /// Throws VirtualRobotException ("expected N values, got M") on a size mismatch.
    void addPoint(const Eigen::VectorXf& point);
    /// Throws VirtualRobotException when i is out of range.
    const Eigen::VectorXf& getPoint(unsigned int i) const;
    unsigned int getNumberOfPoints() const { return static_cast<unsigned int>(points_.size()); }
    const std::vector<Eigen::VectorXf>& getPoints() const { return points_; }
    /// All points as columns of a dimension x points matrix.
    Eigen::MatrixXf getAllPoints() const;
    void reset() { points_.clear(); }

    /// Sum of the Euclidean distances between consecutive points (in joint space).
    float getLength() const;
    /// Sets the node set's joints to point i.
    void apply(unsigned int i) const;

    TrajectoryPtr clone() const;
    /// <Trajectory Robot RobotNodeSet name dim> with <Point><c value/></Point> (spec §9).
    std::string toXML(int tabs = 0) const;

  private:
    RobotNodeSetPtr rns_;
    std::string name_;
    unsigned int dimension_;
    std::vector<Eigen::VectorXf> points_;
};

} // namespace VirtualRobot
