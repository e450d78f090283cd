#pragma once
// OMPL's geometric planners behind the planner interface (plugin "ompl"): the algorithm is a
// parameter, states are checked through the SpaceInformation's validity rule and motions through
// ITS motion validator (the same edge checks as the built-in planners), and the checks count in
// the planner's statistics. OMPL's headers stay inside the plugin.

#include <simox/planning/planner.hpp>
#include <simox/plugins/ompl/export.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace simox::planning
{

/// Parameters ([planner.ompl]):
///   algorithm        RRTConnect (default), RRT, RRTstar, InformedRRTstar, LazyRRT, PRM, PRMstar,
///                    LazyPRM, KPIECE1, BKPIECE1, LBKPIECE1, EST, SBL, BITstar
///   range            longest tree edge (0: OMPL's default, 0.2 x the space's maximum extent);
///                    RRT*, RRT, RRTConnect, LazyRRT, LazyPRM, KPIECE family, EST, SBL
///   goal_bias        chance of growing towards the goal (RRT, RRT*, LazyRRT, KPIECE1, EST)
///   rewire_factor    RRT*, InformedRRTstar, BIT*
///   max_nearest_neighbors  PRM's k; border_fraction, failed_expansion_score_factor,
///                    min_valid_path_fraction: the KPIECE family; samples_per_batch,
///                    use_k_nearest: BIT*
///   stop_on_first_solution  the anytime planners (RRT*, InformedRRTstar, PRMstar, BIT*) end at
///                    their first solution (default) instead of improving it until the
///                    termination condition
///   seed             ompl::RNG::setSeed before the run's OMPL objects are made (0: OMPL's own
///                    seeding, different on every run)
///   simplify         OMPL's PathSimplifier on the solution (default false: Simox shortcuts)
///   log_level        OMPL's console messages: none, error, warn (default), info, debug
///
/// Goals: a GoalState (every algorithm) or a GoalRegion (the algorithms that need no goal
/// samples: RRT, RRT*, LazyRRT, KPIECE1, EST). An approximate OMPL solution counts only when its
/// end satisfies the goal; otherwise the status is Timeout.
///
/// Determinism: OMPL seeds every new random generator from one process-wide generator. With a
/// seed, solve() reseeds it and makes all of the run's OMPL objects afterwards while holding a
/// process-wide lock, so a seeded run gives the same path on every run and thread count when it
/// ends by finding a solution (not by the time limit) and the algorithm is single-threaded
/// (PRM and PRMstar look for a solution in a second thread: their paths depend on timing).
/// Seeded OMPL solves on several threads therefore run one at a time.
class SIMOX_OMPL_EXPORT OmplPlanner final : public Planner
{
  public:
    OmplPlanner();
    ~OmplPlanner() override;
    std::string name() const override { return "ompl"; }

    /// The accepted values of `algorithm`.
    static std::vector<std::string> algorithms();

    struct Settings
    {
        std::string algorithm = "RRTConnect";
        double range = 0.0;
        double goalBias = 0.05;
        double rewireFactor = 1.1;
        int maxNearestNeighbors = 10;
        double borderFraction = 0.9;
        double failedExpansionScoreFactor = 0.5;
        double minValidPathFraction = 0.2;
        int samplesPerBatch = 100;
        bool useKNearest = true;
        bool stopOnFirstSolution = true;
        std::int64_t seed = 1;
        bool simplify = false;
        std::string logLevel = "warn";
    };
    const Settings& settings() const { return settings_; }

  protected:
    /// Refuses an unknown algorithm or log level (the message lists the accepted names).
    void onSetup() override;
    PlannerResult doSolve(const ProblemDefinition& problem, Termination& termination) override;
    /// OMPL's PlannerData of the last solve: the vertices with parents along the planner's edges
    /// (a tree's own parents; for a graph, parents of a breadth-first search from the start).
    /// Built on request (OMPL takes about 5 us a vertex), so solve() leaves stats.vertices 0.
    void getPlannerData(PlannerData& data) const override;

  private:
    struct LastRun;
    Settings settings_;
    std::shared_ptr<LastRun> last_;
};

} // namespace simox::planning
