#pragma once
// Joint values drawn uniformly within the limits: the samplers of the planners, the allowed-pair
// sampling of the collision world, tests and benchmarks all draw them this way.

#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace simox::model
{

/// One value per joint of `model` (RobotModel::jointNodes() order), uniform in [lo, hi]; a
/// limitless joint over one turn, [-pi, pi].
template <class Generator>
void randomConfiguration(const RobotModel& model, Generator& generator, Eigen::VectorXd& q)
{
    q.resize(model.nq());
    for (std::size_t j = 0; j < model.jointNodes().size(); ++j)
    {
        const JointLimits& limits = model.node(model.jointNodes()[j]).joint.limits;
        const double lo = limits.limitless ? -M_PI : limits.lo;
        const double hi = limits.limitless ? M_PI : limits.hi;
        q[static_cast<Eigen::Index>(j)] =
            lo < hi ? std::uniform_real_distribution<double>(lo, hi)(generator) : lo;
    }
}

} // namespace simox::model
