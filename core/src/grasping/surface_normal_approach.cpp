#include <simox/core/exception.hpp>
#include <simox/grasping/close_actors.hpp>
#include <simox/grasping/outward_normals.hpp>
#include <simox/grasping/surface_normal_approach.hpp>
#include <simox/model/kinematics.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace simox::grasping
{

SurfaceNormalApproach::SurfaceNormalApproach(HandWorldPtr hand, SurfaceNormalApproachSettings settings)
    : hand_(std::move(hand)), settings_(std::move(settings))
{
    SIMOX_THROW_IF(!hand_, "surface normal approach: expected a hand world, got null");
    SIMOX_THROW_IF(hand_->numberOfTargets() == 0,
                   "surface normal approach: expected a hand world with the object as target 0, "
                   "got no targets");
    SIMOX_THROW_IF(!(settings_.backOffStep > 0.0) || settings_.maxBackOffSteps < 1,
                   "surface normal approach: expected a back-off step > 0 and at least one step");
    const model::RobotModel& model = hand_->model();
    const model::EndEffectorSpec& eef = hand_->endEffector();
    tcp_ = eef.tcp;
    gcp_ = eef.gcp != model::kNoIndex ? eef.gcp : eef.tcp;
    if (!settings_.preshape.empty())
    {
        const model::ConfigurationSpec* preshape = nullptr;
        std::string names;
        for (const model::ConfigurationSpec& p : eef.preshapes)
        {
            names += (names.empty() ? "'" : ", '") + p.name + "'";
            if (p.name == settings_.preshape)
                preshape = &p;
        }
        SIMOX_THROW_IF(!preshape, "end effector '" + eef.name + "': expected a preshape named one of " +
                                      (names.empty() ? std::string("(none)") : names) + ", got '" +
                                      settings_.preshape + "'");
        if (!preshape->tcp.empty())
        {
            tcp_ = model.findNode(preshape->tcp);
            SIMOX_THROW_IF(tcp_ == model::kNoIndex, "preshape '" + preshape->name +
                                                        "': its TCP '" + preshape->tcp +
                                                        "' is not a node of the robot");
        }
        std::vector<double> values;
        for (const auto& [name, value] : preshape->values)
        {
            const model::NodeIndex node = model.findNode(name);
            SIMOX_THROW_IF(node == model::kNoIndex, "preshape '" + preshape->name + "': node '" +
                                                        name + "' is not a node of the robot");
            preshapeNodes_.push_back(node);
            values.push_back(value);
        }
        preshapeValues_ = Eigen::Map<const Eigen::VectorXd>(values.data(),
                                                             static_cast<Eigen::Index>(values.size()));
    }
    // Face areas for the area-weighted choice.
    const geometry::TriMesh& mesh = *hand_->target(0).mesh;
    faceNormals_ = outwardFaceNormals(mesh);
    double total = 0.0;
    for (const geometry::TriMesh::Triangle& t : mesh.triangles)
    {
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
        const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
        const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
        total += 0.5 * (b - a).cross(c - a).norm();
        faceAreaCumulative_.push_back(total);
    }
}

void SurfaceNormalApproach::openHand(model::RobotData& data) const
{
    if (settings_.preshape.empty())
        openActorsToLimits(hand_->model(), hand_->endEffector(), data);
    else
        model::setJointValues(hand_->model(), data, preshapeNodes_, preshapeValues_);
}

void SurfaceNormalApproach::placeNode(model::RobotData& data, model::NodeIndex node,
                                      const Pose& pose) const
{
    // node = base * rest, so the base that puts node at pose is pose * rest^-1. The rotation is
    // made orthonormal again: placing a hand 1000 times in a row (backing off) compounds the
    // rounding of every product, and the rigid inverses here would amplify it without bound.
    const Pose rest = data.basePose.inverse(Eigen::Isometry) * data.globalPose(node);
    Pose base = pose * rest.inverse(Eigen::Isometry);
    base.linear() = Eigen::Quaterniond(base.linear()).normalized().toRotationMatrix();
    model::setBasePose(hand_->model(), data, base);
}

bool SurfaceNormalApproach::touchesObject(const model::RobotData& data,
                                          collision::WorldScratch& scratch) const
{
    return hand_->world().inCollision(data, &hand_->handAgainstTargets(), scratch);
}

Approach SurfaceNormalApproach::approachAt(model::RobotData& data, const Eigen::Vector3d& surfacePoint,
                                           const Eigen::Vector3d& normal, double angle,
                                           collision::WorldScratch& scratch) const
{
    Approach approach;
    approach.surfacePoint = surfacePoint;
    approach.normal = normal.normalized();
    // GCP z into the object, x and y turned by `angle` about it.
    const Eigen::Vector3d z = -approach.normal;
    const Eigen::Vector3d helper =
        std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d x0 = z.cross(helper).normalized();
    const Eigen::Vector3d y0 = z.cross(x0);
    const Eigen::Vector3d x = std::cos(angle) * x0 + std::sin(angle) * y0;
    Pose gcpPose = Pose::Identity();
    gcpPose.linear().col(0) = x;
    gcpPose.linear().col(1) = z.cross(x);
    gcpPose.linear().col(2) = z;
    openHand(data);
    for (int step = 0; step < settings_.maxBackOffSteps; ++step)
    {
        gcpPose.translation() = surfacePoint + approach.normal * (step * settings_.backOffStep);
        placeNode(data, gcp_, gcpPose);
        if (!touchesObject(data, scratch))
        {
            approach.found = true;
            approach.gcpPose = gcpPose;
            return approach;
        }
    }
    return approach;
}

Approach SurfaceNormalApproach::sample(model::RobotData& data, std::mt19937_64& random,
                                       collision::WorldScratch& scratch) const
{
    const HandTarget& object = hand_->target(0);
    const geometry::TriMesh& mesh = *object.mesh;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t face = 0;
    if (settings_.useFaceAreaDistribution && faceAreaCumulative_.back() > 0.0)
    {
        const double at = unit(random) * faceAreaCumulative_.back();
        face = static_cast<std::size_t>(
            std::upper_bound(faceAreaCumulative_.begin(), faceAreaCumulative_.end(), at) -
            faceAreaCumulative_.begin());
        face = std::min(face, mesh.triangles.size() - 1);
    }
    else
        face = std::uniform_int_distribution<std::size_t>(0, mesh.triangles.size() - 1)(random);
    const geometry::TriMesh::Triangle& t = mesh.triangles[face];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    // A uniform point of the triangle.
    const double r1 = std::sqrt(unit(random)), r2 = unit(random);
    const Eigen::Vector3d local = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;
    const Eigen::Vector3d& localNormal = faceNormals_[face];
    const double angle = 2.0 * M_PI * unit(random);
    const double retreat = settings_.maxRetreatDistance > 0.0 ? unit(random) * settings_.maxRetreatDistance : 0.0;
    if (localNormal.isZero())
        return {}; // a degenerate face: no normal to approach along
    Approach approach = approachAt(data, object.pose * local, object.pose.linear() * localNormal,
                                   angle, scratch);
    if (approach.found && retreat > 0.0)
    {
        Pose further = approach.gcpPose;
        further.translation() += approach.normal * retreat;
        placeNode(data, gcp_, further);
        if (touchesObject(data, scratch))
            placeNode(data, gcp_, approach.gcpPose);
        else
            approach.gcpPose = further;
    }
    return approach;
}

} // namespace simox::grasping
