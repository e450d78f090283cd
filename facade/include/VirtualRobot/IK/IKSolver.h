#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>

namespace VirtualRobot
{

/// Base of the manual's IK solvers; holds the CartesianSelection the solvers and Jacobians use.
class SIMOX_FACADE_EXPORT IKSolver
{
  public:
    /// Which parts of a pose count: single position axes, all positions, orientation, or all.
    enum CartesianSelection
    {
        X = 1,
        Y = 2,
        Z = 4,
        Position = 7,
        Orientation = 8,
        All = 15
    };
    virtual ~IKSolver() = default;
};

using IKSolverPtr = std::shared_ptr<IKSolver>;

} // namespace VirtualRobot
