#include <simox/ik/ik_chain.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/plugins/ik_lm/lm_ik_solver.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <time.h>

namespace simox::ik
{
namespace
{
// The time budget counts this thread's CPU time: on a loaded machine a solve may be preempted
// for milliseconds, which must not end it early (nor be billed to it).
double threadCpuMicroseconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// Buffers of one solve, sized once, so that iterations allocate nothing. With MaxDof > 0 the
// small matrices live inside the workspace (fixed capacity, no heap, Eigen's fixed-size kernels).
template <int MaxDof> struct Workspace
{
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxDof, MaxDof>;
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxDof, 1>;
    explicit Workspace(Eigen::Index n)
        : J(6, n), Jw(6, n), A(n, n), M(n, n), unfactored(n, n), g(n), rhs(n), dq(n), step(n), q(n),
          candidate(n), best(n), ldlt(n), frozen(static_cast<std::size_t>(n), 0)
    {
    }
    Eigen::MatrixXd J;                                         ///< IkChain's Jacobian type
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, MaxDof> Jw; ///< weighted copy
    Matrix A, M, unfactored;
    Vector g, rhs, dq, step;
    Eigen::VectorXd q, candidate, best;
    Eigen::LDLT<Matrix> ldlt;
    std::vector<char> frozen;
};

template <int MaxDof> IkResult solveLm(const LmIkSolver& solver, const IkProblem& problem);

// Solves M x = b for a symmetric positive definite M (n <= a dozen) by Cholesky in place on M's
// lower triangle: for these sizes plain loops beat Eigen's blocked kernels several times over.
// False when M is not numerically positive definite.
template <class Matrix, class Vector> bool choleskySolve(Matrix& M, const Vector& b, Vector& x)
{
    const Eigen::Index n = M.rows();
    for (Eigen::Index j = 0; j < n; ++j)
    {
        double d = M(j, j);
        for (Eigen::Index k = 0; k < j; ++k)
            d -= M(j, k) * M(j, k);
        if (!(d > 0.0))
            return false;
        d = std::sqrt(d);
        M(j, j) = d;
        for (Eigen::Index i = j + 1; i < n; ++i)
        {
            double v = M(i, j);
            for (Eigen::Index k = 0; k < j; ++k)
                v -= M(i, k) * M(j, k);
            M(i, j) = v / d;
        }
    }
    for (Eigen::Index i = 0; i < n; ++i) // L y = b
    {
        double v = b[i];
        for (Eigen::Index k = 0; k < i; ++k)
            v -= M(i, k) * x[k];
        x[i] = v / M(i, i);
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) // L^T x = y
    {
        double v = x[i];
        for (Eigen::Index k = i + 1; k < n; ++k)
            v -= M(k, i) * x[k];
        x[i] = v / M(i, i);
    }
    return true;
}

} // namespace

IkResult LmIkSolver::doSolve(const IkProblem& problem) const
{
    // Arms up to 12 joints take the fixed-capacity path.
    if (problem.dof <= 12)
        return solveLm<12>(*this, problem);
    return solveLm<Eigen::Dynamic>(*this, problem);
}

namespace
{

template <int MaxDof> IkResult solveLm(const LmIkSolver& solver, const IkProblem& problem)
{
    const double radianWeight = solver.radianWeight;
    const double start = threadCpuMicroseconds();
    IkChain chain(problem);
    const Eigen::Index n = chain.dof();
    const Eigen::VectorXd& lo = problem.lowerLimits;
    const Eigen::VectorXd& hi = problem.upperLimits;
    std::mt19937_64 random(problem.randomSeed);
    kinematics::Vector6d weights;
    weights << 1.0, 1.0, 1.0, radianWeight, radianWeight, radianWeight;
    Workspace<MaxDof> w(n);

    IkResult result;
    double bestCost = std::numeric_limits<double>::infinity();
    int iterations = 0;
    const auto timeLeft = [&] {
        return problem.timeBudgetUs <= 0.0 ||
               threadCpuMicroseconds() - start < problem.timeBudgetUs;
    };

    // The bounded damped step: solve (A + lambda I) dq = g; a joint sitting at a limit that dq
    // pushes further out is frozen (its row and column removed) and the rest solved again, so
    // the other joints compensate instead of the whole step being bent by clamping.
    const auto boundedStep = [&](double lambda)
    {
        std::fill(w.frozen.begin(), w.frozen.end(), 0);
        for (Eigen::Index pass = 0; pass <= n; ++pass)
        {
            w.M = w.A;
            w.M.diagonal().array() += lambda;
            w.rhs = w.g;
            for (Eigen::Index i = 0; i < n; ++i)
            {
                if (!w.frozen[static_cast<std::size_t>(i)])
                    continue;
                w.M.row(i).setZero();
                w.M.col(i).setZero();
                w.M(i, i) = 1.0;
                w.rhs[i] = 0.0;
            }
            w.unfactored = w.M;
            if (!choleskySolve(w.M, w.rhs, w.dq))
            {
                w.ldlt.compute(w.unfactored);
                w.dq = w.ldlt.solve(w.rhs);
            }
            bool changed = false;
            for (Eigen::Index i = 0; i < n; ++i)
            {
                auto& frozen = w.frozen[static_cast<std::size_t>(i)];
                if (frozen || chain.wraps(i))
                    continue;
                const double range = hi[i] - lo[i];
                const bool atLower = w.q[i] <= lo[i] + 1e-9 * range && w.dq[i] < 0.0;
                const bool atUpper = w.q[i] >= hi[i] - 1e-9 * range && w.dq[i] > 0.0;
                if (atLower || atUpper)
                {
                    frozen = 1;
                    changed = true;
                }
            }
            if (!changed)
                break;
        }
        // Joints not at a limit may still cross one: the step stops there.
        for (Eigen::Index i = 0; i < n; ++i)
            w.step[i] =
                chain.wraps(i) ? w.dq[i] : std::clamp(w.q[i] + w.dq[i], lo[i], hi[i]) - w.q[i];
    };

    while (iterations < problem.maxIterations)
    {
        // One attempt: from the seed first, then from random configurations.
        ++result.attempts;
        w.q = result.attempts == 1 ? chain.seed() : chain.randomConfiguration(random);
        chain.clampToLimits(w.q);
        chain.setQ(w.q);
        kinematics::Vector6d e =
            weights.cwiseProduct(kinematics::poseError(chain.pose(), problem.target));
        double cost = 0.5 * e.squaredNorm();
        double lambda = -1.0; // set from J^T J at the first Jacobian
        double nu = 2.0;
        double stallReference = cost;
        int sinceProgress = 0;
        bool needJacobian = true;
        bool stalled = false;
        while (!stalled && iterations < problem.maxIterations)
        {
            if (e.head<3>().norm() < problem.positionTolerance &&
                e.tail<3>().norm() < problem.orientationTolerance * radianWeight)
            {
                verifySolution(problem, w.q, result);
                result.iterations = iterations;
                if (result.success)
                {
                    result.message = "converged";
                    return result;
                }
                break; // reached but refused (e.g. by problem.isValid): try elsewhere
            }
            ++iterations;
            if (needJacobian)
            {
                chain.jacobian(w.J);
                w.Jw.noalias() = weights.asDiagonal() * w.J;
                // J^T J and J^T e by plain loops (symmetric; 6 rows).
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    for (Eigen::Index j = 0; j <= i; ++j)
                        w.A(i, j) = w.A(j, i) = w.Jw.col(i).dot(w.Jw.col(j));
                    w.g[i] = w.Jw.col(i).dot(e);
                }
                needJacobian = false;
                if (lambda < 0.0)
                    lambda = solver.initialDamping * std::max(w.A.diagonal().maxCoeff(), 1e-12);
            }
            boundedStep(lambda);
            w.candidate = w.q + w.step;
            chain.clampToLimits(w.candidate); // wraps revolute joints with a full-turn range
            chain.setQ(w.candidate);
            const kinematics::Vector6d next =
                weights.cwiseProduct(kinematics::poseError(chain.pose(), problem.target));
            const double nextCost = 0.5 * next.squaredNorm();
            // Gain ratio: actual over predicted decrease of the linear model.
            double curvature = 0.0; // step^T A step
            for (Eigen::Index i = 0; i < n; ++i)
                curvature += w.step[i] * w.A.row(i).dot(w.step);
            const double predicted = w.step.dot(w.g) - 0.5 * curvature;
            const double rho = predicted > 0.0 ? (cost - nextCost) / predicted : -1.0;
            if (rho > 0.0 && nextCost < cost)
            {
                w.q = w.candidate;
                e = next;
                cost = nextCost;
                const double t = 2.0 * rho - 1.0;
                lambda *= std::max(1.0 / 3.0, 1.0 - t * t * t);
                nu = 2.0;
                needJacobian = true;
            }
            else
            {
                chain.setQ(w.q);
                lambda *= nu;
                nu *= 2.0;
            }
            if (cost < solver.stallFactor * stallReference)
            {
                stallReference = cost;
                sinceProgress = 0;
            }
            else if (++sinceProgress >= solver.stallIterations || w.step.squaredNorm() < 1e-24)
            {
                stalled = true;
            }
        }
        if (cost < bestCost)
        {
            bestCost = cost;
            w.best = w.q;
        }
        if (result.attempts > problem.maxRestarts || !timeLeft())
            break;
    }
    verifySolution(problem, w.best.size() == n && std::isfinite(bestCost) ? w.best : w.q, result);
    result.iterations = iterations;
    result.message = result.success ? "converged" : "no solution within the iteration budget";
    return result;
}

} // namespace

} // namespace simox::ik
