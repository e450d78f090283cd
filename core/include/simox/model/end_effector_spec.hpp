#pragma once

#include <simox/model/configuration_spec.hpp>
#include <simox/model/types.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace simox::model
{

/// Which collisions stop an actor node while the hand closes (bit flags, <Node considerCollisions>).
enum CollisionConsideration : std::uint8_t
{
    ConsiderNone = 0,
    ConsiderActors = 1,
    ConsiderStatic = 2,
    ConsiderAll = ConsiderActors | ConsiderStatic
};

struct ActorNodeSpec
{
    NodeIndex node = kNoIndex;
    /// Signed closing speed factor (1 = close at unit speed, -1 = inverted).
    double direction = 1.0;
    std::uint8_t considerCollisions = ConsiderAll;
};

struct ActorSpec
{
    std::string name;
    std::vector<ActorNodeSpec> nodes;
};

/// An end effector definition (<Endeffector>).
struct EndEffectorSpec
{
    std::string name;
    NodeIndex base = kNoIndex;
    NodeIndex tcp = kNoIndex;
    NodeIndex gcp = kNoIndex;
    std::vector<NodeIndex> statics;
    std::vector<ActorSpec> actors;
    std::vector<ConfigurationSpec> preshapes;
};

} // namespace simox::model
