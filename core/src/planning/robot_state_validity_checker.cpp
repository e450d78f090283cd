#include <simox/core/exception.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>

#include <atomic>

namespace simox::planning
{

namespace
{

std::atomic<std::uint64_t> nextCheckerId{1};

/// One per thread: the last checker's reference with its state applied, and query buffers.
struct ThreadState
{
    std::uint64_t owner = 0;
    model::RobotData data;
    collision::WorldScratch scratch;
};

ThreadState& threadState()
{
    thread_local ThreadState state;
    return state;
}

} // namespace

RobotStateValidityChecker::RobotStateValidityChecker(collision::CollisionWorldPtr world,
                                                     std::vector<model::NodeIndex> joints,
                                                     model::RobotData reference,
                                                     collision::PairSet pairs)
    : world_(std::move(world)), joints_(std::move(joints)), reference_(std::move(reference)),
      pairs_(std::move(pairs)), id_(nextCheckerId++)
{
    if (!world_ || !world_->robot())
        throw Exception("RobotStateValidityChecker: expected a collision world with a robot");
    const model::RobotModel& robot = *world_->robot();
    if (reference_.globalPoses.size() != robot.numberOfNodes() || reference_.q.size() != robot.nq())
        throw Exception("RobotStateValidityChecker: expected a RobotData of robot '" +
                        robot.name() + "' (" + std::to_string(robot.nq()) +
                        " joint values), got one with " + std::to_string(reference_.q.size()));
    for (model::NodeIndex node : joints_)
        if (node < 0 || static_cast<std::size_t>(node) >= robot.numberOfNodes() ||
            robot.node(node).jointIndex == model::kNoIndex)
            throw Exception("RobotStateValidityChecker: expected joint nodes of robot '" +
                            robot.name() + "', got node index " + std::to_string(node) +
                            (node >= 0 && static_cast<std::size_t>(node) < robot.numberOfNodes()
                                 ? " ('" + robot.node(node).name + "', which does not move)"
                                 : ""));
    allPairs_ = pairs_.empty();
    // Values are checked against the limits here, not silently clamped when they are set.
    reference_.enforceJointLimits = false;
}

void RobotStateValidityChecker::checkSize(const State& state) const
{
    if (state.size() != static_cast<Eigen::Index>(joints_.size()))
        throw Exception("RobotStateValidityChecker: expected a state of " +
                        std::to_string(joints_.size()) + " values, got " +
                        std::to_string(state.size()));
}

bool RobotStateValidityChecker::withinLimits(const State& state) const
{
    checkSize(state);
    const model::RobotModel& robot = *world_->robot();
    for (std::size_t i = 0; i < joints_.size(); ++i)
    {
        if (!model::withinJointLimits(robot.node(joints_[i]).joint,
                                      state[static_cast<Eigen::Index>(i)]))
            return false;
    }
    return true;
}

void RobotStateValidityChecker::apply(const State& state, model::RobotData& data) const
{
    model::setJointValues(*world_->robot(), data, joints_, state);
}

model::RobotData RobotStateValidityChecker::dataAt(const State& state) const
{
    checkSize(state);
    model::RobotData data = reference_;
    apply(state, data);
    return data;
}

bool RobotStateValidityChecker::isValid(const State& state) const
{
    if (!withinLimits(state))
        return false;
    ThreadState& local = threadState();
    if (local.owner != id_)
    {
        local.data = reference_;
        local.owner = id_;
    }
    apply(state, local.data);
    return !world_->inCollision(local.data, allPairs_ ? nullptr : &pairs_, local.scratch);
}

} // namespace simox::planning
