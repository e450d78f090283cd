#include <simox/core/exception.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/jacobian.hpp>

#include <string>

namespace simox::ik
{

IkProblem makeIkProblem(const model::RobotModel& model, const model::RobotData& data,
                        const std::vector<model::NodeIndex>& nodes, model::NodeIndex tcp,
                        const Pose& target)
{
    if (tcp < 0 || static_cast<std::size_t>(tcp) >= model.numberOfNodes())
        throw Exception("makeIkProblem: tcp node index " + std::to_string(tcp) +
                        " out of range (the model has " + std::to_string(model.numberOfNodes()) +
                        " nodes)");
    const kinematics::JointGroup group(model, nodes);
    IkProblem problem;
    problem.dof = static_cast<std::size_t>(group.size()); // columns: a multi-DoF joint has several
    problem.lowerLimits = group.lo;
    problem.upperLimits = group.hi;
    problem.model = &model;
    problem.data = &data;
    problem.jointNodes = nodes;
    problem.tcp = tcp;
    problem.target = target;
    group.getValues(data, problem.seed);
    return problem;
}

IkProblem makeIkProblem(const model::RobotModel& model, const model::RobotData& data,
                        const model::NodeSetSpec& set, const Pose& target)
{
    if (set.tcp == model::kNoIndex)
        throw Exception("makeIkProblem: the node set '" + set.name + "' has no TCP");
    return makeIkProblem(model, data, set.nodes, set.tcp, target);
}

} // namespace simox::ik
