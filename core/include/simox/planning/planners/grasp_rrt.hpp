#pragma once
// GraspRrt (Vahrenkamp et al. 2009; Simox's Saba::GraspRrt, spec/simox-algorithms.md 2.5):
// integrated grasp and motion planning. One tree from the start grows towards random states;
// with probability grasp_probability a tree node near the object is taken and a grasp hypothesis
// is tried from it: the hand approaches the object in Cartesian steps, closes, and the grasp is
// rated. The planner knows nothing of robots: the approach and the rating come from a
// GraspHypothesisEvaluator (simox/planning/robot_grasp_evaluator.hpp is the robot's).

#include <simox/planning/planner.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace simox::planning
{

namespace rrt
{
class Tree;
}

/// What one step of an approach did.
enum class ApproachStep
{
    Moved,   ///< `next` is one step closer to the object
    Reached, ///< `next` is at the approach's target
    Trapped, ///< no useful step (a joint limit, the distance growing): the approach is given up
};

/// One approach towards the object, from one tree node; used by one thread.
class GraspApproach
{
  public:
    virtual ~GraspApproach() = default;
    /// One Cartesian step from `current`; sets `next` for Moved and Reached. The planner checks
    /// the motion current -> next and scores `current` when it is invalid (a collision).
    virtual ApproachStep step(const State& current, State& next) = 0;
};

/// The rating of the grasp at one state.
struct GraspScore
{
    /// The quality measure's value; 0 when there are too few contacts or no force closure.
    double score = 0.0;
    bool forceClosure = false;
    /// The evaluator's own record of this grasp (contacts, object pose), for its look-up.
    std::size_t record = 0;
};

/// The robot side of GraspRrt: distances to the object, approaches and ratings. Used by one
/// planner (one thread) at a time, so it may keep records.
class GraspHypothesisEvaluator
{
  public:
    virtual ~GraspHypothesisEvaluator() = default;
    /// Forgets the records of an earlier solve.
    virtual void reset() {}
    /// Distance from the grasp centre at `state` to the object (mm, or the evaluator's unit).
    virtual double distanceToObject(const State& state) const = 0;
    /// Starts an approach from `from`; null when none can start.
    virtual std::unique_ptr<GraspApproach> beginApproach(const State& from) const = 0;
    /// Closes the hand at `state`, rates the grasp and opens the hand again.
    virtual GraspScore score(const State& state) = 0;
};

/// A graspable pose found by GraspRrt (a score > 0).
struct FoundGrasp
{
    State state;
    double score = 0.0;
    bool forceClosure = false;
    /// distanceToObject(state).
    double distance = 0.0;
    /// The tree node at `state`.
    long node = -1;
    /// The evaluator's record (GraspScore::record).
    std::size_t record = 0;
};

/// GraspRrt's goal: a state at which a grasp scored at least `minScore` with force closure.
/// Holds the evaluator and collects the graspable poses of the last solve.
class SIMOX_CORE_EXPORT GraspGoal final : public Goal
{
  public:
    /// Throws simox::Exception for a null evaluator or a minimum score that is not finite.
    explicit GraspGoal(std::shared_ptr<GraspHypothesisEvaluator> evaluator, double minScore = 0.01);

    GraspHypothesisEvaluator& evaluator() const { return *evaluator_; }
    double minScore() const { return minScore_; }
    bool accepts(const FoundGrasp& grasp) const
    {
        return grasp.forceClosure && grasp.score >= minScore_;
    }

    /// Every graspable pose of the last solve, in the order found.
    const std::vector<FoundGrasp>& grasps() const { return grasps_; }
    void reset();
    void add(FoundGrasp grasp) { grasps_.push_back(std::move(grasp)); }

    double distanceTo(const State& state) const override;
    /// A found grasp that accepts() sits at `state`.
    bool isSatisfied(const State& state) const override;

  private:
    std::shared_ptr<GraspHypothesisEvaluator> evaluator_;
    double minScore_;
    std::vector<FoundGrasp> grasps_;
};

/// Goals: a GraspGoal only (anything else is an InvalidRequest). Not registered as a built-in
/// planner: a GraspGoal needs the robot's evaluator, which no config can name.
/// Parameters: grasp_probability (0.1), candidate_radius (600 mm: nodes whose grasp centre is
/// nearer the object are tried, each once, in random order), max_approach_steps (300), mode
/// (how the tree grows towards random states: connect-complete by default, as Simox),
/// step_size (1.0), seed, max_iterations (0: only the termination condition).
class SIMOX_CORE_EXPORT GraspRrt final : public Planner
{
  public:
    GraspRrt();
    ~GraspRrt() override;
    std::string name() const override { return "grasp-rrt"; }

    /// Grasp hypotheses tried in the last solve.
    std::size_t hypotheses() const { return hypotheses_; }

  protected:
    PlannerResult doSolve(const ProblemDefinition& problem, Termination& termination) override;
    void getPlannerData(PlannerData& data) const override;

  private:
    double graspProbability_ = 0.1;
    double candidateRadius_ = 600.0;
    std::uint64_t maxApproachSteps_ = 300;
    std::string mode_ = "connect-complete";
    double stepSize_ = 1.0;
    std::uint64_t seed_ = 0;
    std::uint64_t maxIterations_ = 0;
    std::unique_ptr<rrt::Tree> tree_;
    std::size_t hypotheses_ = 0;
};

} // namespace simox::planning
