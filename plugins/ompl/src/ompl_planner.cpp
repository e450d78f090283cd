#include <simox/plugins/ompl/ompl_planner.hpp>

#include <simox/planning/path.hpp>

#include <ompl/base/Goal.h>
#include <ompl/base/GoalTypes.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <utility>

namespace simox::planning
{

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;

using OmplState = ob::RealVectorStateSpace::StateType;
// Inside classes derived from OMPL's, its own StateSpace, State and Goal hide simox's names.
using SimoxSpace = simox::planning::StateSpace;
using SimoxState = simox::planning::State;
using SimoxGoal = simox::planning::Goal;

/// Guards OMPL's process-wide random seed generator: a seeded solve reseeds it and makes its
/// objects (each takes its generator's seed from it) while holding this lock.
std::mutex& seedMutex()
{
    static std::mutex mutex;
    return mutex;
}

void toSimox(const ob::State* in, State& out)
{
    const double* values = in->as<OmplState>()->values;
    for (Eigen::Index i = 0; i < out.size(); ++i)
        out[i] = values[i];
}

void toOmpl(const State& in, ob::State* out)
{
    double* values = out->as<OmplState>()->values;
    for (Eigen::Index i = 0; i < in.size(); ++i)
        values[i] = in[i];
}

/// Per-thread scratch states for the adapters (OMPL calls them with its own states; the simox
/// side takes Eigen vectors), so that a check allocates nothing.
struct Scratch
{
    State a, b, c;
    void size(int n)
    {
        if (a.size() != n)
        {
            a.resize(n);
            b.resize(n);
            c.resize(n);
        }
    }
};
Scratch& scratch(int n)
{
    thread_local Scratch s;
    s.size(n);
    return s;
}

/// Projection onto the coordinates themselves, for spaces of at most 2 dimensions (KPIECE's
/// grid). OMPL 1.5's RealVectorIdentityProjectionEvaluator assigns a vector of the wrong size
/// (an Eigen assertion in Debian's build, which keeps asserts; ompl/ompl#915).
class IdentityProjection final : public ob::ProjectionEvaluator
{
  public:
    explicit IdentityProjection(const ob::RealVectorStateSpace* space)
        : ob::ProjectionEvaluator(space), space_(space)
    {
    }
    unsigned int getDimension() const override { return space_->getDimension(); }
    void defaultCellSizes() override
    {
        bounds_ = space_->getBounds();
        cellSizes_.resize(getDimension());
        for (unsigned int i = 0; i < getDimension(); ++i)
            cellSizes_[i] = (bounds_.high[i] - bounds_.low[i]) / 20.0;
    }
    void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override
    {
        const double* values = state->as<OmplState>()->values;
        for (unsigned int i = 0; i < getDimension(); ++i)
            projection[i] = values[i];
    }

  private:
    const ob::RealVectorStateSpace* space_;
};

/// The simox space as an OMPL real vector space: the same bounds; distance, interpolation and
/// bounds through the simox space (its weights, its wrapping dimensions), so OMPL's nearest
/// neighbours and steering see the metric the built-in planners see.
class SimoxStateSpace final : public ob::RealVectorStateSpace
{
  public:
    explicit SimoxStateSpace(std::shared_ptr<const SimoxSpace> space)
        : ob::RealVectorStateSpace(static_cast<unsigned int>(space->dimension())),
          space_(std::move(space)), n_(space_->dimension())
    {
        setName("simox");
        ob::RealVectorBounds bounds(static_cast<unsigned int>(n_));
        for (int i = 0; i < n_; ++i)
        {
            bounds.setLow(static_cast<unsigned int>(i), space_->lower()[i]);
            bounds.setHigh(static_cast<unsigned int>(i), space_->upper()[i]);
        }
        setBounds(bounds);
        for (int i = 0; i < n_; ++i)
            squaredWeights_.push_back(space_->weights()[i] * space_->weights()[i]);
    }

    void registerProjections() override
    {
        if (n_ <= 2)
            registerDefaultProjection(std::make_shared<IdentityProjection>(this));
        else
            ob::RealVectorStateSpace::registerProjections();
    }

    double getMaximumExtent() const override
    {
        // A wrapping dimension's farthest two states are half a turn apart.
        double sum = 0.0;
        for (int i = 0; i < n_; ++i)
        {
            const StateDimension& d = space_->dimensions()[static_cast<std::size_t>(i)];
            const double extent = (d.upper - d.lower) * (d.wraps ? 0.5 : 1.0) * d.weight;
            sum += extent * extent;
        }
        return std::sqrt(sum);
    }

    double distance(const ob::State* a, const ob::State* b) const override
    {
        if (!space_->anyWraps())
        {
            // StateSpace::distance's arithmetic on OMPL's values directly: OMPL's nearest
            // neighbours call this most of all (no copies, no thread-local lookup).
            const double* x = a->as<OmplState>()->values;
            const double* y = b->as<OmplState>()->values;
            double sum = 0.0;
            for (int i = 0; i < n_; ++i)
            {
                const double d = y[i] - x[i];
                sum += squaredWeights_[static_cast<std::size_t>(i)] * d * d;
            }
            return std::sqrt(sum);
        }
        Scratch& s = scratch(n_);
        toSimox(a, s.a);
        toSimox(b, s.b);
        return space_->distance(s.a, s.b);
    }

    void interpolate(const ob::State* from, const ob::State* to, double t,
                     ob::State* state) const override
    {
        if (!space_->anyWraps())
        {
            // StateSpace::interpolate's arithmetic for dimensions that do not wrap.
            const double* x = from->as<OmplState>()->values;
            const double* y = to->as<OmplState>()->values;
            double* out = state->as<OmplState>()->values;
            for (int i = 0; i < n_; ++i)
                out[i] = x[i] + t * (y[i] - x[i]);
            return;
        }
        Scratch& s = scratch(n_);
        toSimox(from, s.a);
        toSimox(to, s.b);
        space_->interpolate(s.a, s.b, t, s.c);
        toOmpl(s.c, state);
    }

    bool satisfiesBounds(const ob::State* state) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        return space_->satisfiesBounds(s.a);
    }

    void enforceBounds(ob::State* state) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        toOmpl(space_->enforceBounds(s.a), state);
    }

  private:
    std::shared_ptr<const SimoxSpace> space_;
    int n_;
    std::vector<double> squaredWeights_;
};

/// What the adapters count: OMPL may call them from a second thread (PRM), so atomically; added
/// to the planner's counter at the end of the solve.
struct Counts
{
    std::atomic<std::size_t> states{0};
};

/// States through SpaceInformation::isValid (bounds, the checker, the constraints).
class ValidityAdapter final : public ob::StateValidityChecker
{
  public:
    ValidityAdapter(const ob::SpaceInformationPtr& osi, SpaceInformationPtr si,
                    std::shared_ptr<Counts> counts)
        : ob::StateValidityChecker(osi), si_(std::move(si)), counts_(std::move(counts))
    {
    }
    bool isValid(const ob::State* state) const override
    {
        Scratch& s = scratch(si_->space().dimension());
        toSimox(state, s.a);
        CheckCounter counter;
        const bool valid = si_->isValid(s.a, &counter);
        counts_->states += counter.states;
        return valid;
    }

  private:
    SpaceInformationPtr si_;
    std::shared_ptr<Counts> counts_;
};

/// Motions through the SpaceInformation's motion validator: the same edge checks as the
/// built-in planners. Edges that failed the final re-check earlier in this solve are refused.
class MotionAdapter final : public ob::MotionValidator
{
  public:
    MotionAdapter(const ob::SpaceInformationPtr& osi, SpaceInformationPtr si,
                    std::shared_ptr<Counts> counts)
        : ob::MotionValidator(osi), si_(std::move(si)), counts_(std::move(counts))
    {
    }

    bool checkMotion(const ob::State* s1, const ob::State* s2) const override
    {
        Scratch& s = scratch(si_->space().dimension());
        toSimox(s1, s.a);
        toSimox(s2, s.b);
        if (refused(s.a, s.b))
            return count(false);
        CheckCounter counter;
        const bool valid = si_->checkMotion(s.a, s.b, &counter) && passesRecheck(s.a, s.b, counter);
        counts_->states += counter.states;
        return count(valid);
    }

    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& lastValid) const override
    {
        Scratch& s = scratch(si_->space().dimension());
        toSimox(s1, s.a);
        toSimox(s2, s.b);
        if (refused(s.a, s.b))
        {
            if (lastValid.first)
                toOmpl(s.a, lastValid.first);
            lastValid.second = 0.0;
            return count(false);
        }
        CheckCounter counter;
        MotionProgress progress = si_->walkMotion(s.a, s.b, &counter);
        if (progress.reachedEnd && !passesRecheck(s.a, s.b, counter))
        {
            // Strict: the walk reached the end but a re-check state fails; nothing of the
            // motion is kept.
            progress.reachedEnd = false;
            progress.lastValid = s.a;
            progress.fraction = 0.0;
        }
        counts_->states += counter.states;
        if (!progress.reachedEnd)
        {
            if (lastValid.first)
                toOmpl(progress.lastValid, lastValid.first);
            lastValid.second = progress.fraction;
        }
        return count(progress.reachedEnd);
    }

    /// Only between solve attempts (no planner thread runs then).
    void refuse(const SimoxState& from, const SimoxState& to) { refused_.emplace_back(from, to); }

    /// Strict: a motion is valid only if it also passes the final re-check's states (a quarter
    /// of the resolution), for OMPL's PathSimplifier, so that each shortcut it takes passes the
    /// re-check its path must pass (else one grazing shortcut would discard the whole
    /// simplification). Only between solve attempts.
    void setStrict(bool strict) { strict_ = strict; }

  private:
    bool passesRecheck(const SimoxState& from, const SimoxState& to, CheckCounter& counter) const
    {
        return !strict_ ||
               !firstInvalidSegment(*si_, {from, to}, si_->recheckResolution(), &counter);
    }
    bool count(bool valid) const
    {
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }
    bool refused(const SimoxState& a, const SimoxState& b) const
    {
        for (const auto& [from, to] : refused_)
            if ((from == a && to == b) || (from == b && to == a))
                return true;
        return false;
    }

    SpaceInformationPtr si_;
    std::shared_ptr<Counts> counts_;
    std::vector<std::pair<SimoxState, SimoxState>> refused_;
    bool strict_ = false;
};

/// A simox goal's own test and distance, for OMPL.
class GoalStateAdapter final : public ob::GoalState
{
  public:
    GoalStateAdapter(const ob::SpaceInformationPtr& osi, const SimoxGoal& goal, int n)
        : ob::GoalState(osi), goal_(goal), n_(n)
    {
        setThreshold(1e-9);
    }
    bool isSatisfied(const ob::State* state) const override { return isSatisfied(state, nullptr); }
    bool isSatisfied(const ob::State* state, double* distance) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        if (distance)
            *distance = goal_.distanceTo(s.a);
        return goal_.isSatisfied(s.a);
    }
    double distanceGoal(const ob::State* state) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        return goal_.distanceTo(s.a);
    }

  private:
    const SimoxGoal& goal_;
    int n_;
};

class GoalRegionAdapter final : public ob::GoalRegion
{
  public:
    GoalRegionAdapter(const ob::SpaceInformationPtr& osi, const SimoxGoal& goal, int n)
        : ob::GoalRegion(osi), goal_(goal), n_(n)
    {
        setThreshold(0.0);
    }
    bool isSatisfied(const ob::State* state) const override { return isSatisfied(state, nullptr); }
    bool isSatisfied(const ob::State* state, double* distance) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        if (distance)
            *distance = goal_.distanceTo(s.a);
        return goal_.isSatisfied(s.a);
    }
    double distanceGoal(const ob::State* state) const override
    {
        Scratch& s = scratch(n_);
        toSimox(state, s.a);
        return goal_.distanceTo(s.a);
    }

  private:
    const SimoxGoal& goal_;
    int n_;
};

using Settings = OmplPlanner::Settings;

struct Algorithm
{
    const char* name;
    /// Takes a GoalRegion (needs no goal samples).
    bool takesRegion;
    /// An anytime planner, stopped at its first solution by a cost threshold of infinity.
    bool optimizing;
    std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, const Settings&)> make;
};

template <class P> void setRange(P& planner, const Settings& s)
{
    if (s.range > 0.0)
        planner.setRange(s.range);
}

const std::vector<Algorithm>& algorithmTable()
{
    static const std::vector<Algorithm> table = {
        {"RRTConnect", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::RRTConnect>(si);
             setRange(*p, s);
             return ob::PlannerPtr(p);
         }},
        {"RRT", true, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::RRT>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             return ob::PlannerPtr(p);
         }},
        {"RRTstar", true, true,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::RRTstar>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             p->setRewireFactor(s.rewireFactor);
             return ob::PlannerPtr(p);
         }},
        {"InformedRRTstar", false, true,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::InformedRRTstar>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             p->setRewireFactor(s.rewireFactor);
             return ob::PlannerPtr(p);
         }},
        {"LazyRRT", true, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::LazyRRT>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             return ob::PlannerPtr(p);
         }},
        {"PRM", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::PRM>(si);
             p->setMaxNearestNeighbors(static_cast<unsigned>(s.maxNearestNeighbors));
             return ob::PlannerPtr(p);
         }},
        {"PRMstar", false, true,
         [](const ob::SpaceInformationPtr& si, const Settings&)
         { return ob::PlannerPtr(std::make_shared<og::PRMstar>(si)); }},
        {"LazyPRM", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::LazyPRM>(si);
             // LazyPRM bounds its k neighbours by the range it has when k is set (a range of 0
             // before setup(): no edges at all), so the range comes first, OMPL's default if unset.
             double range = s.range;
             if (!(range > 0.0))
                 ompl::tools::SelfConfig(si).configurePlannerRange(range);
             p->setRange(range);
             p->setMaxNearestNeighbors(static_cast<unsigned>(s.maxNearestNeighbors));
             return ob::PlannerPtr(p);
         }},
        {"KPIECE1", true, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::KPIECE1>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             p->setBorderFraction(s.borderFraction);
             p->setFailedExpansionCellScoreFactor(s.failedExpansionScoreFactor);
             p->setMinValidPathFraction(s.minValidPathFraction);
             return ob::PlannerPtr(p);
         }},
        {"BKPIECE1", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::BKPIECE1>(si);
             setRange(*p, s);
             p->setBorderFraction(s.borderFraction);
             p->setFailedExpansionCellScoreFactor(s.failedExpansionScoreFactor);
             p->setMinValidPathFraction(s.minValidPathFraction);
             return ob::PlannerPtr(p);
         }},
        {"LBKPIECE1", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::LBKPIECE1>(si);
             setRange(*p, s);
             p->setBorderFraction(s.borderFraction);
             p->setMinValidPathFraction(s.minValidPathFraction);
             return ob::PlannerPtr(p);
         }},
        {"EST", true, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::EST>(si);
             setRange(*p, s);
             p->setGoalBias(s.goalBias);
             return ob::PlannerPtr(p);
         }},
        {"SBL", false, false,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::SBL>(si);
             setRange(*p, s);
             return ob::PlannerPtr(p);
         }},
        {"BITstar", false, true,
         [](const ob::SpaceInformationPtr& si, const Settings& s)
         {
             auto p = std::make_shared<og::BITstar>(si);
             p->setSamplesPerBatch(static_cast<unsigned>(s.samplesPerBatch));
             p->setRewireFactor(s.rewireFactor);
             p->setUseKNearest(s.useKNearest);
             return ob::PlannerPtr(p);
         }},
    };
    return table;
}

const Algorithm* findAlgorithm(const std::string& name)
{
    for (const Algorithm& algorithm : algorithmTable())
        if (name == algorithm.name)
            return &algorithm;
    return nullptr;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text;
}

std::string unknownAlgorithm(const std::string& name)
{
    return "planner 'ompl': unknown algorithm '" + name +
           "'; expected one of: " + joined(OmplPlanner::algorithms());
}

std::optional<ompl::msg::LogLevel> logLevel(const std::string& name)
{
    if (name == "none")
        return ompl::msg::LOG_NONE;
    if (name == "error")
        return ompl::msg::LOG_ERROR;
    if (name == "warn")
        return ompl::msg::LOG_WARN;
    if (name == "info")
        return ompl::msg::LOG_INFO;
    if (name == "debug")
        return ompl::msg::LOG_DEBUG;
    return std::nullopt;
}

std::string unknownLogLevel(const std::string& name)
{
    return "planner 'ompl': unknown log_level '" + name +
           "'; expected one of: none, error, warn, info, debug";
}

/// The vertices of OMPL's planner data with parents: a breadth-first search from the start
/// vertices (tree 0), then the goal vertices (tree 1), then any vertex not yet reached (tree
/// 2), along edges in either direction between vertices of the same tag (OMPL's bidirectional
/// planners tag each tree, PRM each connected component). On a tree this gives the tree's own
/// parents; on a graph, a spanning tree.
PlannerData convertPlannerData(const ob::PlannerData& data, int n)
{
    PlannerData result;
    const unsigned count = data.numVertices();
    std::vector<std::vector<unsigned>> neighbours(count);
    std::vector<unsigned> out;
    for (unsigned v = 0; v < count; ++v)
    {
        out.clear();
        data.getEdges(v, out);
        for (unsigned w : out)
            if (w < count && data.getVertex(v).getTag() == data.getVertex(w).getTag())
            {
                neighbours[v].push_back(w);
                neighbours[w].push_back(v);
            }
    }
    result.vertices.resize(count);
    std::vector<char> seen(count, 0);
    auto search = [&](unsigned root, int tree)
    {
        if (seen[root])
            return;
        std::deque<unsigned> queue{root};
        seen[root] = 1;
        result.vertices[root].parent = -1;
        result.vertices[root].tree = tree;
        while (!queue.empty())
        {
            const unsigned v = queue.front();
            queue.pop_front();
            for (unsigned w : neighbours[v])
                if (!seen[w])
                {
                    seen[w] = 1;
                    result.vertices[w].parent = static_cast<long>(v);
                    result.vertices[w].tree = tree;
                    queue.push_back(w);
                }
        }
    };
    for (unsigned i = 0; i < data.numStartVertices(); ++i)
        search(data.getStartIndex(i), 0);
    for (unsigned i = 0; i < data.numGoalVertices(); ++i)
        search(data.getGoalIndex(i), 1);
    for (unsigned v = 0; v < count; ++v)
        search(v, 2);
    for (unsigned v = 0; v < count; ++v)
    {
        result.vertices[v].state.resize(n);
        toSimox(data.getVertex(v).getState(), result.vertices[v].state);
    }
    return result;
}

std::vector<State> toPath(const og::PathGeometric& path, int n)
{
    std::vector<State> states;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        State s(n);
        toSimox(path.getState(i), s);
        states.push_back(std::move(s));
    }
    return states;
}

} // namespace

OmplPlanner::OmplPlanner()
{
    Settings& s = settings_;
    declareParam("algorithm", "the OMPL geometric planner: " + joined(algorithms()), s.algorithm);
    declareParam("range", "longest tree edge (0: OMPL's default, 0.2 x the maximum extent)",
                 s.range, {0.0, std::numeric_limits<double>::infinity()});
    declareParam("goal_bias", "chance of growing towards the goal (RRT, RRTstar, LazyRRT, "
                              "KPIECE1, EST)",
                 s.goalBias, {0.0, 1.0});
    declareParam("rewire_factor", "rewiring radius factor (RRTstar, InformedRRTstar, BITstar)",
                 s.rewireFactor, {1e-9, 1e9});
    declareParam("max_nearest_neighbors", "neighbours a new roadmap vertex connects to (PRM, "
                                          "LazyPRM)",
                 s.maxNearestNeighbors, {1.0, 1e6});
    declareParam("border_fraction", "share of expansions from border cells (KPIECE family)",
                 s.borderFraction, {0.0, 1.0});
    declareParam("failed_expansion_score_factor",
                 "cell score factor after a failed expansion (KPIECE1, BKPIECE1)",
                 s.failedExpansionScoreFactor, {1e-9, 1.0});
    declareParam("min_valid_path_fraction",
                 "shortest valid part of a motion that is kept (KPIECE family)",
                 s.minValidPathFraction, {0.0, 1.0});
    declareParam("samples_per_batch", "samples per batch (BITstar)", s.samplesPerBatch,
                 {1.0, 1e9});
    declareParam("use_k_nearest", "k-nearest instead of an r-disc graph (BITstar)",
                 s.useKNearest);
    declareParam("stop_on_first_solution",
                 "anytime planners (RRTstar, InformedRRTstar, PRMstar, BITstar) stop at their "
                 "first solution instead of improving it until the termination condition",
                 s.stopOnFirstSolution);
    declareParam("seed", "ompl::RNG::setSeed before the run (0: OMPL's own, varying seed)", s.seed,
                 {0.0, 4294967295.0});
    declareParam("simplify", "OMPL's PathSimplifier on the solution (Simox shortcuts otherwise)",
                 s.simplify);
    declareParam("log_level", "OMPL's console messages: none, error, warn, info, debug",
                 s.logLevel);
}

OmplPlanner::~OmplPlanner() = default;

std::vector<std::string> OmplPlanner::algorithms()
{
    std::vector<std::string> names;
    for (const Algorithm& algorithm : algorithmTable())
        names.emplace_back(algorithm.name);
    return names;
}

void OmplPlanner::onSetup()
{
    if (!findAlgorithm(settings_.algorithm))
        throw Exception(unknownAlgorithm(settings_.algorithm));
    if (!logLevel(settings_.logLevel))
        throw Exception(unknownLogLevel(settings_.logLevel));
}

/// What plannerData() needs of the last solve.
struct OmplPlanner::LastRun
{
    ob::SpaceInformationPtr si;
    ob::PlannerPtr planner;
    int n = 0;
};

void OmplPlanner::getPlannerData(PlannerData& data) const
{
    if (!last_)
        return;
    ob::PlannerData omplData(last_->si);
    last_->planner->getPlannerData(omplData);
    const PlannerData converted = convertPlannerData(omplData, last_->n);
    data.vertices.insert(data.vertices.end(), converted.vertices.begin(),
                         converted.vertices.end());
}

PlannerResult OmplPlanner::doSolve(const ProblemDefinition& problem, Termination& termination)
{
    using Code = PlannerStatus::Code;
    last_.reset();
    const Algorithm* algorithm = findAlgorithm(settings_.algorithm);
    if (!algorithm)
        return {{Code::InvalidRequest, unknownAlgorithm(settings_.algorithm)}, {}, {}};
    const std::optional<ompl::msg::LogLevel> level = logLevel(settings_.logLevel);
    if (!level)
        return {{Code::InvalidRequest, unknownLogLevel(settings_.logLevel)}, {}, {}};
    const auto* goalState = dynamic_cast<const GoalState*>(problem.goal.get());
    const bool goalSampler = dynamic_cast<const GoalSampler*>(problem.goal.get()) != nullptr;
    if (goalSampler || (!goalState && !algorithm->takesRegion))
        return {{Code::InvalidRequest,
                 std::string("planner 'ompl': algorithm ") + algorithm->name +
                     " takes a goal state" +
                     (goalSampler ? "" : " (a goal region: RRT, RRTstar, LazyRRT, KPIECE1, EST)")},
                {},
                {}};

    const SpaceInformation& si = spaceInformation();
    const int n = space().dimension();
    ompl::msg::setLogLevel(*level);

    // With a seed, everything that draws random numbers is made after the reseed, and the
    // solve runs under the lock, so no other thread's OMPL objects take seeds in between.
    std::unique_lock<std::mutex> seedLock(seedMutex(), std::defer_lock);
    if (settings_.seed != 0)
    {
        seedLock.lock();
        // OMPL reports reseeding after its first generator as an error (earlier generators keep
        // their sequences); every generator of this solve is made afterwards.
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(settings_.seed));
        ompl::msg::setLogLevel(*level);
    }

    auto counts = std::make_shared<Counts>();
    auto ospace = std::make_shared<SimoxStateSpace>(si.spacePtr());
    auto osi = std::make_shared<ob::SpaceInformation>(ospace);
    osi->setStateValidityChecker(std::make_shared<ValidityAdapter>(osi, spaceInformationPtr(), counts));
    auto motion = std::make_shared<MotionAdapter>(osi, spaceInformationPtr(), counts);
    osi->setMotionValidator(motion);
    osi->setup();

    auto pdef = std::make_shared<ob::ProblemDefinition>(osi);
    {
        ob::ScopedState<> start(ospace);
        toOmpl(problem.start, start.get());
        pdef->addStartState(start);
    }
    if (goalState)
    {
        auto goal = std::make_shared<GoalStateAdapter>(osi, *problem.goal, n);
        ob::ScopedState<> state(ospace);
        toOmpl(goalState->state(), state.get());
        goal->setState(state);
        pdef->setGoal(goal);
    }
    else
        pdef->setGoal(std::make_shared<GoalRegionAdapter>(osi, *problem.goal, n));
    if (algorithm->optimizing)
    {
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(osi);
        // Any solution satisfies a threshold of infinity: the planner stops at its first one.
        if (settings_.stopOnFirstSolution)
            objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
        pdef->setOptimizationObjective(objective);
    }

    ob::PlannerPtr planner = algorithm->make(osi, settings_);
    planner->setProblemDefinition(pdef);
    planner->setup();

    // OMPL polls the condition once per iteration (PRM also from its solution thread).
    std::mutex pollMutex;
    std::uint64_t polls = 0;
    bool stopped = false;
    ob::PlannerTerminationCondition ptc(
        [&]
        {
            std::lock_guard<std::mutex> guard(pollMutex);
            if (!stopped)
                stopped = termination.shouldStop(polls++);
            return stopped;
        });

    PlannerResult result;
    result.status = {Code::Timeout, ""};
    for (int attempt = 0;; ++attempt)
    {
        const ob::PlannerStatus status = planner->solve(ptc);
        const ob::PlannerStatus::StatusType type = status;
        if (type == ob::PlannerStatus::EXACT_SOLUTION ||
            type == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        {
            auto* found = pdef->getSolutionPath()->as<og::PathGeometric>();
            std::vector<State> path = toPath(*found, n);
            if (path.empty() || !problem.goal->isSatisfied(path.back()))
            {
                const double gap = path.empty() ? std::numeric_limits<double>::infinity()
                                                : problem.goal->distanceTo(path.back());
                result.status = {Code::Timeout,
                                 std::string("approximate solution only (") +
                                     std::to_string(gap) + " from the goal)" +
                                     (termination.reason().empty() ? ""
                                                                   : "; " + termination.reason())};
                break;
            }
            path.front() = problem.start;
            if (goalState)
                path.back() = goalState->state();
            if (const auto segment = firstFailingSegment(path))
            {
                // The motion passed the validator but clips an obstacle at the finer re-check:
                // refuse that edge and search again with what time is left.
                motion->refuse(path[*segment], path[*segment + 1]);
                planner->clear();
                pdef->clearSolutionPaths();
                if (ptc())
                {
                    result.status = {Code::Timeout,
                                     "every solution failed the re-check; " + termination.reason()};
                    break;
                }
                continue;
            }
            if (settings_.simplify)
            {
                og::PathSimplifier simplifier(osi, pdef->getGoal());
                og::PathGeometric shorter(*found);
                motion->setStrict(true);
                simplifier.simplify(shorter, ptc);
                motion->setStrict(false);
                std::vector<State> simplified = toPath(shorter, n);
                if (!simplified.empty())
                {
                    simplified.front() = problem.start;
                    if (goalState)
                        simplified.back() = goalState->state();
                }
                if (!simplified.empty() && problem.goal->isSatisfied(simplified.back()) &&
                    !firstFailingSegment(simplified))
                    path = std::move(simplified);
            }
            result.path = std::move(path);
            result.status = {Code::ExactSolution,
                             std::string(algorithm->name) +
                                 (type == ob::PlannerStatus::EXACT_SOLUTION
                                      ? ""
                                      : " (an approximate solution that reaches the goal)") +
                                 (attempt > 0 ? ", after " + std::to_string(attempt) +
                                                    " edge(s) failed the re-check"
                                              : "")};
            break;
        }
        if (type == ob::PlannerStatus::TIMEOUT)
            result.status = {Code::Timeout, termination.reason().empty() ? std::string("timeout")
                                                                         : termination.reason()};
        else if (type == ob::PlannerStatus::INVALID_START)
            result.status = {Code::InvalidStart, "OMPL: " + status.asString()};
        else if (type == ob::PlannerStatus::INVALID_GOAL)
            result.status = {Code::InvalidGoal, "OMPL: " + status.asString()};
        else if (type == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
            result.status = {Code::InvalidRequest,
                             std::string("OMPL's ") + algorithm->name + " refused the goal type"};
        else
            result.status = {Code::Error, "OMPL " + std::string(algorithm->name) + ": " +
                                              status.asString()};
        break;
    }

    // Planner data on request only: OMPL builds it at about 5 us a vertex (0.8 s for KPIECE1's
    // 200,000 after 0.3 s), so stats.vertices stays 0 and the run is kept for plannerData().
    last_ = std::make_shared<LastRun>(LastRun{osi, planner, n});
    result.stats.iterations = polls;
    counter().states += counts->states.load();
    return result;
}

} // namespace simox::planning
