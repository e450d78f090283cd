#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/IK/SupportPolygon.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <limits>
#include <simox/collision/plane_contacts.hpp>
#include <simox/math/pose.hpp>

namespace VirtualRobot
{

SupportPolygon::SupportPolygon(std::vector<CollisionModelPtr> contactModels)
    : models_(std::move(contactModels)), floor_(MathTools::getFloorPlane())
{
    models_.erase(std::remove(models_.begin(), models_.end(), nullptr), models_.end());
    THROW_VR_EXCEPTION_IF(models_.empty(), "SupportPolygon: no contact (collision) models given");
}

SupportPolygon::SupportPolygon(const SceneObjectSetPtr& contactModels)
    : SupportPolygon(contactModels ? contactModels->getCollisionModels()
                                   : std::vector<CollisionModelPtr>{})
{
}

SupportPolygon::SupportPolygon(const RobotNodeSetPtr& contactModels)
    : SupportPolygon(contactModels ? contactModels->getCollisionModels()
                                   : std::vector<CollisionModelPtr>{})
{
}

MathTools::ConvexHull2DPtr SupportPolygon::updateSupportPolygon(float maxFloorDist)
{
    // Vertices against the floor plane: no collision backend (and no global checker) needed.
    contacts_.clear();
    for (const CollisionModelPtr& model : models_)
        for (const simox::collision::Contact& c : simox::collision::planeContacts(
                 *model->getTriMeshModel(), simox::math::fromMatrix4f(model->getGlobalPose()),
                 floor_.p.cast<double>(), floor_.n.cast<double>().normalized(), maxFloorDist))
        {
            MathTools::ContactPoint contact;
            contact.p = c.position.cast<float>();
            contact.n = floor_.n;
            contacts_.push_back(contact);
        }
    contacts2D_.clear();
    contacts2D_.reserve(contacts_.size());
    for (const MathTools::ContactPoint& c : contacts_)
        contacts2D_.push_back(MathTools::projectPointToPlane2D(c.p, floor_));
    std::sort(contacts2D_.begin(), contacts2D_.end(),
              [](const Eigen::Vector2f& a, const Eigen::Vector2f& b)
              { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    hull_ = contacts2D_.size() >= 3 ? MathTools::createConvexHull2D(contacts2D_) : nullptr;
    return hull_;
}

bool SupportPolygon::isStable(const Eigen::Vector2f& com2D) const
{
    return hull_ && MathTools::isInside(com2D, hull_);
}

float SupportPolygon::getStabilityIndex(const Eigen::Vector2f& com2D) const
{
    if (!isStable(com2D) || hull_->segments.empty())
        return 0.0f;
    const Eigen::Vector2f centre = MathTools::getConvexHullCenter(hull_);
    float minCoM = std::numeric_limits<float>::max();
    float minCentre = std::numeric_limits<float>::max();
    for (const MathTools::Segment2D& s : hull_->segments)
    {
        minCoM = std::min(minCoM, MathTools::distanceToSegmentLine(com2D, *hull_, s));
        minCentre = std::min(minCentre, MathTools::distanceToSegmentLine(centre, *hull_, s));
    }
    if (minCentre <= 0.0f)
        return 0.0f;
    return std::min(1.0f, minCoM / minCentre);
}

float SupportPolygon::getStabilityIndex(const RobotNodeSetPtr& rns, bool update)
{
    THROW_VR_EXCEPTION_IF(!rns, "SupportPolygon::getStabilityIndex: the node set is null");
    if (update)
        updateSupportPolygon();
    return getStabilityIndex(MathTools::projectPointToPlane2D(rns->getCoM(), floor_));
}

} // namespace VirtualRobot
