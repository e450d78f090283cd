#include <VirtualRobot/Visualization/SceneDrawing.h>

#include <simox/core/exception.hpp>

#include <cmath>

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/math/pose.hpp>

namespace simox::visualization
{

namespace
{

Eigen::Isometry3d toIsometry(const Eigen::Matrix4f& m)
{
    return simox::math::fromMatrix4f(m);
}

void addObjectMesh(DrawList& list, const VirtualRobot::SceneObject& object,
                   const DrawOptions& options, const std::string& name)
{
    if (const VirtualRobot::VisualizationNodePtr node = object.getVisualization(options.mode))
        addMesh(list, node->getTriMeshModel(), toIsometry(node->getGlobalPose()), options.mode,
                name);
}

} // namespace

void addRobot(DrawList& list, const VirtualRobot::Robot& robot, const DrawOptions& options)
{
    addRobot(list, robot.model(), robot.data(), options, robot.getName());
}

void addSceneObject(DrawList& list, const VirtualRobot::SceneObject& object,
                    const DrawOptions& options)
{
    addObjectMesh(list, object, options, object.getName());
}

void addScene(DrawList& list, const VirtualRobot::Scene& scene, const DrawOptions& options)
{
    for (const VirtualRobot::RobotPtr& robot : scene.getRobots())
        addRobot(list, *robot, options);
    for (const VirtualRobot::ObstaclePtr& obstacle : scene.getObstacles())
        addSceneObject(list, *obstacle, options);
    for (const VirtualRobot::ManipulationObjectPtr& object : scene.getManipulationObjects())
        addSceneObject(list, *object, options);
}

void addGraspFrames(DrawList& list, const VirtualRobot::GraspSet& grasps,
                    const Eigen::Matrix4f& objectPose, double frameLength)
{
    for (const VirtualRobot::GraspPtr& grasp : grasps.getGrasps())
    {
        FrameItem frame;
        frame.pose = toIsometry(grasp->getTcpPoseGlobal(objectPose));
        frame.length = frameLength;
        frame.label = grasp->getName();
        list.frames.push_back(std::move(frame));
    }
}

void addHandAtGrasp(DrawList& list, const VirtualRobot::EndEffector& eef,
                    const VirtualRobot::Grasp& grasp, const Eigen::Matrix4f& objectPose,
                    const DrawOptions& options)
{
    const VirtualRobot::RobotPtr robot = eef.getRobot();
    if (!robot)
        throw VirtualRobot::VirtualRobotException("addHandAtGrasp: end effector '" + eef.getName() +
                                                  "' has no robot");
    const VirtualRobot::RobotPtr hand = robot->clone();
    const VirtualRobot::EndEffectorPtr handEef = hand->getEndEffector(eef.getName());
    if (!grasp.getPreshapeName().empty() && handEef->getPreshape(grasp.getPreshapeName()))
        handEef->setPreshape(grasp.getPreshapeName());
    if (!grasp.getConfiguration().empty())
        hand->setJointValues(grasp.getConfiguration());
    // Move the whole clone so that its TCP lands on the grasp's TCP pose.
    const Eigen::Isometry3d target = toIsometry(grasp.getTcpPoseGlobal(objectPose));
    const Eigen::Isometry3d tcp = toIsometry(handEef->getTcp()->getGlobalPose());
    const Eigen::Isometry3d root = toIsometry(hand->getGlobalPose());
    hand->setGlobalPose(simox::math::toMatrix4f(target * tcp.inverse() * root));
    for (const VirtualRobot::RobotNodePtr& node : handEef->getAllNodes())
        addObjectMesh(list, *node, options, hand->getName() + "/" + node->getName());
}

void addContacts(DrawList& list,
                 const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts, double radius,
                 const geometry::Color& color)
{
    for (const VirtualRobot::EndEffector::ContactInfo& contact : contacts)
    {
        PointItem point;
        point.position = contact.contactPointObstacleGlobal.cast<double>();
        point.radius = radius;
        point.color = color;
        list.points.push_back(point);
        const Eigen::Vector3d approach = contact.approachDirectionGlobal.cast<double>();
        if (approach.norm() > 1e-9)
        {
            LineItem line;
            line.points = {point.position, point.position - approach.normalized() * radius * 5.0};
            line.color = color;
            list.lines.push_back(std::move(line));
        }
    }
}

void addFrictionCones(DrawList& list,
                      const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts,
                      double mu, double length, int generators, const geometry::Color& color)
{
    if (!(mu >= 0.0) || !(length > 0.0) || generators < 3)
        throw simox::Exception("addFrictionCones: expected mu >= 0, a length > 0 and >= 3 "
                               "generators, got " + std::to_string(mu) + ", " +
                               std::to_string(length) + ", " + std::to_string(generators));
    const double halfAngle = std::atan(mu);
    for (const VirtualRobot::EndEffector::ContactInfo& contact : contacts)
    {
        const Eigen::Vector3d force = contact.approachDirectionGlobal.cast<double>();
        if (force.norm() < 1e-9)
            continue;
        // The forces the finger can push with lie in the cone about its approach direction;
        // drawn from the contact point back out of the object, where the finger is.
        const Eigen::Vector3d axis = -force.normalized();
        const Eigen::Vector3d u = axis.unitOrthogonal();
        const Eigen::Vector3d v = axis.cross(u);
        const Eigen::Vector3d apex = contact.contactPointObstacleGlobal.cast<double>();
        LineItem sides;
        sides.strip = false;
        sides.color = color;
        sides.width = 1.5;
        LineItem rim;
        rim.color = color;
        rim.width = 1.5;
        for (int k = 0; k <= generators; ++k)
        {
            const double phi = 2.0 * M_PI * k / generators;
            const Eigen::Vector3d edge =
                apex + length * (std::cos(halfAngle) * axis +
                                 std::sin(halfAngle) * (std::cos(phi) * u + std::sin(phi) * v));
            if (k < generators)
                sides.points.insert(sides.points.end(), {apex, edge});
            rim.points.push_back(edge);
        }
        list.lines.push_back(std::move(sides));
        list.lines.push_back(std::move(rim));
    }
}

} // namespace simox::visualization
