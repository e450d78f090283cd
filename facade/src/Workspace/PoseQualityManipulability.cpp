#include <VirtualRobot/Workspace/PoseQualityExtendedManipulability.h>
#include <VirtualRobot/Workspace/PoseQualityManipulability.h>

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/kinematics/jacobian.hpp>

#include <Eigen/SVD>

namespace VirtualRobot
{

namespace ws = simox::workspace;

namespace
{
ws::ManipulabilityIndex toEngine(PoseQualityManipulability::ManipulabilityIndexType i)
{
    return i == PoseQualityManipulability::eMultiplySV ? ws::ManipulabilityIndex::MultiplySV
                                                       : ws::ManipulabilityIndex::MinMaxRatio;
}

struct SetJacobian
{
    simox::kinematics::JointGroup group;
    const Robot& robot;
    simox::model::NodeIndex tcp;
    SetJacobian(const RobotNodeSet& rns, const Robot& r)
        : group(r.model(), rns.getSpec().nodes), robot(r),
          tcp(rns.getSpec().tcp != simox::model::kNoIndex ? rns.getSpec().tcp : rns.getSpec().nodes.back())
    {
    }
};
} // namespace

PoseQualityManipulability::PoseQualityManipulability(RobotNodeSetPtr rns, ManipulabilityIndexType i)
    : rns_(std::move(rns))
{
    if (!rns_ || rns_->getSize() == 0)
        throw VirtualRobotException("PoseQualityManipulability: no (or an empty) node set");
    options_.index = toEngine(i);
}

PoseQualityManipulability::~PoseQualityManipulability() = default;

void PoseQualityManipulability::penalizeJointLimits(bool enable, float k)
{
    options_.penalizeJointLimits = enable;
    options_.jointLimitsK = k;
}

float PoseQualityManipulability::getPoseQuality()
{
    const RobotPtr robot = rns_->getRobot();
    const SetJacobian s(*rns_, *robot);
    return static_cast<float>(ws::manipulability(robot->model(), robot->data(), s.group, s.tcp, options_));
}

float PoseQualityManipulability::getPoseQuality(const Eigen::VectorXf& direction)
{
    if (direction.size() != 3 && direction.size() != 6)
        throw VirtualRobotException("PoseQualityManipulability::getPoseQuality: expected a 3- or 6-D direction, got " +
                                    std::to_string(direction.size()));
    const RobotPtr robot = rns_->getRobot();
    const SetJacobian s(*rns_, *robot);
    Eigen::MatrixXd j(6, s.group.size());
    simox::kinematics::computeJacobian(robot->model(), robot->data(), s.group, s.tcp, j);
    j.topRows<3>() /= 1000.0;
    j.bottomRows<3>() *= options_.penalizeRotationFactor;
    const Eigen::VectorXd d = direction.cast<double>();
    const Eigen::MatrixXd jd = direction.size() == 3 ? Eigen::MatrixXd(j.topRows<3>()) : j;
    return static_cast<float>((jd.transpose() * d).norm());
}

float PoseQualityManipulability::getManipulability(ManipulabilityIndexType i, int considerFirst)
{
    ws::ManipulabilityOptions o = options_;
    o.index = toEngine(i);
    o.considerFirstSV = considerFirst;
    const RobotPtr robot = rns_->getRobot();
    const SetJacobian s(*rns_, *robot);
    return static_cast<float>(ws::manipulability(robot->model(), robot->data(), s.group, s.tcp, o));
}

Eigen::VectorXf PoseQualityManipulability::getSingularValues()
{
    const RobotPtr robot = rns_->getRobot();
    const SetJacobian s(*rns_, *robot);
    Eigen::MatrixXd j;
    ws::manipulabilityJacobian(robot->model(), robot->data(), s.group, s.tcp, options_.penalizeRotationFactor, j);
    return Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues().cast<float>();
}

PoseQualityExtendedManipulability::PoseQualityExtendedManipulability(RobotNodeSetPtr rns, ManipulabilityIndexType i)
    : PoseQualityManipulability(std::move(rns), i)
{
    options_.extended = true;
}

} // namespace VirtualRobot
