#pragma once

#include <simox/model/configuration_spec.hpp>
#include <simox/model/types.hpp>

#include <string>
#include <vector>

namespace simox::model
{

/// A named, ordered list of nodes (<RobotNodeSet>): a kinematic chain or a group of joints.
struct NodeSetSpec
{
    std::string name;
    std::vector<NodeIndex> nodes; ///< in the order of the file
    NodeIndex kinematicRoot = kNoIndex;
    NodeIndex tcp = kNoIndex;
    /// Named configurations of the set's joints (SRDF <group_state>s of its group).
    std::vector<ConfigurationSpec> configurations;
};

} // namespace simox::model
