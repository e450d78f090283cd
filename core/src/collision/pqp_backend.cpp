#include "obb_tree.hpp"
#include <simox/collision/rss_distance.hpp>

#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <simox/collision/pqp_backend.hpp>
#include <simox/collision/triangle_tests.hpp>
#include <vector>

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
        throw VirtualRobot::VirtualRobotException(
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
        : node(&n), center(rotation * n.center + translation),
          rssCenter(rotation * n.rssCenter + translation)
    {
        // Column by column: matrix-vector products of fixed size inline fully.
        for (int j = 0; j < 3; ++j)
            axes.col(j) = rotation * n.axes.col(j);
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
/// direction between the two points is a further bound, close to exact.
double nodeDistanceLowerBound(const ObbNode& x, const MovedNode& y, double enough)
{
    const ObbNode& b = *y.node;
    const Eigen::Vector3d& ea = x.halfExtents;
    const Eigen::Vector3d& eb = b.halfExtents;
    const Eigen::Vector3d offset = y.center - x.center;
    pqp::RectanglePair rss;
    Eigen::Matrix3d& r = rss.r;
    Eigen::Matrix3d absR;
    Eigen::Vector3d t;
    double gap = 0.0;
    for (int i = 0; i < 3; ++i)
    {
        t[i] = x.axes.col(i).dot(offset);
        for (int j = 0; j < 3; ++j)
            r(i, j) = x.axes.col(i).dot(y.axes.col(j));
        absR.row(i) = r.row(i).cwiseAbs().array() + 1e-12;
        gap = std::max(gap, std::abs(t[i]) - ea[i] - eb.dot(absR.row(i)));
        if (gap >= enough)
            return gap;
    }
    for (int j = 0; j < 3; ++j)
        gap = std::max(gap, std::abs(t.dot(r.col(j))) - ea.dot(absR.col(j)) - eb[j]);
    if (gap >= enough)
        return gap;
    const Eigen::Vector3d rssOffset = y.rssCenter - x.rssCenter;
    for (int i = 0; i < 3; ++i)
        rss.t[i] = x.axes.col(i).dot(rssOffset);
    rss.halfA = x.rssHalf;
    rss.halfB = b.rssHalf;
    gap = std::max(gap, pqp::rectangleDistanceLowerBound(rss) - x.rssRadius - b.rssRadius);
    if (gap >= enough)
        return gap;
    auto clampToA = [&](const Eigen::Vector3d& p) { return p.cwiseMax(-ea).cwiseMin(ea); };
    auto closestOnB = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d
    {
        const Eigen::Vector3d local = (r.transpose() * (p - t)).cwiseMax(-eb).cwiseMin(eb);
        return t + r * local;
    };
    Eigen::Vector3d onA = clampToA(t);
    Eigen::Vector3d onB = closestOnB(onA);
    onA = clampToA(onB); // a second round: more rounds cost more than they prune
    onB = closestOnB(onA);
    Eigen::Vector3d direction = onB - onA;
    const double length = direction.norm();
    if (length > 0.0)
    {
        direction /= length;
        const double minB = direction.dot(t) - (r.transpose() * direction).cwiseAbs().dot(eb);
        const double maxA = direction.cwiseAbs().dot(ea);
        gap = std::max(gap, minB - maxA);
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
    PairStack stack;
    const Relative inverse = rel.inverse();
    stack.push(
        {0, 0,
         nodeDistanceLowerBound(ta.nodes[0], MovedNode(tb.nodes[0], rel.rotation, rel.translation),
                                std::numeric_limits<double>::infinity())});
    bool found = false;
    while (!stack.empty())
    {
        const NodePair pair = stack.pop();
        if (pair.lowerBound > search.best || (found && pair.lowerBound >= search.best))
            continue;
        const ObbNode& a = ta.nodes[pair.a];
        const ObbNode& b = tb.nodes[pair.b];
        if (a.isLeaf() && b.isLeaf())
        {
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
            continue;
        }
        NodePair first, second;
        if (descendA(a, b))
        {
            const MovedNode fixed(b, rel.rotation, rel.translation);
            first = {a.firstChild, pair.b,
                     nodeDistanceLowerBound(ta.nodes[a.firstChild], fixed, search.best)};
            second = {a.firstChild + 1, pair.b,
                      nodeDistanceLowerBound(ta.nodes[a.firstChild + 1], fixed, search.best)};
        }
        else
        {
            const MovedNode fixed(a, inverse.rotation, inverse.translation);
            first = {pair.a, b.firstChild,
                     nodeDistanceLowerBound(tb.nodes[b.firstChild], fixed, search.best)};
            second = {pair.a, b.firstChild + 1,
                      nodeDistanceLowerBound(tb.nodes[b.firstChild + 1], fixed, search.best)};
        }
        if (first.lowerBound > second.lowerBound)
            std::swap(first, second);
        // The nearer pair goes on top so that it is explored first and tightens the bound.
        if (second.lowerBound <= search.best)
            stack.push(second);
        if (first.lowerBound <= search.best)
            stack.push(first);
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

} // namespace simox::collision
