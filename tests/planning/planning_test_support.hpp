#pragma once
// Small planning problems whose answers are known: a 2-D maze with one narrow passage.

#include <simox/core/exception.hpp>
#include <simox/planning/space_information.hpp>
#include <simox/planning/state_validity_checker.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace simox::test
{

/// [0, 10]^2 with a wall x in [4.5, 5.5] across the whole height except a passage of width 0.4
/// at y in [4.8, 5.2]: every path from x < 4.5 to x > 5.5 goes through the passage.
inline bool mazeFree(const planning::State& s)
{
    const bool inWall = s[0] >= 4.5 && s[0] <= 5.5;
    const bool inPassage = s[1] >= 4.8 && s[1] <= 5.2;
    return !inWall || inPassage;
}

inline std::shared_ptr<const planning::SpaceInformation> mazeSpace(double resolution = 0.05)
{
    auto space = std::make_shared<planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                        Eigen::Vector2d(10, 10));
    auto checker = std::make_shared<planning::FunctionValidityChecker>(mazeFree);
    return std::make_shared<planning::SpaceInformation>(space, checker, resolution);
}

/// Whether every state `step` apart along the path is free.
inline bool pathIsFree(const std::vector<planning::State>& path, double step = 0.001)
{
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = (path[i + 1] - path[i]).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
        for (int k = 0; k <= n; ++k)
            if (!mazeFree(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n)))
                return false;
    }
    return true;
}

} // namespace simox::test
