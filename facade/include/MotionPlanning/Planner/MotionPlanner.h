#pragma once
// Saba::MotionPlanner: the manual's planner calls (setStart, setGoal, plan, getSolution) over one
// of the engine's planners (simox::planning::Planner), which is where the algorithm lives.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <simox/planning/planner.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace Saba
{

class SIMOX_FACADE_EXPORT MotionPlanner
{
  public:
    virtual ~MotionPlanner();

    /// False (and the start unset) for a configuration out of bounds, in collision or of the
    /// wrong size, as Simox.
    virtual bool setStart(const Eigen::VectorXf& config);
    virtual bool setGoal(const Eigen::VectorXf& config);
    const Eigen::VectorXf& getStartConfig() const { return start_; }
    const Eigen::VectorXf& getGoalConfig() const { return goal_; }

    /// Plans from the start to the goal; false without a solution within the cycles and the
    /// timeout. The reason is in getStatus().
    virtual bool plan(bool quiet = false);
    CSpacePathPtr getSolution() const { return solution_; }
    bool isInitialized() const;

    /// Simox's defaults: 50,000 cycles, no timeout.
    void setMaxCycles(unsigned int cycles) { maxCycles_ = cycles; }
    unsigned int getMaxCycles() const { return maxCycles_; }
    /// Wall-clock milliseconds (Simox measured CPU time); 0 or less: none.
    void setPlanningTimeout(unsigned int ms) { timeoutMs_ = ms; }
    unsigned int getPlanningTimeout() const { return timeoutMs_; }

    unsigned int getNrOfCycles() const { return static_cast<unsigned int>(result_.stats.iterations); }
    float getPlanningTimeMS() const { return static_cast<float>(result_.stats.timeMs); }
    const simox::planning::PlannerStatus& getStatus() const { return result_.status; }
    const simox::planning::PlannerResult& getResult() const { return result_; }
    CSpacePtr getCSpace() const { return cspace_; }
    /// The engine planner underneath (parameters: its declared ones).
    simox::planning::Planner& enginePlanner() { return *planner_; }
    virtual void reset();

  protected:
    MotionPlanner(CSpacePtr cspace, std::shared_ptr<simox::planning::Planner> planner);
    /// The problem plan() solves; a goal state by default.
    virtual simox::planning::ProblemDefinition problem() const;
    /// Whether plan() needs a goal configuration.
    virtual bool needsGoal() const { return true; }

    CSpacePtr cspace_;
    std::shared_ptr<simox::planning::Planner> planner_;
    Eigen::VectorXf start_;
    Eigen::VectorXf goal_;
    bool hasStart_ = false;
    bool hasGoal_ = false;
    unsigned int maxCycles_ = 50000;
    unsigned int timeoutMs_ = 0;
    CSpacePathPtr solution_;
    simox::planning::PlannerResult result_;
};

} // namespace Saba
