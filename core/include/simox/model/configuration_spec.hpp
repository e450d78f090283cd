#pragma once

#include <string>
#include <utility>
#include <vector>

namespace simox::model
{

/// A named joint configuration (scene <Configuration>, EEF <Preshape>, SRDF <group_state>):
/// node name -> value (rad or mm).
struct ConfigurationSpec
{
    std::string name;
    std::string tcp; ///< optional TCP node name
    std::vector<std::pair<std::string, double>> values;
};

} // namespace simox::model
