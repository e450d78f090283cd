#include "obb_tree.hpp"
#include <simox/collision/rss_distance.hpp>

#include <simox/core/exception.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <simox/collision/pqp_backend.hpp>
#include <simox/collision/triangle_tests.hpp>
#include <string>
#include <vector>

// Fully unrolled loops over the three axes: -O2 does not unroll them, and the unrolled bodies
// keep the 3x3 products in registers.
#if defined(__GNUC__)
#define SIMOX_UNROLL_3 _Pragma("GCC unroll 3")
#else
#define SIMOX_UNROLL_3
#endif

namespace simox::collision
{

namespace
{

using pqp::ObbNode;
using pqp::ObbTree;

const ObbTree& asTree(const CollisionModel& model)
{
    const auto* tree = dynamic_cast<const ObbTree*>(&model);
    if (tree == nullptr)
        throw simox::Exception(
            "pqp: the collision model was made by another backend");
    return *tree;
}

/// Pose of model B's frame in model A's frame.
struct Relative
{
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;

    Relative(const Eigen::Isometry3d& poseA, const Eigen::Isometry3d& poseB)
        : rotation(poseA.linear().transpose() * poseB.linear()),
          translation(poseA.linear().transpose() * (poseB.translation() - poseA.translation()))
    {
    }

    /// Pose of model A's frame in model B's frame.
    Relative inverse() const
    {
        Relative inv = *this;
        inv.rotation = rotation.transpose();
        inv.translation = -(inv.rotation * translation);
        return inv;
    }

    ObbTree::Triangle apply(const ObbTree::Triangle& t) const
    {
        return {rotation * t[0] + translation, rotation * t[1] + translation,
                rotation * t[2] + translation};
    }
};

/// A node of one tree with its box axes and centres expressed in the other tree's model frame.
/// A traversal that splits one node keeps the other fixed, so the fixed node is transformed
/// once for both children's bounds.
struct MovedNode
{
    const ObbNode* node;
    Eigen::Matrix3d axes;
    Eigen::Vector3d center;
    Eigen::Vector3d rssCenter;

    MovedNode(const ObbNode& n, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
        : node(&n), center(moved(rotation, n.center, translation)),
          rssCenter(moved(rotation, n.rssCenter, translation))
    {
        SIMOX_UNROLL_3
        for (int j = 0; j < 3; ++j)
            axes.col(j) = moved(rotation, n.axes.col(j), Eigen::Vector3d::Zero());
    }

    /// rotation * p + translation written out: Eigen's product assignment was an out-of-line
    /// call here.
    static Eigen::Vector3d moved(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& p,
                                 const Eigen::Vector3d& translation)
    {
        return {
            rotation(0, 0) * p[0] + rotation(0, 1) * p[1] + rotation(0, 2) * p[2] + translation[0],
            rotation(1, 0) * p[0] + rotation(1, 1) * p[1] + rotation(1, 2) * p[2] + translation[1],
            rotation(2, 0) * p[0] + rotation(2, 1) * p[1] + rotation(2, 2) * p[2] + translation[2]};
    }
};

/// Separating axis test of Gottschalk et al. between box `a` and the moved box `y` (in a's
/// model frame; the test is symmetric): the 3 + 3 face axes and the 9 edge-edge axes. y's
/// rotation in a's box frame is built row by row while a's face axes are tested, so a pair
/// separated along one of a's axes (the usual case deep in a traversal) skips most of it.
bool boxesOverlap(const ObbNode& a, const MovedNode& y)
{
    const ObbNode& b = *y.node;
    const Eigen::Matrix3d& axesB = y.axes;
    const Eigen::Vector3d offset = y.center - a.center;
    const Eigen::Vector3d& ea = a.halfExtents;
    const Eigen::Vector3d& eb = b.halfExtents;
    Eigen::Matrix3d r, absR;
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i)
    {
        t[i] = a.axes.col(i).dot(offset);
        for (int j = 0; j < 3; ++j)
            r(i, j) = a.axes.col(i).dot(axesB.col(j));
        // The epsilon keeps near-parallel edge axes from separating what touches.
        absR.row(i) = r.row(i).cwiseAbs().array() + 1e-12;
        if (std::abs(t[i]) > ea[i] + eb.dot(absR.row(i)))
            return false;
    }
    for (int j = 0; j < 3; ++j)
        if (std::abs(t.dot(r.col(j))) > ea.dot(absR.col(j)) + eb[j])
            return false;
    for (int i = 0; i < 3; ++i)
    {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j)
        {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            const double ra = ea[i1] * absR(i2, j) + ea[i2] * absR(i1, j);
            const double rb = eb[j1] * absR(i, j2) + eb[j2] * absR(i, j1);
            if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > ra + rb)
                return false;
        }
    }
    return true;
}

/// A lower bound of the distance between the contents of node `x` and the moved node `y` (both
/// in x's model frame; the bound is symmetric). Cheap parts first, each able to stop early:
/// the gaps along x's face axes (y's rotation in x's box frame built row by row), along y's
/// face axes, and the projection gaps of the two RSS rectangles (same rotation, minus both
/// radii). When none reaches `enough` (the pair would be explored), alternating closest-point
/// projection between the boxes approximates their closest pair, and the gap along the
/// direction between the two points is a further bound, close to exact. Plain arrays and
/// unrolled loops: a quarter fewer instructions than the Eigen expressions were at -O2.
double nodeDistanceLowerBound(const ObbNode& x, const MovedNode& y, double enough)
{
    const ObbNode& b = *y.node;
    const double ea[3] = {x.halfExtents[0], x.halfExtents[1], x.halfExtents[2]};
    const double eb[3] = {b.halfExtents[0], b.halfExtents[1], b.halfExtents[2]};
    const Eigen::Vector3d offset = y.center - x.center;
    double r[3][3];    // y's axes in x's box frame: r[i][j] = x axis i . y axis j
    double absR[3][3]; // |r| plus an epsilon that keeps near-parallel axes from separating
    double t[3];       // y's centre in x's box frame
    double gap = 0.0;
    SIMOX_UNROLL_3
    for (int i = 0; i < 3; ++i)
    {
        const Eigen::Vector3d axis = x.axes.col(i);
        t[i] = axis.dot(offset);
        SIMOX_UNROLL_3
        for (int j = 0; j < 3; ++j)
        {
            r[i][j] = axis.dot(y.axes.col(j));
            absR[i][j] = std::abs(r[i][j]) + 1e-12;
        }
        gap = std::max(gap, std::abs(t[i]) - ea[i] -
                                (eb[0] * absR[i][0] + eb[1] * absR[i][1] + eb[2] * absR[i][2]));
        if (gap >= enough)
            return gap;
    }
    SIMOX_UNROLL_3
    for (int j = 0; j < 3; ++j)
    {
        const double along = t[0] * r[0][j] + t[1] * r[1][j] + t[2] * r[2][j];
        gap = std::max(gap, std::abs(along) - eb[j] -
                                (ea[0] * absR[0][j] + ea[1] * absR[1][j] + ea[2] * absR[2][j]));
    }
    if (gap >= enough)
        return gap;

    // The RSS rectangles: x's spans [-a0, a0] x [-a1, a1] in its box frame's z = 0 plane
    // around rssT; y's spans its own axes 0 and 1. Both swept by their radius.
    const Eigen::Vector3d rssOffset = y.rssCenter - x.rssCenter;
    const double rssT[3] = {x.axes.col(0).dot(rssOffset), x.axes.col(1).dot(rssOffset),
                            x.axes.col(2).dot(rssOffset)};
    const double rssGap = pqp::rectangleProjectionGap(r, absR, rssT, x.rssHalf, b.rssHalf);
    gap = std::max(gap, rssGap - x.rssRadius - b.rssRadius);
    if (gap >= enough)
        return gap;

    // Alternating projection, in x's box frame.
    double onA[3], onB[3];
    auto clampToA = [&](const double p[3])
    {
        SIMOX_UNROLL_3
        for (int i = 0; i < 3; ++i)
            onA[i] = std::clamp(p[i], -ea[i], ea[i]);
    };
    auto closestOnB = [&]()
    {
        const double d[3] = {onA[0] - t[0], onA[1] - t[1], onA[2] - t[2]};
        double local[3];
        SIMOX_UNROLL_3
        for (int j = 0; j < 3; ++j)
            local[j] = std::clamp(d[0] * r[0][j] + d[1] * r[1][j] + d[2] * r[2][j], -eb[j], eb[j]);
        SIMOX_UNROLL_3
        for (int i = 0; i < 3; ++i)
            onB[i] = t[i] + r[i][0] * local[0] + r[i][1] * local[1] + r[i][2] * local[2];
    };
    clampToA(t);
    closestOnB();
    clampToA(onB); // a second round: more rounds cost more than they prune
    closestOnB();
    const double direction[3] = {onB[0] - onA[0], onB[1] - onA[1], onB[2] - onA[2]};
    const double lengthSq =
        direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2];
    if (lengthSq > 0.0)
    {
        // The gap between the projections on the (unnormalised) direction, then scaled.
        double spread = 0.0;
        SIMOX_UNROLL_3
        for (int j = 0; j < 3; ++j)
            spread += eb[j] * std::abs(direction[0] * r[0][j] + direction[1] * r[1][j] +
                                       direction[2] * r[2][j]);
        SIMOX_UNROLL_3
        for (int i = 0; i < 3; ++i)
            spread += ea[i] * std::abs(direction[i]);
        const double centres = direction[0] * t[0] + direction[1] * t[1] + direction[2] * t[2];
        gap = std::max(gap, (centres - spread) / std::sqrt(lengthSq));
    }
    return gap;
}

struct NodePair
{
    std::int32_t a;
    std::int32_t b;
    double lowerBound;
};

/// A traversal stack that lives on the call stack for the usual depths (no allocation per
/// query) and spills to the heap for deep or unbalanced trees.
class PairStack
{
  public:
    bool empty() const { return size_ == 0 && spill_.empty(); }
    void push(const NodePair& pair)
    {
        if (size_ < inline_.size())
            inline_[size_++] = pair;
        else
            spill_.push_back(pair);
    }
    NodePair pop()
    {
        if (!spill_.empty())
        {
            const NodePair pair = spill_.back();
            spill_.pop_back();
            return pair;
        }
        return inline_[--size_];
    }

  private:
    std::array<NodePair, 128> inline_;
    std::size_t size_ = 0;
    std::vector<NodePair> spill_;
};

/// Whether the traversal should split a's box (else b's).
inline bool descendA(const ObbNode& a, const ObbNode& b)
{
    return !a.isLeaf() && (b.isLeaf() || a.size() >= b.size());
}

/// How far `t` reaches behind the plane of a face with outward unit normal `normal` through
/// `onFace` (0 when it stays in front).
double depthBehind(const ObbTree::Triangle& t, const Eigen::Vector3d& onFace,
                   const Eigen::Vector3d& normal)
{
    double depth = 0.0;
    for (const Eigen::Vector3d& v : t)
        depth = std::max(depth, normal.dot(onFace - v));
    return depth;
}

/// A contact of two intersecting triangles. Its depth is estimated from the two faces: how far
/// one triangle reaches behind the other's face, taking the face that needs the shorter push
/// (exact for flat faces larger than the overlap, as on boxes; on finely tessellated curved
/// surfaces it sees only the two triangles and so underestimates). The normal is that face's.
Contact contactOf(const ObbTree::Triangle& a, const ObbTree::Triangle& bInA,
                  const Eigen::Isometry3d& poseA)
{
    Eigen::Vector3d onA, onB;
    triangleDistance(a.data(), bInA.data(), onA, onB);
    Contact contact;
    contact.position = poseA * onA;
    const Eigen::Vector3d normalA = (a[1] - a[0]).cross(a[2] - a[0]);
    const Eigen::Vector3d normalB = (bInA[1] - bInA[0]).cross(bInA[2] - bInA[0]);
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d unitA = normalA.squaredNorm() > 0.0 ? normalA.normalized() : normalA;
    const Eigen::Vector3d unitB = normalB.squaredNorm() > 0.0 ? normalB.normalized() : normalB;
    const double aBehindB =
        normalB.squaredNorm() > 0.0 ? depthBehind(a, bInA[0], unitB) : kInfinity;
    const double bBehindA =
        normalA.squaredNorm() > 0.0 ? depthBehind(bInA, a[0], unitA) : kInfinity;
    if (aBehindB <= bBehindA && aBehindB < kInfinity)
    {
        // A pokes through B's face: B's outward normal points from B to A, so A -> B is its
        // opposite.
        contact.normal = -(poseA.linear() * unitB);
        contact.penetrationDepth = aBehindB;
    }
    else if (bBehindA < kInfinity)
    {
        contact.normal = poseA.linear() * unitA;
        contact.penetrationDepth = bBehindA;
    }
    return contact;
}

struct DistanceSearch
{
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d onA = Eigen::Vector3d::Zero();
    Eigen::Vector3d onB = Eigen::Vector3d::Zero(); // both in A's frame
};

/// Branch and bound over box pairs, nearer pairs first. Stops as soon as a pair closer than or
/// at `stopAt` is found; ignores pairs farther than `cutoff`.
DistanceSearch searchDistance(const ObbTree& ta, const ObbTree& tb, const Relative& rel,
                              double stopAt, double cutoff)
{
    DistanceSearch search;
    search.best = cutoff;
    const Relative inverse = rel.inverse();
    // Best first: the pair with the smallest lower bound is expanded next, so no pair whose
    // bound exceeds the answer is ever expanded (depth first expands about 1.6 times as many).
    // The nearer child goes on without the heap when it would be popped next anyway, and the
    // first descent goes straight down to one leaf pair so that pruning starts from a finite
    // distance.
    std::vector<NodePair> heap;
    heap.reserve(512);
    auto nearerOnTop = [](const NodePair& x, const NodePair& y)
    { return x.lowerBound > y.lowerBound; };
    bool found = false;
    auto pruned = [&](double lowerBound)
    { return lowerBound > search.best || (found && lowerBound >= search.best); };
    auto push = [&](const NodePair& pair)
    {
        heap.push_back(pair);
        std::push_heap(heap.begin(), heap.end(), nearerOnTop);
    };
    NodePair current{0, 0,
                     nodeDistanceLowerBound(ta.nodes[0],
                                            MovedNode(tb.nodes[0], rel.rotation, rel.translation),
                                            std::numeric_limits<double>::infinity())};
    bool firstDescent = true;
    if (pruned(current.lowerBound))
        return {};
    for (;;)
    {
        const ObbNode& a = ta.nodes[current.a];
        const ObbNode& b = tb.nodes[current.b];
        if (a.isLeaf() && b.isLeaf())
        {
            firstDescent = false;
            const ObbTree::Triangle bInA = rel.apply(tb.triangles[b.triangle]);
            Eigen::Vector3d onA, onB;
            const double d =
                triangleDistance(ta.triangles[a.triangle].data(), bInA.data(), onA, onB);
            if (d < search.best || (!found && d <= search.best))
            {
                found = true;
                search.best = d;
                search.onA = onA;
                search.onB = onB;
                if (d <= stopAt)
                    break;
            }
        }
        else
        {
            NodePair first, second;
            if (descendA(a, b))
            {
                const MovedNode fixed(b, rel.rotation, rel.translation);
                first = {a.firstChild, current.b,
                         nodeDistanceLowerBound(ta.nodes[a.firstChild], fixed, search.best)};
                second = {a.firstChild + 1, current.b,
                          nodeDistanceLowerBound(ta.nodes[a.firstChild + 1], fixed, search.best)};
            }
            else
            {
                const MovedNode fixed(a, inverse.rotation, inverse.translation);
                first = {current.a, b.firstChild,
                         nodeDistanceLowerBound(tb.nodes[b.firstChild], fixed, search.best)};
                second = {current.a, b.firstChild + 1,
                          nodeDistanceLowerBound(tb.nodes[b.firstChild + 1], fixed, search.best)};
            }
            if (first.lowerBound > second.lowerBound)
                std::swap(first, second);
            if (!pruned(second.lowerBound))
                push(second);
            if (!pruned(first.lowerBound))
            {
                if (firstDescent || heap.empty() || first.lowerBound <= heap.front().lowerBound)
                {
                    current = first;
                    continue;
                }
                push(first);
            }
        }
        firstDescent = false;
        if (heap.empty())
            break;
        std::pop_heap(heap.begin(), heap.end(), nearerOnTop);
        current = heap.back();
        heap.pop_back();
        if (pruned(current.lowerBound))
            break; // every pair left is at least as far
    }
    if (!found)
        search.best = std::numeric_limits<double>::infinity();
    return search;
}

/// Depth-first overlap traversal: calls `onHit(triangle of A, triangle of B in A's frame)` for
/// each intersecting leaf pair until it returns false. A pair is tested when it is popped, so
/// that siblings of the first colliding pair are never tested.
template <class OnHit>
void forEachIntersectingPair(const ObbTree& ta, const ObbTree& tb, const Relative& rel,
                             OnHit&& onHit)
{
    PairStack stack;
    stack.push({0, 0, 0.0});
    while (!stack.empty())
    {
        const NodePair pair = stack.pop();
        const ObbNode& na = ta.nodes[pair.a];
        const ObbNode& nb = tb.nodes[pair.b];
        if (!boxesOverlap(na, MovedNode(nb, rel.rotation, rel.translation)))
            continue;
        if (na.isLeaf() && nb.isLeaf())
        {
            const ObbTree::Triangle bInA = rel.apply(tb.triangles[nb.triangle]);
            const ObbTree::Triangle& triangleA = ta.triangles[na.triangle];
            if (trianglesIntersect(triangleA.data(), bInA.data()) && !onHit(triangleA, bInA))
                return;
            continue;
        }
        if (descendA(na, nb))
        {
            stack.push({na.firstChild + 1, pair.b, 0.0});
            stack.push({na.firstChild, pair.b, 0.0});
        }
        else
        {
            stack.push({pair.a, nb.firstChild + 1, 0.0});
            stack.push({pair.a, nb.firstChild, 0.0});
        }
    }
}

} // namespace

std::shared_ptr<const CollisionModel> PqpBackend::doCreateModel(const geometry::TriMesh& mesh) const
{
    return std::make_shared<const ObbTree>(pqp::buildObbTree(mesh));
}

CollisionResult PqpBackend::doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                                      const CollisionModel& b, const Eigen::Isometry3d& poseB,
                                      const CollisionRequest& request) const
{
    const ObbTree& ta = asTree(a);
    const ObbTree& tb = asTree(b);
    CollisionResult result;
    if (ta.nodes.empty() || tb.nodes.empty())
        return result;
    const Relative rel(poseA, poseB);

    if (request.securityMargin > 0.0)
    {
        const DistanceSearch search =
            searchDistance(ta, tb, rel, request.securityMargin, request.securityMargin);
        result.collision = search.best <= request.securityMargin;
        if (result.collision && request.computeContacts && request.maxContacts > 0)
        {
            Contact contact;
            contact.position = poseA * (0.5 * (search.onA + search.onB));
            const Eigen::Vector3d direction = search.onB - search.onA;
            if (direction.squaredNorm() > 0.0)
                contact.normal = poseA.linear() * direction.normalized();
            contact.penetrationDepth = request.securityMargin - search.best;
            result.contacts.push_back(contact);
        }
        return result;
    }

    const std::size_t wanted = std::max<std::size_t>(request.maxContacts, 1);
    std::size_t found = 0;
    forEachIntersectingPair(ta, tb, rel,
                            [&](const ObbTree::Triangle& triangleA, const ObbTree::Triangle& bInA)
                            {
                                result.collision = true;
                                if (request.computeContacts)
                                    result.contacts.push_back(contactOf(triangleA, bInA, poseA));
                                return ++found < wanted;
                            });
    return result;
}

DistanceResult PqpBackend::doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                                      const CollisionModel& b, const Eigen::Isometry3d& poseB,
                                      const DistanceRequest& request) const
{
    const ObbTree& ta = asTree(a);
    const ObbTree& tb = asTree(b);
    DistanceResult result;
    if (ta.nodes.empty() || tb.nodes.empty())
        return result;
    const Relative rel(poseA, poseB);
    const double cutoff = std::isnan(request.upperBound) ? std::numeric_limits<double>::infinity()
                                                         : request.upperBound;
    // Overlapping meshes are at distance 0. The overlap traversal (separating axis tests) finds
    // a common point far sooner than the distance search, whose bounds are all 0 around the
    // overlap; on separated meshes it stops near the roots. A pair the overlap test calls
    // touching may still be a rounding error apart: the closest such pair caps the search.
    DistanceSearch touching;
    forEachIntersectingPair(ta, tb, rel,
                            [&](const ObbTree::Triangle& triangleA, const ObbTree::Triangle& bInA)
                            {
                                Eigen::Vector3d onA, onB;
                                const double d =
                                    triangleDistance(triangleA.data(), bInA.data(), onA, onB);
                                if (d < touching.best)
                                    touching = {d, onA, onB};
                                return d > 0.0;
                            });
    DistanceSearch search = touching;
    if (touching.best > 0.0)
    {
        const DistanceSearch searched =
            searchDistance(ta, tb, rel, 0.0, std::min(cutoff, touching.best));
        if (searched.best <= touching.best)
            search = searched;
    }
    result.distance = search.best;
    result.pointOnA = poseA * search.onA;
    result.pointOnB = poseA * search.onB;
    return result;
}

namespace pqp
{

std::size_t treeNodeCount(const CollisionModel& model)
{
    return asTree(model).nodes.size();
}

NodeBoundCheck checkNodeDistanceLowerBound(const CollisionModel& a, std::size_t nodeA,
                                           const CollisionModel& b, std::size_t nodeB,
                                           const Eigen::Isometry3d& bInA)
{
    const ObbTree& ta = asTree(a);
    const ObbTree& tb = asTree(b);
    if (nodeA >= ta.nodes.size() || nodeB >= tb.nodes.size())
        throw simox::Exception(
            "pqp::checkNodeDistanceLowerBound: node index out of range (trees of " +
            std::to_string(ta.nodes.size()) + " and " + std::to_string(tb.nodes.size()) +
            " nodes)");
    const Relative rel(Eigen::Isometry3d::Identity(), bInA);
    auto trianglesUnder = [](const ObbTree& tree, std::size_t root)
    {
        std::vector<std::int32_t> found;
        std::vector<std::size_t> open{root};
        while (!open.empty())
        {
            const ObbNode& node = tree.nodes[open.back()];
            open.pop_back();
            if (node.isLeaf())
            {
                found.push_back(node.triangle);
                continue;
            }
            open.push_back(static_cast<std::size_t>(node.firstChild));
            open.push_back(static_cast<std::size_t>(node.firstChild) + 1);
        }
        return found;
    };
    NodeBoundCheck check;
    check.lowerBound = nodeDistanceLowerBound(
        ta.nodes[nodeA], MovedNode(tb.nodes[nodeB], rel.rotation, rel.translation),
        std::numeric_limits<double>::infinity());
    check.exact = std::numeric_limits<double>::infinity();
    for (std::int32_t i : trianglesUnder(ta, nodeA))
        for (std::int32_t j : trianglesUnder(tb, nodeB))
        {
            const ObbTree::Triangle bTriangle = rel.apply(tb.triangles[j]);
            Eigen::Vector3d onA, onB;
            check.exact = std::min(
                check.exact, triangleDistance(ta.triangles[i].data(), bTriangle.data(), onA, onB));
        }
    return check;
}

} // namespace pqp

} // namespace simox::collision
