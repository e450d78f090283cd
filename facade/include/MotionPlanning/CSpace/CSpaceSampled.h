#pragma once
// Saba::CSpaceSampled: a CSpace with sampling sizes for tree edges and for discrete collision
// detection along paths (both 0.1 rad / mm by default, as Simox).

#include <MotionPlanning/CSpace/CSpace.h>

namespace Saba
{

class SIMOX_FACADE_EXPORT CSpaceSampled : public CSpace
{
  public:
    CSpaceSampled(VirtualRobot::RobotPtr robot, VirtualRobot::CDManagerPtr collisionManager,
                  VirtualRobot::RobotNodeSetPtr robotNodes, unsigned int maxConfigs = 50000,
                  unsigned int randomSeed = 0);

    /// The longest tree edge (Simox: used when extending a tree, e.g. RRT-EXTEND). Throws
    /// VirtualRobotException for a size that is not positive.
    void setSamplingSize(float size);
    float getSamplingSize() const { return samplingSize_; }
    /// The step of discrete collision detection along a path.
    void setSamplingSizeDCD(float size);
    float getSamplingSizeDCD() const { return samplingSizeDcd_; }

    /// Simox's isPathValid: q1 assumed valid; bisection down to the DCD step.
    bool isPathValid(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2) const;
    /// States every sampling size from q1 to q2 (both included), not checked.
    CSpacePathPtr createPath(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2);
    /// Walks from q1 towards q2 in DCD steps, keeping a state every sampling size, and stops
    /// before the first invalid one; `storeAddedLength` is the fraction reached.
    CSpacePathPtr createPathUntilInvalid(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2,
                                         float& storeAddedLength);

  protected:
    double checkResolution() const override { return samplingSizeDcd_; }

  private:
    float samplingSize_ = 0.1f;
    float samplingSizeDcd_ = 0.1f;
};

} // namespace Saba
