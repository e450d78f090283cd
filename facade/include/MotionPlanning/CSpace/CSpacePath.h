#pragma once
// Saba::CSpacePath: a sequence of configurations of a CSpace, joined by straight motions.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <simox/planning/path.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace Saba
{

class SIMOX_FACADE_EXPORT CSpacePath
{
  public:
    CSpacePath(CSpacePtr cspace, const std::string& name = "CSpacePath");

    /// Throws VirtualRobotException for a configuration of the wrong size.
    void addPoint(const Eigen::VectorXf& config);
    unsigned int getNrOfPoints() const { return static_cast<unsigned int>(points_.size()); }
    /// Throws VirtualRobotException for an index out of range.
    const Eigen::VectorXf& getPoint(unsigned int index) const;
    const std::vector<Eigen::VectorXf>& getPoints() const { return points_; }
    void reset()
    {
        points_.clear();
        states_.clear();
    }
    void reverse();
    CSpacePathPtr clone() const;
    CSpacePtr getCSpace() const { return cspace_; }
    const std::string& getName() const { return name_; }

    /// The length in the space's metric, with its weights when `useWeights` (Simox inverted
    /// this flag; here it means what it says).
    float getLength(bool useWeights = true) const;
    /// The configuration a fraction t in [0, 1] of the length along the path.
    Eigen::VectorXf interpolate(float t) const;

    /// The engine's path (double precision, exact for a path a planner made) and back.
    simox::planning::Path toEnginePath() const;
    static CSpacePathPtr fromEnginePath(CSpacePtr cspace, const simox::planning::Path& path,
                                        const std::string& name = "CSpacePath");
    /// The path as a trajectory of the CSpace's node set (for scene XML and playback).
    VirtualRobot::TrajectoryPtr createTrajectory(const std::string& name = "Trajectory") const;

  private:
    CSpacePtr cspace_;
    std::string name_;
    std::vector<Eigen::VectorXf> points_;
    /// The same states in double: the master copy, so that planning results survive the float
    /// API unrounded (a state next to an obstacle or on a limit stays valid).
    simox::planning::Path states_;
};

} // namespace Saba
