#include <simox/planning/joint_state_space.hpp>

#include <simox/core/exception.hpp>

#include <cmath>

namespace simox::planning
{

std::shared_ptr<const StateSpace> jointStateSpace(const model::RobotModel& model,
                                                  const std::vector<model::NodeIndex>& joints,
                                                  const std::vector<double>& weights)
{
    if (!weights.empty() && weights.size() != joints.size())
        throw Exception("jointStateSpace: expected " + std::to_string(joints.size()) +
                        " weights (one per joint), got " + std::to_string(weights.size()));
    std::vector<StateDimension> dimensions;
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        const model::NodeIndex index = joints[i];
        if (index < 0 || static_cast<std::size_t>(index) >= model.numberOfNodes())
            throw Exception("jointStateSpace: expected nodes of robot '" + model.name() +
                            "', got index " + std::to_string(index));
        const model::Node& node = model.node(index);
        if (node.jointIndex == model::kNoIndex)
            throw Exception("jointStateSpace: expected joints, got the fixed node '" + node.name +
                            "' of robot '" + model.name() + "'");
        if (model::isMultiDof(node.joint.type))
            throw Exception("jointStateSpace: node '" + node.name + "' of robot '" + model.name() + "' has a " +
                            model::toString(node.joint.type) +
                            " joint (expected revolute and prismatic joints: one dimension per joint)");
        StateDimension dimension;
        dimension.name = node.name;
        dimension.wraps =
            node.joint.type == model::JointType::Revolute && node.joint.limits.limitless;
        dimension.lower = dimension.wraps ? -M_PI : node.joint.limits.lo;
        dimension.upper = dimension.wraps ? M_PI : node.joint.limits.hi;
        dimension.weight = weights.empty() ? 1.0 : weights[i];
        dimensions.push_back(dimension);
    }
    return std::make_shared<const StateSpace>(std::move(dimensions));
}

} // namespace simox::planning
