#pragma once

#include <Eigen/Core>
#include <VirtualRobot/MathTools.h>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <vector>

namespace VirtualRobot
{

/// The support polygon of contact models (typically the feet) on the floor z = 0 (manual 3.2.9;
/// spec/simox-algorithms.md 1.8): the 2D convex hull of the (x, y) projections of every mesh
/// vertex within maxFloorDist of the floor, the contacts found by CollisionChecker::getContacts.
class SIMOX_FACADE_EXPORT SupportPolygon
{
  public:
    /// The collision models of the set's objects.
    explicit SupportPolygon(const SceneObjectSetPtr& contactModels);
    /// The collision models of the set's nodes (for example the feet).
    explicit SupportPolygon(const RobotNodeSetPtr& contactModels);
    explicit SupportPolygon(std::vector<CollisionModelPtr> contactModels);

    /// Recomputes the contacts and the hull (mm); returns the hull, null with fewer than 3
    /// non-collinear contacts.
    MathTools::ConvexHull2DPtr updateSupportPolygon(float maxFloorDist = 5.0f);
    /// The hull of the last update (null before the first one or without a polygon).
    MathTools::ConvexHull2DPtr getSupportPolygon2D() const { return hull_; }
    /// The contacts of the last update (global, mm) and their (x, y) projections.
    const std::vector<MathTools::ContactPoint>& getContacts() const { return contacts_; }
    const std::vector<Eigen::Vector2f>& getContacts2D() const { return contacts2D_; }

    /// True when `com2D` lies inside (or on the border of) the polygon of the last update.
    bool isStable(const Eigen::Vector2f& com2D) const;
    /// 0 without a polygon or with the CoM of `rns` outside it; otherwise the smallest distance
    /// of the CoM to an edge line over the smallest distance of the hull centre to an edge line,
    /// capped at 1. `update`: recompute the polygon first (maxFloorDist 5 mm).
    float getStabilityIndex(const RobotNodeSetPtr& rns, bool update = true);
    /// The same for a projected CoM.
    float getStabilityIndex(const Eigen::Vector2f& com2D) const;

    const std::vector<CollisionModelPtr>& getContactModels() const { return models_; }
    const MathTools::Plane& getFloor() const { return floor_; }

  protected:
    std::vector<CollisionModelPtr> models_;
    MathTools::Plane floor_;
    std::vector<MathTools::ContactPoint> contacts_;
    std::vector<Eigen::Vector2f> contacts2D_;
    MathTools::ConvexHull2DPtr hull_;
};

using SupportPolygonPtr = std::shared_ptr<SupportPolygon>;

} // namespace VirtualRobot
