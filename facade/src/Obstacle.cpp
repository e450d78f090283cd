#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>

namespace VirtualRobot
{

namespace
{

ObstaclePtr fromPrimitive(const simox::geometry::PrimitiveShape& shape,
                          const simox::geometry::Color& color, const std::string& name)
{
    simox::geometry::validate(shape);
    simox::geometry::TriMesh mesh = simox::geometry::tessellate(shape);
    simox::geometry::Material material;
    material.diffuse = color;
    mesh.materials = {material};
    ObstaclePtr obstacle = Obstacle::createFromMesh(
        name, std::make_shared<const simox::geometry::TriMesh>(std::move(mesh)));
    obstacle->setPrimitives(
        {simox::geometry::PlacedPrimitive{shape, Eigen::Isometry3d::Identity()}});
    return obstacle;
}

} // namespace

Obstacle::Obstacle(const std::string& name, VisualizationNodePtr visualization,
                   CollisionModelPtr collisionModel, const Physics& physics)
    : SceneObject(name, std::move(visualization), std::move(collisionModel), physics)
{
}

Obstacle::~Obstacle() = default;

ObstaclePtr Obstacle::createBox(float width, float height, float depth,
                                const simox::geometry::Color& color, const std::string& name)
{
    return fromPrimitive(simox::geometry::Box{width, height, depth}, color, name);
}

ObstaclePtr Obstacle::createSphere(float radius, const simox::geometry::Color& color,
                                   const std::string& name)
{
    return fromPrimitive(simox::geometry::Sphere{radius}, color, name);
}

ObstaclePtr Obstacle::createCylinder(float radius, float height,
                                     const simox::geometry::Color& color, const std::string& name)
{
    return fromPrimitive(simox::geometry::Cylinder{radius, height}, color, name);
}

ObstaclePtr Obstacle::createFromMesh(const std::string& name,
                                     std::shared_ptr<const simox::geometry::TriMesh> mesh)
{
    THROW_VR_EXCEPTION_IF(!mesh, "Obstacle::createFromMesh <" + name + ">: the mesh is null");
    return std::make_shared<Obstacle>(name, std::make_shared<VisualizationNode>(mesh, name),
                                      std::make_shared<CollisionModel>(mesh, name));
}

void Obstacle::copyInto(Obstacle& copy) const
{
    if (visualization_)
        copy.setVisualization(visualization_->clone());
    if (collisionModel_)
        copy.setCollisionModel(collisionModel_->clone());
    copy.setPhysics(physics_);
    copy.setGlobalPose(getGlobalPose());
    copy.primitives_ = primitives_;
    copy.filename_ = filename_;
}

ObstaclePtr Obstacle::clone(const std::string& newName) const
{
    auto copy = std::make_shared<Obstacle>(newName.empty() ? getName() : newName);
    copyInto(*copy);
    return copy;
}

} // namespace VirtualRobot
