#include <simox/ik/ik_chain.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/kinematics/jacobian.hpp>

#include <chrono>
#include <random>

namespace simox::ik
{
namespace
{
constexpr double kMillimetresPerRadian = 100.0;

double weightedError(const kinematics::Vector6d& e)
{
    return e.head<3>().norm() + kMillimetresPerRadian * e.tail<3>().norm();
}
} // namespace

IkResult JacobianIkSolver::doSolve(const IkProblem& problem) const
{
    const auto start = std::chrono::steady_clock::now();
    IkChain chain(problem);
    std::mt19937_64 random(problem.randomSeed);
    kinematics::PseudoInverse inverse;
    Eigen::MatrixXd J, Jinv;
    Eigen::VectorXd q = chain.seed(), candidate, best = q;
    chain.clampToLimits(q);
    chain.setQ(q);
    kinematics::Vector6d e = kinematics::poseError(chain.pose(), problem.target);
    double error = weightedError(e), bestError = error;
    double step = stepSize;
    int sinceProgress = 0;
    IkResult result;
    result.attempts = 1;
    const auto outOfTime = [&] {
        return problem.timeBudgetUs > 0.0 &&
               std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() >
                   problem.timeBudgetUs;
    };
    for (result.iterations = 0; result.iterations < problem.maxIterations; ++result.iterations)
    {
        if (e.head<3>().norm() < problem.positionTolerance && e.tail<3>().norm() < problem.orientationTolerance)
        {
            verifySolution(problem, q, result);
            if (result.success)
                break;
        }
        bool stuck = sinceProgress >= stallSteps || step < stepSize / 64.0;
        if (stuck || (result.success == false && e.head<3>().norm() < problem.positionTolerance &&
                      e.tail<3>().norm() < problem.orientationTolerance))
        {
            if (result.attempts > problem.maxRestarts || outOfTime())
                break;
            ++result.attempts; // random restart
            q = chain.randomConfiguration(random);
            chain.setQ(q);
            e = kinematics::poseError(chain.pose(), problem.target);
            error = weightedError(e);
            step = stepSize;
            sinceProgress = 0;
            continue;
        }
        chain.jacobian(J);
        inverse.compute(J, method, 0.0, Jinv);
        candidate = q + Jinv * (step * e);
        chain.clampToLimits(candidate);
        chain.setQ(candidate);
        const kinematics::Vector6d next = kinematics::poseError(chain.pose(), problem.target);
        const double nextError = weightedError(next);
        if (!(nextError < error)) // backtrack: undo, halve the step
        {
            chain.setQ(q);
            step *= 0.5;
            ++sinceProgress;
            continue;
        }
        sinceProgress = nextError < 0.999 * error ? 0 : sinceProgress + 1;
        q = candidate;
        e = next;
        error = nextError;
        step = std::min(stepSize, step * 2.0);
        if (error < bestError)
        {
            bestError = error;
            best = q;
        }
    }
    if (!result.success)
    {
        verifySolution(problem, error <= bestError ? q : best, result);
        result.message = result.success ? "converged" : "no solution within the iteration budget";
    }
    else
    {
        result.message = "converged";
    }
    return result;
}

} // namespace simox::ik
