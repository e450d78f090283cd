#pragma once
// What a planner explored, planner-agnostic (OMPL's PlannerData): the vertices of its trees with
// their parents, for pictures, the viewer and tests.

#include <simox/planning/state_space.hpp>

#include <cstddef>
#include <vector>

namespace simox::planning
{

struct PlannerData
{
    struct Vertex
    {
        State state;
        /// Index of the parent vertex; -1 for a root.
        long parent = -1;
        /// Which tree: 0 grown from the start, 1 from the goal(s), more for planners with more.
        int tree = 0;
    };

    std::vector<Vertex> vertices;

    std::size_t size() const { return vertices.size(); }
    std::size_t countInTree(int tree) const
    {
        std::size_t count = 0;
        for (const Vertex& vertex : vertices)
            count += vertex.tree == tree ? 1 : 0;
        return count;
    }
};

} // namespace simox::planning
