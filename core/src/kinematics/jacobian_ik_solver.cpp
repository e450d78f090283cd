#include <simox/ik/ik_chain.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/kinematics/differential_ik.hpp>

#include <chrono>
#include <random>

namespace simox::ik
{
namespace
{

// An IkChain (one TCP, all six rows: the solver's only goal) as the damped loop's chain.
class ChainView final : public kinematics::DifferentialIkChain
{
  public:
    explicit ChainView(IkChain& chain) : chain_(chain) {}
    void getValues(Eigen::VectorXd& q) const override { q = q_; }
    void setValues(const Eigen::VectorXd& q) override
    {
        q_ = q;
        chain_.setQ(q);
    }
    const Pose& pose(model::NodeIndex) const override { return chain_.pose(); }
    void jacobian(const std::vector<kinematics::JacobianTarget>&, kinematics::JacobianWorkspace&,
                  Eigen::MatrixXd& out) override
    {
        chain_.jacobian(out);
    }
    void clampToLimits(Eigen::VectorXd& q) const override { chain_.clampToLimits(q); }

  private:
    IkChain& chain_;
    Eigen::VectorXd q_;
};

} // namespace

IkResult JacobianIkSolver::doSolve(const IkProblem& problem) const
{
    const auto start = std::chrono::steady_clock::now();
    IkChain chain(problem);
    ChainView view(chain);
    Eigen::VectorXd seed = chain.seed();
    chain.clampToLimits(seed);
    view.setValues(seed);

    kinematics::DifferentialIkOptions options;
    options.method = method;
    options.stepSize = stepSize;
    options.maxSteps = problem.maxIterations;
    options.positionTolerance = problem.positionTolerance;
    options.orientationTolerance = problem.orientationTolerance;
    options.checkImprovements = true;
    options.stallSteps = stallSteps;

    IkResult result;
    std::mt19937_64 random(problem.randomSeed);
    kinematics::DifferentialIkSearch search;
    search.maxAttempts = problem.maxRestarts + 1;
    search.maxTotalSteps = problem.maxIterations;
    search.restart = [&](Eigen::VectorXd& q) { q = chain.randomConfiguration(random); };
    search.accept = [&](const Eigen::VectorXd& q)
    {
        verifySolution(problem, q, result);
        return result.success;
    };
    search.stop = [&]
    {
        return problem.timeBudgetUs > 0.0 &&
               std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                       .count() > problem.timeBudgetUs;
    };
    kinematics::DifferentialIkWorkspace workspace;
    const kinematics::DifferentialIkSearchResult found = kinematics::searchDifferentialIk(
        view, {{problem.tcp, problem.target, kinematics::All}}, options, search, workspace);
    if (!found.success)
        verifySolution(problem, found.q, result);
    result.iterations = found.steps;
    result.attempts = found.attempts;
    result.message = result.success ? "converged" : "no solution within the iteration budget";
    return result;
}

} // namespace simox::ik
