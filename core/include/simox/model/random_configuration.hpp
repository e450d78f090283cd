#pragma once
// Joint values drawn uniformly within the limits: the samplers of the planners, the allowed-pair
// sampling of the collision world, tests and benchmarks all draw them this way.

#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace simox::model
{

/// Values for every joint of `model` (RobotData::q layout), revolute and prismatic ones uniform
/// in [lo, hi], a limitless joint over one turn, [-pi, pi]. Multi-DoF joints have no bounds on
/// their translations, which stay 0; their rotations are uniform (a planar angle in [-pi, pi],
/// a spherical or free joint's quaternion uniform over all rotations, Shoemake's method).
template <class Generator>
void randomConfiguration(const RobotModel& model, Generator& generator, Eigen::VectorXd& q)
{
    q.setZero(model.nq());
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniformQuaternion = [&](double* wxyz) {
        const double u1 = unit(generator), u2 = 2.0 * M_PI * unit(generator), u3 = 2.0 * M_PI * unit(generator);
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        wxyz[0] = b * std::cos(u3), wxyz[1] = a * std::sin(u2), wxyz[2] = a * std::cos(u2), wxyz[3] = b * std::sin(u3);
    };
    for (NodeIndex node : model.jointNodes())
    {
        const Joint& joint = model.node(node).joint;
        double* values = q.data() + model.node(node).jointIndex;
        switch (joint.type)
        {
        case JointType::Planar:
            values[2] = std::uniform_real_distribution<double>(-M_PI, M_PI)(generator);
            break;
        case JointType::Spherical:
            uniformQuaternion(values);
            break;
        case JointType::Free:
            uniformQuaternion(values + 3);
            break;
        default:
        {
            const JointLimits& limits = joint.limits;
            const double lo = limits.limitless ? -M_PI : limits.lo;
            const double hi = limits.limitless ? M_PI : limits.hi;
            values[0] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(generator) : lo;
        }
        }
    }
}

} // namespace simox::model
