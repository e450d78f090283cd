#pragma once
// Saba::CSpace: the configuration space of a RobotNodeSet with the collision setup of a CDManager
// (spec/simox-algorithms.md 2.1). Validity is answered by the engine (a collision world made from
// the CDManager's sets and a RobotData), so planning never changes the robot's own joint state.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <simox/planning/robot_state_validity_checker.hpp>
#include <simox/planning/space_information.hpp>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace Saba
{

class SIMOX_FACADE_EXPORT CSpace : public std::enable_shared_from_this<CSpace>
{
  public:
    /// The dimensions are the joints of `rns`, bounded by their limits. `maxConfigs` bounds the
    /// nodes of a planner's trees (Simox preallocated them). Throws VirtualRobotException for a
    /// null argument or a node set of another robot.
    CSpace(VirtualRobot::RobotPtr robot, VirtualRobot::CDManagerPtr collisionManager,
           VirtualRobot::RobotNodeSetPtr robotNodes, unsigned int maxConfigs = 50000,
           unsigned int randomSeed = 0);
    virtual ~CSpace();

    unsigned int getDimension() const;
    VirtualRobot::RobotPtr getRobot() const { return robot_; }
    VirtualRobot::RobotNodeSetPtr getRobotNodeSet() const { return robotNodes_; }
    VirtualRobot::CDManagerPtr getCDManager() const { return collisionManager_; }
    unsigned int getMaxConfigs() const { return maxConfigs_; }

    float getBoundaryMin(unsigned int dim) const;
    float getBoundaryMax(unsigned int dim) const;
    /// Narrows (or widens) the bounds of every dimension; a limitless joint keeps wrapping.
    void setBoundaries(const Eigen::VectorXf& min, const Eigen::VectorXf& max);
    /// Weights of the metric, one per dimension (Simox's setMetricWeights).
    void setMetricWeights(const Eigen::VectorXf& weights);
    /// A limitless joint (Simox: "borderless"), whose differences take the shorter arc.
    bool isBorderlessDimension(unsigned int dim) const;

    /// sqrt(sum w_i^2 d_i^2) (the shortest angle for borderless dimensions); without weights
    /// when `forceDisablingMetricWeights`.
    float calcDist(const Eigen::VectorXf& a, const Eigen::VectorXf& b,
                   bool forceDisablingMetricWeights = false) const;
    /// The configuration a fraction `step` of the way from q1 to q2.
    Eigen::VectorXf interpolate(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2,
                                float step) const;

    bool isInBoundary(const Eigen::VectorXf& config) const;
    bool isCollisionFree(const Eigen::VectorXf& config) const;
    /// Simox's isConfigValid(c, borders, collisions, constraints).
    bool isConfigValid(const Eigen::VectorXf& config, bool checkBorders = true,
                       bool checkCollisions = true, bool checkConstraints = true) const;
    /// Uniform within the bounds; resampled until valid when `checkValid` (gives up after a
    /// million tries with a VirtualRobotException).
    void getRandomConfig(Eigen::VectorXf& store, bool checkValid = false);
    void setRandomSeed(unsigned int seed);
    unsigned int getRandomSeed() const { return seed_; }

    void addConstraintCheck(std::shared_ptr<const simox::planning::ConfigurationConstraint> c);

    /// The engine's view, for planners: the space, the validity checker and the motion
    /// validator, built on first use from the CDManager's sets at the objects' current poses and
    /// the robot's current values of the joints outside the set. Settings changed afterwards
    /// (bounds, weights, sampling sizes) and updateCollisionWorld() rebuild it.
    simox::planning::SpaceInformationPtr spaceInformation() const;
    std::shared_ptr<const simox::planning::RobotStateValidityChecker> validityChecker() const;
    /// Takes the obstacles' and the robot's current poses into the collision world again.
    void updateCollisionWorld();

    /// A configuration of the manual's float API as the engine's state: values within float
    /// rounding (1e-5) outside a bound are put on it, since a float cannot hold a double limit.
    simox::planning::State toState(const Eigen::VectorXf& config) const;

    /// The joints of the set as model node indices (the dimension order).
    const std::vector<simox::model::NodeIndex>& jointNodes() const { return joints_; }

  protected:
    /// Edge checking step (DCD) of the engine's motion validator; CSpaceSampled sets its own.
    virtual double checkResolution() const;
    void invalidate() { information_.reset(); }

  private:
    void build() const;

    VirtualRobot::RobotPtr robot_;
    VirtualRobot::CDManagerPtr collisionManager_;
    VirtualRobot::RobotNodeSetPtr robotNodes_;
    unsigned int maxConfigs_;
    unsigned int seed_;
    std::vector<simox::model::NodeIndex> joints_;
    std::vector<simox::planning::StateDimension> dimensions_;
    std::vector<std::shared_ptr<const simox::planning::ConfigurationConstraint>> constraints_;
    simox::planning::Rng rng_;
    mutable std::shared_ptr<const simox::planning::SpaceInformation> information_;
    mutable std::shared_ptr<const simox::planning::RobotStateValidityChecker> checker_;
    mutable simox::collision::CollisionWorldPtr world_;
    mutable simox::collision::PairSet pairs_;
};

} // namespace Saba
