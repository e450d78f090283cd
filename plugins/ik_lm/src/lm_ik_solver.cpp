#include <simox/ik/ik_chain.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/plugins/ik_lm/lm_ik_solver.hpp>

#include <Eigen/Cholesky>

#include <chrono>
#include <random>

namespace simox::ik
{

IkResult LmIkSolver::doSolve(const IkProblem& problem) const
{
    const auto start = std::chrono::steady_clock::now();
    IkChain chain(problem);
    const Eigen::Index n = chain.dof();
    std::mt19937_64 random(problem.randomSeed);
    Eigen::Matrix<double, 6, 1> weights;
    weights << 1.0, 1.0, 1.0, radianWeight, radianWeight, radianWeight;

    Eigen::MatrixXd J(6, n), A(n, n), damped(n, n);
    Eigen::VectorXd g(n), dq(n), q = chain.seed(), candidate(n);
    Eigen::LDLT<Eigen::MatrixXd> ldlt(n);
    chain.clampToLimits(q);
    chain.setQ(q);

    kinematics::Vector6d e = weights.cwiseProduct(kinematics::poseError(chain.pose(), problem.target));
    double cost = e.squaredNorm();
    double lambda = initialDamping;
    double stallReference = cost;
    int sinceProgress = 0;
    bool needJacobian = true;
    // The tolerances on the weighted error, checked before the exact FK verification.
    const double positionTolerance = problem.positionTolerance;
    const double rotationTolerance = problem.orientationTolerance * radianWeight;

    IkResult result;
    result.attempts = 1;
    for (result.iterations = 0; result.iterations < problem.maxIterations; ++result.iterations)
    {
        if (e.head<3>().norm() < positionTolerance && e.tail<3>().norm() < rotationTolerance)
        {
            verifySolution(problem, q, result);
            if (result.success)
            {
                result.message = "converged";
                return result;
            }
        }
        const bool stalled = sinceProgress >= stallIterations || lambda > 1e8;
        if (stalled)
        {
            const bool timeLeft =
                problem.timeBudgetUs <= 0.0 ||
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() <
                    problem.timeBudgetUs;
            if (result.attempts > problem.maxRestarts || !timeLeft)
                break;
            ++result.attempts;
            q = chain.randomConfiguration(random);
            chain.setQ(q);
            e = weights.cwiseProduct(kinematics::poseError(chain.pose(), problem.target));
            cost = stallReference = e.squaredNorm();
            lambda = initialDamping;
            sinceProgress = 0;
            needJacobian = true;
        }
        if (needJacobian)
        {
            chain.jacobian(J);
            J = weights.asDiagonal() * J;
            A.noalias() = J.transpose() * J;
            g.noalias() = J.transpose() * e;
            needJacobian = false;
        }
        // Marquardt's scaling (damping relative to the diagonal) plus a small absolute term, so
        // that zero columns stay solvable.
        damped = A;
        const double floor = 1e-9 * (A.trace() / static_cast<double>(n) + 1.0);
        damped.diagonal() += lambda * A.diagonal() + Eigen::VectorXd::Constant(n, floor + lambda);
        ldlt.compute(damped);
        dq = ldlt.solve(g);
        candidate = q + dq;
        chain.clampToLimits(candidate);
        chain.setQ(candidate);
        const kinematics::Vector6d next = weights.cwiseProduct(kinematics::poseError(chain.pose(), problem.target));
        const double nextCost = next.squaredNorm();
        if (nextCost < cost)
        {
            q = candidate;
            e = next;
            cost = nextCost;
            lambda = std::max(lambda * 0.25, 1e-12);
            needJacobian = true;
        }
        else
        {
            chain.setQ(q);
            lambda *= 8.0;
        }
        if (cost < 0.99 * stallReference)
        {
            stallReference = cost;
            sinceProgress = 0;
        }
        else
        {
            ++sinceProgress;
        }
    }
    verifySolution(problem, q, result);
    result.message = result.success ? "converged" : "no solution within the iteration budget";
    return result;
}

} // namespace simox::ik
