#pragma once
// Plugin kind "planner": a single-query motion planner over a SpaceInformation, robot-agnostic
// (as in OMPL). Built-in: rrt, birrt, ik-rrt; plugins add more (ompl, a third party's).

#include <simox/core/exception.hpp>
#include <simox/core/export.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/planning/planner_data.hpp>
#include <simox/planning/planner_status.hpp>
#include <simox/planning/problem_definition.hpp>
#include <simox/planning/space_information.hpp>
#include <simox/planning/termination.hpp>
#include <simox/plugin/option_value.hpp>
#include <simox/plugin/parameters.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace simox::planning
{

struct PlannerStatistics
{
    std::uint64_t iterations = 0;
    /// States checked for validity (the motion validator's checks included).
    std::size_t statesChecked = 0;
    /// Vertices in the planner's trees or graph at the end.
    std::size_t vertices = 0;
    /// Wall-clock time of solve(), the final re-check included.
    double timeMs = 0.0;
};

struct PlannerResult
{
    PlannerStatus status;
    /// From start to goal; empty without a solution. Consecutive states are joined by straight
    /// motions in the space (the shorter arc for wrapping dimensions).
    std::vector<State> path;
    PlannerStatistics stats;
};

/// Use: setup(spaceInformation, params), then solve(problem, termination) as often as needed.
/// Planners declare their parameters by name (declareParam) so that configs, GUIs and
/// `simox config` set and list them. One planner object serves one thread; many planners may
/// share one SpaceInformation.
///
/// solve() checks the request (start valid, goal valid or sampleable, a termination that can
/// end), runs the planner, and re-checks every returned path at a quarter of the motion
/// validator's resolution before calling it a solution: a path that fails is reported as an
/// Error naming the planner, never as a result.
class SIMOX_CORE_EXPORT Planner : public plugin::Parameterized<Planner>
{
  public:
    static constexpr const char* kPluginKind = "planner";

    Planner() = default;
    virtual ~Planner() = default;

    virtual std::string name() const = 0;

    /// Binds the planner to a space and applies `params`. Throws simox::Exception for a null
    /// space information, an unknown parameter or a value of the wrong type.
    void setup(SpaceInformationPtr spaceInformation, const ParamMap& params = {});
    /// The same over a space and a checker, edges checked at SpaceInformation's default
    /// resolution.
    void setup(std::shared_ptr<const StateSpace> space,
               std::shared_ptr<const StateValidityChecker> checker, const ParamMap& params = {});

    PlannerResult solve(const ProblemDefinition& problem, const TerminationCondition& termination);
    /// From `start` to the state `goal` within `timeLimitSeconds` of wall-clock time.
    PlannerResult solve(const State& start, const State& goal, double timeLimitSeconds);

    /// The trees or graph of the last solve().
    PlannerData plannerData() const
    {
        PlannerData data;
        plugin::guardedCall(kPluginKind, name(), [&] { getPlannerData(data); });
        return data;
    }

    bool isSetUp() const { return static_cast<bool>(si_); }
    const SpaceInformationPtr& spaceInformationPtr() const { return si_; }

    // setParam / setParams / param / params / declareParam: plugin::Parameterized.

  protected:
    /// Called at the end of setup(); spaceInformation() is set.
    virtual void onSetup() {}

    /// The planner itself. The start is valid; a GoalState's state is valid; a GoalSampler was
    /// reset(). Poll termination.shouldStop(iterations) once per iteration; put the reason in
    /// the status when it stops. Count checks through isValid() / checkMotion() / walkMotion()
    /// below (or add to counter() when checking otherwise).
    virtual PlannerResult doSolve(const ProblemDefinition& problem, Termination& termination) = 0;

    /// Appends the last solve's vertices; planners that keep no trees leave it empty.
    virtual void getPlannerData(PlannerData& /*data*/) const {}

    const SpaceInformation& spaceInformation() const { return *si_; }
    const StateSpace& space() const { return si_->space(); }

    bool isValid(const State& state) { return si_->isValid(state, &counter_); }
    bool checkMotion(const State& from, const State& to)
    {
        return si_->checkMotion(from, to, &counter_);
    }
    MotionProgress walkMotion(const State& from, const State& to)
    {
        return si_->walkMotion(from, to, &counter_);
    }
    CheckCounter& counter() { return counter_; }

    /// The first segment of `path` with an invalid state at the final re-check's resolution (a
    /// quarter of the motion validator's), or nothing. Planners run it on a path before they
    /// return it and, where it fails, drop the edge and search on: a motion can pass the
    /// coarser check while clipping an obstacle's corner. Segments that passed an earlier call
    /// in the same solve are not checked again.
    std::optional<std::size_t> firstFailingSegment(const std::vector<State>& path);
    /// The final re-check's step.
    double recheckResolution() const { return si_->recheckResolution(); }

  private:
    /// Whether firstFailingSegment() passed the segment `from` -> `to` in this solve.
    bool segmentVerified(const State& from, const State& to) const;
    PlannerResult checkedSolve(const ProblemDefinition& problem,
                               const TerminationCondition& termination);
    /// "" when `path` runs from `start` to the goal through valid motions at a quarter of the
    /// resolution; otherwise what failed.
    std::string verifyPath(const ProblemDefinition& problem, const std::vector<State>& path) const;

    SpaceInformationPtr si_;
    CheckCounter counter_;
    /// The segments firstFailingSegment() passed in this solve, as pairs (from, to): neither it
    /// nor the final re-check walks them again (it is the same check, made by this class).
    std::vector<State> verified_;
};

} // namespace simox::planning
