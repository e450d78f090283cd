#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>

#include <simox/ik/ik_chain.hpp>

#include <algorithm>
#include <limits>
#include <numeric>

namespace simox::ik
{

AnalyticIkSolver::AnalyticIkSolver() : families_(makeClosedFormFamilies()) {}
AnalyticIkSolver::~AnalyticIkSolver() = default;

const ClosedFormFamily* AnalyticIkSolver::familyFor(const ScrewChain& chain, std::string* why) const
{
    std::string reasons;
    for (const auto& family : families_)
    {
        const std::string mismatch = family->mismatch(chain);
        if (mismatch.empty())
            return family.get();
        reasons += (reasons.empty() ? "" : "; ") + family->name() + ": " + mismatch;
    }
    if (why)
        *why = families_.empty() ? std::string("no closed-form families are built in") : reasons;
    return nullptr;
}

IkResult AnalyticIkSolver::doSolve(const IkProblem& problem) const
{
    IkResult result;
    result.attempts = 1;
    if (!problem.model)
    {
        result.message = "analytic: the problem has no engine view of its chain (model); use a numeric solver";
        return result;
    }
    const ScrewChain chain = extractScrewChain(problem);
    std::string why;
    const ClosedFormFamily* family = familyFor(chain, &why);
    if (!family)
    {
        result.message = "analytic: no closed form for this chain (" + why + ")";
        return result;
    }

    ClosedFormRequest request;
    request.target = problem.target;
    request.seed = problem.seed.size() == chain.dof() ? problem.seed
                                                      : Eigen::VectorXd(0.5 * (chain.lowerLimits + chain.upperLimits));
    request.maxIterations = problem.maxIterations;
    ClosedFormCandidates candidates;
    family->solve(chain, request, candidates);
    result.iterations = candidates.iterations;

    // Within the limits, nearest the seed first; the first that passes the FK check wins.
    std::vector<std::pair<double, Eigen::VectorXd>> fitting;
    for (Eigen::VectorXd q : candidates.solutions)
        if (q.allFinite() && chain.fitIntoLimits(q, request.seed))
            fitting.emplace_back((q - request.seed).squaredNorm(), std::move(q));
    std::sort(fitting.begin(), fitting.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    IkResult best;
    best.positionError = std::numeric_limits<double>::infinity();
    for (const auto& entry : fitting)
    {
        IkResult check;
        verifySolution(problem, entry.second, check);
        if (check.success)
        {
            check.iterations = result.iterations;
            check.attempts = 1;
            check.message = "analytic (" + family->name() + "): closed-form solution nearest the seed";
            return check;
        }
        if (check.positionError < best.positionError)
            best = check;
    }
    if (fitting.empty())
    {
        result.message = "analytic (" + family->name() + "): " + std::to_string(candidates.solutions.size()) +
                         " solutions, none within the joint limits";
        return result;
    }
    best.iterations = result.iterations;
    best.attempts = 1;
    best.success = false;
    best.message = "analytic (" + family->name() + "): no candidate within the limits meets the tolerances or the validity check";
    return best;
}

} // namespace simox::ik
