#include <simox/workspace/manipulability.hpp>

#include <simox/core/exception.hpp>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simox::workspace
{

std::string manipulabilityMeasureName(const ManipulabilityOptions& options)
{
    return options.extended ? "PoseQualityExtendedManipulability_JLWeightsQuadrants" : "PoseQualityManipulability";
}

void manipulabilityJacobian(const model::RobotModel& model, const model::RobotData& data,
                            const kinematics::JointGroup& group, model::NodeIndex tcp, double penalizeRotationFactor,
                            Eigen::MatrixXd& out)
{
    out.resize(6, group.size());
    kinematics::computeJacobian(model, data, group, tcp, out);
    const Eigen::Matrix3d rt = data.globalPose(tcp).linear().transpose();
    out.topRows<3>() = rt * out.topRows<3>() / 1000.0;
    out.bottomRows<3>() = penalizeRotationFactor * (rt * out.bottomRows<3>());
}

double manipulabilityIndex(const Eigen::MatrixXd& jacobian, ManipulabilityIndex index, int considerFirstSV)
{
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian);
    Eigen::VectorXd sv = svd.singularValues(); // descending
    if (considerFirstSV > 0 && considerFirstSV < sv.size())
        sv.conservativeResize(considerFirstSV);
    if (sv.size() == 0)
        return 0.0;
    if (index == ManipulabilityIndex::MultiplySV)
        return sv.prod();
    return sv[0] > 0 ? sv[sv.size() - 1] / sv[0] : 0.0;
}

double jointLimitPenalty(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, double k)
{
    double p = 1.0;
    for (Eigen::Index i = 0; i < q.size(); ++i)
    {
        const double range = hi[i] - lo[i];
        if (range <= 0)
            continue;
        p *= (q[i] - lo[i]) * (hi[i] - q[i]) / (range * range);
    }
    return 1.0 - std::exp(-k * p);
}

double jointLimitGradientWeight(double q, double lo, double hi)
{
    const double d = 4.0 * (hi - q) * (hi - q) * (q - lo) * (q - lo);
    if (d <= 0)
        return 1e10;
    return std::min(1e10, std::abs((hi - lo) * (hi - lo) * (2 * q - hi - lo) / d));
}

double extendedManipulability(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& q, const Eigen::VectorXd& lo,
                              const Eigen::VectorXd& hi, ManipulabilityIndex index)
{
    const Eigen::Index n = jacobian.cols();
    // Per joint: the factor for motion towards the lower and the upper limit.
    Eigen::VectorXd towardsLo = Eigen::VectorXd::Ones(n), towardsHi = Eigen::VectorXd::Ones(n);
    for (Eigen::Index j = 0; j < n; ++j)
    {
        if (hi[j] - lo[j] <= 0)
            continue;
        const double f = 1.0 / std::sqrt(1.0 + jointLimitGradientWeight(q[j], lo[j], hi[j]));
        if (q[j] - lo[j] < hi[j] - q[j])
            towardsLo[j] = f;
        else
            towardsHi[j] = f;
    }
    double best = std::numeric_limits<double>::infinity();
    Eigen::MatrixXd weighted(jacobian.rows(), n);
    for (int quadrant = 0; quadrant < 64; ++quadrant)
    {
        for (Eigen::Index r = 0; r < jacobian.rows(); ++r)
        {
            const double dir = (quadrant >> (r % 6)) & 1 ? 1.0 : -1.0;
            for (Eigen::Index j = 0; j < n; ++j)
            {
                // Joint j moves the TCP along +dir when it increases if J(r,j)*dir > 0: that
                // motion in this quadrant goes towards the upper limit, else towards the lower.
                const double e = jacobian(r, j);
                weighted(r, j) = e * (e * dir > 0 ? towardsHi[j] : towardsLo[j]);
            }
        }
        best = std::min(best, manipulabilityIndex(weighted, index));
    }
    return std::isfinite(best) ? best : 0.0;
}

double manipulability(const model::RobotModel& model, const model::RobotData& data,
                      const kinematics::JointGroup& group, model::NodeIndex tcp, const ManipulabilityOptions& options)
{
    Eigen::MatrixXd j;
    manipulabilityJacobian(model, data, group, tcp, options.penalizeRotationFactor, j);
    Eigen::VectorXd q;
    group.getValues(data, q);
    if (options.extended)
        return extendedManipulability(j, q, group.lo, group.hi, options.index);
    double m = manipulabilityIndex(j, options.index, options.considerFirstSV);
    if (options.penalizeJointLimits)
        m *= jointLimitPenalty(q, group.lo, group.hi, options.jointLimitsK);
    return m;
}

} // namespace simox::workspace
