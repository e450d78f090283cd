#include <MotionPlanning/CSpace/CSpace.h>

#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/planning/joint_state_space.hpp>

#include <cmath>

namespace Saba
{

namespace
{

} // namespace

simox::planning::State CSpace::toState(const Eigen::VectorXf& config) const
{
    simox::planning::State state = config.cast<double>();
    if (state.size() != static_cast<Eigen::Index>(dimensions_.size()))
        return state;
    for (std::size_t i = 0; i < dimensions_.size(); ++i)
    {
        const auto& d = dimensions_[i];
        double& value = state[static_cast<Eigen::Index>(i)];
        if (!d.wraps && value < d.lower && value > d.lower - 1e-5)
            value = d.lower;
        if (!d.wraps && value > d.upper && value < d.upper + 1e-5)
            value = d.upper;
    }
    return state;
}

CSpace::CSpace(VirtualRobot::RobotPtr robot, VirtualRobot::CDManagerPtr collisionManager,
               VirtualRobot::RobotNodeSetPtr robotNodes, unsigned int maxConfigs,
               unsigned int randomSeed)
    : robot_(std::move(robot)), collisionManager_(std::move(collisionManager)),
      robotNodes_(std::move(robotNodes)), maxConfigs_(maxConfigs), seed_(randomSeed),
      rng_(randomSeed)
{
    if (!robot_ || !collisionManager_ || !robotNodes_)
        throw VirtualRobot::VirtualRobotException(
            "CSpace: expected a robot, a CDManager and a robot node set, got null");
    if (robotNodes_->getRobot() != robot_)
        throw VirtualRobot::VirtualRobotException("CSpace: the node set '" +
                                                  robotNodes_->getName() +
                                                  "' belongs to another robot");
    for (const VirtualRobot::RobotNodePtr& node : robotNodes_->getAllRobotNodes())
        joints_.push_back(node->getIndex());
    try
    {
        dimensions_ = simox::planning::jointStateSpace(robot_->model(), joints_)->dimensions();
    }
    catch (const simox::Exception& e)
    {
        throw VirtualRobot::VirtualRobotException("CSpace over '" + robotNodes_->getName() +
                                                  "': " + e.message());
    }
}

CSpace::~CSpace() = default;

unsigned int CSpace::getDimension() const { return static_cast<unsigned int>(dimensions_.size()); }

float CSpace::getBoundaryMin(unsigned int dim) const
{
    THROW_VR_EXCEPTION_IF(dim >= dimensions_.size(), "CSpace: no dimension " + std::to_string(dim));
    return static_cast<float>(dimensions_[dim].lower);
}

float CSpace::getBoundaryMax(unsigned int dim) const
{
    THROW_VR_EXCEPTION_IF(dim >= dimensions_.size(), "CSpace: no dimension " + std::to_string(dim));
    return static_cast<float>(dimensions_[dim].upper);
}

bool CSpace::isBorderlessDimension(unsigned int dim) const
{
    THROW_VR_EXCEPTION_IF(dim >= dimensions_.size(), "CSpace: no dimension " + std::to_string(dim));
    return dimensions_[dim].wraps;
}

void CSpace::setBoundaries(const Eigen::VectorXf& min, const Eigen::VectorXf& max)
{
    THROW_VR_EXCEPTION_IF(min.size() != static_cast<Eigen::Index>(dimensions_.size()) ||
                              max.size() != min.size(),
                          "CSpace::setBoundaries: expected " + std::to_string(dimensions_.size()) +
                              " values each, got " + std::to_string(min.size()) + " and " +
                              std::to_string(max.size()));
    std::vector<simox::planning::StateDimension> changed = dimensions_;
    for (std::size_t i = 0; i < changed.size(); ++i)
    {
        if (changed[i].wraps)
            continue; // a limitless joint wraps over one turn whatever the bounds say
        changed[i].lower = min[static_cast<Eigen::Index>(i)];
        changed[i].upper = max[static_cast<Eigen::Index>(i)];
    }
    simox::planning::StateSpace check(changed); // throws for lower > upper
    dimensions_ = std::move(changed);
    invalidate();
}

void CSpace::setMetricWeights(const Eigen::VectorXf& weights)
{
    THROW_VR_EXCEPTION_IF(weights.size() != static_cast<Eigen::Index>(dimensions_.size()),
                          "CSpace::setMetricWeights: expected " +
                              std::to_string(dimensions_.size()) + " weights, got " +
                              std::to_string(weights.size()));
    for (std::size_t i = 0; i < dimensions_.size(); ++i)
        dimensions_[i].weight = weights[static_cast<Eigen::Index>(i)];
    invalidate();
}

void CSpace::addConstraintCheck(std::shared_ptr<const simox::planning::ConfigurationConstraint> c)
{
    THROW_VR_EXCEPTION_IF(!c, "CSpace::addConstraintCheck: expected a constraint, got null");
    constraints_.push_back(std::move(c));
    invalidate();
}

double CSpace::checkResolution() const { return simox::planning::SpaceInformation::kDefaultResolution; }

void CSpace::updateCollisionWorld() { invalidate(); }

void CSpace::build() const
{
    const VirtualRobot::CDManager::PlanningWorld planning =
        collisionManager_->planningWorld(*robot_);
    world_ = planning.world;
    pairs_ = planning.pairs;
    checker_ = std::make_shared<simox::planning::RobotStateValidityChecker>(
        world_, joints_, robot_->data(), planning.pairs);
    std::shared_ptr<const simox::planning::StateValidityChecker> forPlanning = checker_;
    if (planning.pairs.empty())
    {
        // No pair to check (an empty PairSet would mean every pair of the world): limits only.
        auto limits = checker_;
        forPlanning = std::make_shared<simox::planning::FunctionValidityChecker>(
            [limits](const simox::planning::State& s) { return limits->withinLimits(s); });
    }
    information_ = std::make_shared<simox::planning::SpaceInformation>(
        std::make_shared<simox::planning::StateSpace>(dimensions_), forPlanning, checkResolution(),
        constraints_);
}

simox::planning::SpaceInformationPtr CSpace::spaceInformation() const
{
    if (!information_)
        build();
    return information_;
}

std::shared_ptr<const simox::planning::RobotStateValidityChecker> CSpace::validityChecker() const
{
    if (!information_)
        build();
    return checker_;
}

float CSpace::calcDist(const Eigen::VectorXf& a, const Eigen::VectorXf& b,
                       bool forceDisablingMetricWeights) const
{
    const auto& space = spaceInformation()->space();
    space.checkSize(toState(a), "CSpace::calcDist");
    space.checkSize(toState(b), "CSpace::calcDist");
    return static_cast<float>(forceDisablingMetricWeights
                                  ? space.unweightedDistance(toState(a), toState(b))
                                  : space.distance(toState(a), toState(b)));
}

Eigen::VectorXf CSpace::interpolate(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2,
                                    float step) const
{
    const auto& space = spaceInformation()->space();
    space.checkSize(toState(q1), "CSpace::interpolate");
    space.checkSize(toState(q2), "CSpace::interpolate");
    return space.interpolate(toState(q1), toState(q2), step).cast<float>();
}

bool CSpace::isInBoundary(const Eigen::VectorXf& config) const
{
    return spaceInformation()->space().satisfiesBounds(toState(config));
}

bool CSpace::isCollisionFree(const Eigen::VectorXf& config) const
{
    if (config.size() != static_cast<Eigen::Index>(joints_.size()))
        return false;
    validityChecker(); // builds the world and the pairs
    if (pairs_.empty())
        return true;
    return !world_->inCollision(checker_->dataAt(toState(config)), &pairs_);
}

bool CSpace::isConfigValid(const Eigen::VectorXf& config, bool checkBorders, bool checkCollisions,
                           bool checkConstraints) const
{
    if (config.size() != static_cast<Eigen::Index>(joints_.size()))
        return false;
    const auto information = spaceInformation();
    const Eigen::VectorXd q = toState(config);
    if (checkBorders && !information->space().satisfiesBounds(q))
        return false;
    if (checkCollisions && !isCollisionFree(config))
        return false;
    if (checkConstraints)
        for (const auto& constraint : constraints_)
            if (!constraint->isSatisfied(q))
                return false;
    return true;
}

void CSpace::getRandomConfig(Eigen::VectorXf& store, bool checkValid)
{
    const auto information = spaceInformation();
    for (int attempt = 0; attempt < 1000000; ++attempt)
    {
        const Eigen::VectorXd q = information->space().sampleUniform(rng_);
        if (!checkValid || information->isValid(q))
        {
            store = q.cast<float>();
            return;
        }
    }
    throw VirtualRobot::VirtualRobotException(
        "CSpace::getRandomConfig: no valid configuration in a million samples");
}

void CSpace::setRandomSeed(unsigned int seed)
{
    seed_ = seed;
    rng_.seed(seed);
}

} // namespace Saba
