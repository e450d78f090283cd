#include "grasp_planning_session.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include <simox/core/exception.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/grasping/surface_normal_approach.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace simox::viewer
{

std::string GraspPlanOutcome::summary() const
{
    if (!ran)
        return "grasp planning: " + error;
    std::ostringstream out;
    out << stats.valid << " of " << wanted << " grasps in " << std::lround(stats.wallMs) << " ms ("
        << stats.generated << " attempts";
    if (cancelled)
        out << ", stopped";
    else if (stats.timedOut)
        out << ", time limit reached";
    out << ")";
    return out.str();
}

GraspPlanningSession::GraspPlanningSession(VirtualRobot::RobotPtr robot,
                                           const std::string& endEffector,
                                           VirtualRobot::SceneObjectPtr object,
                                           const plugin::Config& config)
    : robot_(std::move(robot)), object_(std::move(object)), endEffector_(endEffector)
{
    SIMOX_THROW_IF(!robot_, "grasp planning: expected a robot, got none");
    SIMOX_THROW_IF(!object_, "grasp planning: expected an object, got none");
    const VirtualRobot::CollisionModelPtr model = object_->getCollisionModel();
    SIMOX_THROW_IF(!model || !model->getTriMeshModel() || model->getTriMeshModel()->triangles.empty(),
                   "grasp planning: the object '" + object_->getName() +
                       "' has no collision model with triangles");
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    const std::string measure = config.backend("grasp-quality");
    if (!registry.contains("grasp-quality", measure))
    {
        std::string names;
        for (const std::string& n : registry.names("grasp-quality"))
            names += (names.empty() ? "" : ", ") + n;
        throw simox::Exception("grasp planning: expected a grasp-quality measure among " + names +
                               ", got '" + measure + "'");
    }
    quality_ = plugin::createSelected<grasping::GraspQualityMeasure>(registry, config);
    const VirtualRobot::CollisionCheckerPtr checker = VirtualRobot::CollisionChecker::fromConfig(config);
    // Throws for an unknown end effector, naming the known ones.
    hand_ = std::make_shared<const grasping::HandWorld>(
        robot_->modelPtr(), endEffector_, checker->getBackend(),
        std::vector<grasping::HandTarget>{{object_->getName(), model->getTriMeshModel(),
                                           math::fromMatrix4f(object_->getGlobalPose())}});
    graspObject_ = std::make_shared<const grasping::GraspObject>(model->getTriMeshModel(),
                                                                 object_->getName());
}

std::vector<std::string> GraspPlanningSession::preshapes() const
{
    std::vector<std::string> names;
    for (const model::ConfigurationSpec& p : hand_->endEffector().preshapes)
        names.push_back(p.name);
    return names;
}

std::string GraspPlanningSession::qualityMeasure() const
{
    return quality_->name();
}

double GraspPlanningSession::mu() const
{
    return quality_->hasParam("mu") ? std::get<double>(quality_->param("mu")) : 0.0;
}

GraspPlanOutcome GraspPlanningSession::plan(
    const GraspPlanSettings& settings, const model::RobotData& start, const std::atomic<bool>* cancel,
    std::function<void(const grasping::GraspPlannerStatistics&)> progress)
{
    GraspPlanOutcome outcome;
    outcome.wanted = settings.count;
    if (settings.count == 0)
        outcome.error = "expected a grasp count > 0, got 0";
    else if (!(settings.timeLimitSeconds > 0.0) || !std::isfinite(settings.timeLimitSeconds))
        outcome.error = "expected a time limit > 0 s, got " + std::to_string(settings.timeLimitSeconds);
    else if (settings.threads == 0)
        outcome.error = "expected at least one thread, got 0";
    else if (!settings.preshape.empty())
    {
        const std::vector<std::string> known = preshapes();
        if (std::find(known.begin(), known.end(), settings.preshape) == known.end())
        {
            std::string names;
            for (const std::string& n : known)
                names += (names.empty() ? "'" : ", '") + n + "'";
            outcome.error = "end effector '" + endEffector_ + "': expected a preshape among " +
                            (names.empty() ? std::string("(none)") : names) + ", got '" +
                            settings.preshape + "'";
        }
    }
    if (!outcome.error.empty())
        return outcome;

    grasping::SurfaceNormalApproachSettings approachSettings;
    approachSettings.preshape = settings.preshape;
    grasping::GraspPlannerSettings plannerSettings;
    plannerSettings.minQuality = settings.minQuality;
    const grasping::GraspPlanner planner(grasping::SurfaceNormalApproach(hand_, approachSettings),
                                         graspObject_, quality_, plannerSettings);
    grasping::GraspPlanRequest request;
    request.grasps = settings.count;
    request.timeoutSeconds = settings.timeLimitSeconds;
    request.seed = settings.seed;
    request.threads = settings.threads;
    request.progress = [&](const grasping::GraspPlannerStatistics& stats)
    {
        if (progress)
            progress(stats);
        return !(cancel && cancel->load());
    };
    grasping::GraspPlanResult result = planner.plan(request, start);
    outcome.ran = true;
    outcome.stats = result.stats;
    outcome.cancelled = cancel && cancel->load();
    grasps_ = std::move(result.grasps);
    return outcome;
}

const grasping::Grasp& GraspPlanningSession::at(std::size_t index) const
{
    SIMOX_THROW_IF(index >= grasps_.size(), "grasp planning: expected a grasp index below " +
                                                std::to_string(grasps_.size()) + ", got " +
                                                std::to_string(index));
    return grasps_[index];
}

void GraspPlanningSession::showGrasp(std::size_t index) const
{
    const grasping::Grasp& grasp = at(index);
    const model::RobotModel& model = hand_->model();
    model::RobotData data = robot_->data();
    for (const auto& [name, value] : grasp.configuration)
    {
        const model::NodeIndex node = model.findNode(name);
        if (node != model::kNoIndex)
            model::setJointValue(model, data, node, value);
    }
    const grasping::SurfaceNormalApproach approach(hand_);
    approach.placeNode(data, hand_->endEffector().tcp,
                       grasp.tcpPose(math::fromMatrix4f(object_->getGlobalPose())));
    robot_->data() = data;
}

std::string GraspPlanningSession::describe(std::size_t index) const
{
    const grasping::Grasp& grasp = at(index);
    std::ostringstream out;
    out << grasp.name << " (" << index + 1 << " of " << grasps_.size() << "): quality "
        << std::fixed << std::setprecision(4) << grasp.quality << ", "
        << (grasp.forceClosure ? "force closure" : "no force closure") << ", "
        << grasp.contacts.size() << (grasp.contacts.size() == 1 ? " contact" : " contacts");
    return out.str();
}

void GraspPlanningSession::drawGrasp(std::size_t index, visualization::DrawList& list) const
{
    const grasping::Grasp& grasp = at(index);
    const Pose objectPose = math::fromMatrix4f(object_->getGlobalPose());
    std::vector<VirtualRobot::EndEffector::ContactInfo> contacts;
    for (const grasping::GraspContact& c : grasp.contacts)
    {
        VirtualRobot::EndEffector::ContactInfo info;
        info.contactPointObstacleGlobal = (objectPose * c.position).cast<float>();
        // The finger pushes into the object, against the outward normal.
        info.approachDirectionGlobal = (-(objectPose.linear() * c.normal)).cast<float>();
        contacts.push_back(info);
    }
    visualization::addContacts(list, contacts);
    visualization::addFrictionCones(list, contacts, mu());
}

} // namespace simox::viewer
