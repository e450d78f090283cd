#include "object_facade.hpp"

#include "object_geometry_sources.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>

#include <simox/math/pose.hpp>

namespace VirtualRobot::xmlio
{

namespace
{
// A declared but unloadable geometry still gets a (empty) mesh, so that its files are kept.
std::shared_ptr<const simox::geometry::TriMesh> meshOf(const simox::model::GeometrySpec& declared)
{
    simox::model::GeometrySpec spec = declared;
    if (!spec.mesh)
        spec.mesh = std::make_shared<const simox::geometry::TriMesh>();
    rememberGeometrySource(spec);
    return spec.mesh;
}

template <typename T> std::shared_ptr<T> makeObject(const ObjectSpec& object)
{
    VisualizationNodePtr visualization;
    CollisionModelPtr collision;
    std::shared_ptr<const simox::geometry::TriMesh> visualMesh;
    if (object.visualization.present)
    {
        visualMesh = meshOf(object.visualization);
        visualization = std::make_shared<VisualizationNode>(visualMesh, object.name);
    }
    const simox::model::GeometrySpec* collisionSpec = nullptr;
    if (object.visualization.present && object.visualization.useAsCollisionModel)
    {
        collisionSpec = &object.visualization;
        collision = std::make_shared<CollisionModel>(visualMesh, object.name + "_ColModel");
    }
    else if (object.collision.present)
    {
        collisionSpec = &object.collision;
        collision =
            std::make_shared<CollisionModel>(meshOf(object.collision), object.name + "_ColModel");
    }
    auto result =
        std::make_shared<T>(object.name, visualization, collision, Physics(object.physics));
    result->setGlobalPose(simox::math::toMatrix4f(object.globalPose));
    result->setFilename(object.filename);
    if (collisionSpec)
        result->setPrimitives(collisionSpec->primitives);
    return result;
}
} // namespace

ObstaclePtr makeObstacle(const ObjectSpec& object)
{
    return makeObject<Obstacle>(object);
}

ManipulationObjectPtr makeManipulationObject(const ObjectSpec& object)
{
    ManipulationObjectPtr result = makeObject<ManipulationObject>(object);
    for (const GraspSetSpec& setSpec : object.graspSets)
    {
        auto set = std::make_shared<GraspSet>(setSpec.name, setSpec.robotType, setSpec.endEffector);
        for (const GraspSpec& g : setSpec.grasps)
        {
            auto grasp = std::make_shared<Grasp>(g.name, setSpec.robotType, setSpec.endEffector,
                                                 simox::math::toMatrix4f(g.objectInTcp), g.creation,
                                                 static_cast<float>(g.quality), g.preshape);
            if (g.configuration)
            {
                std::map<std::string, float> values;
                for (const auto& [node, value] : g.configuration->values)
                    values[node] = static_cast<float>(value);
                grasp->setConfiguration(values);
            }
            set->addGrasp(grasp);
        }
        result->addGraspSet(set);
    }
    return result;
}

namespace
{
simox::model::GeometrySpec
describeGeometry(const std::shared_ptr<const simox::geometry::TriMesh>& mesh,
                 const Obstacle& object, const std::string& what,
                 const simox::WarningSink& warnings)
{
    if (std::optional<simox::model::GeometrySpec> source = geometrySourceOf(mesh))
        return *source;
    simox::model::GeometrySpec spec;
    if (!object.getPrimitives().empty())
    {
        spec.present = true;
        spec.primitives = object.getPrimitives();
        spec.mesh = mesh;
    }
    else if (mesh && !mesh->empty() && warnings)
        warnings(simox::Warning{
            object.getFilename(), 0,
            "<" + object.getName() + ">: the " + what +
                " mesh was not loaded from a file or primitives and is not written"});
    return spec;
}
} // namespace

ObjectSpec describeObject(const Obstacle& object, const simox::WarningSink& warnings)
{
    ObjectSpec spec;
    const auto* manipulation = dynamic_cast<const ManipulationObject*>(&object);
    spec.kind = manipulation ? ObjectKind::ManipulationObject : ObjectKind::Obstacle;
    spec.name = object.getName();
    spec.filename = object.getFilename();
    spec.physics = object.getPhysics().toEngine();
    spec.globalPose = simox::math::fromMatrix4f(object.getGlobalPose());

    const VisualizationNodePtr visualization = object.getVisualization(SceneObject::Full);
    const CollisionModelPtr collision = object.getCollisionModel();
    if (visualization)
        spec.visualization =
            describeGeometry(visualization->getTriMeshModel(), object, "visual", warnings);
    if (collision)
    {
        const bool sameMesh =
            visualization && visualization->getTriMeshModel() == collision->getTriMeshModel();
        if (sameMesh && spec.visualization.present)
            spec.visualization.useAsCollisionModel = true;
        else
        {
            spec.visualization.useAsCollisionModel = false;
            spec.collision =
                describeGeometry(collision->getTriMeshModel(), object, "collision", warnings);
        }
    }
    else
        spec.visualization.useAsCollisionModel = false;

    if (manipulation)
        for (const GraspSetPtr& set : manipulation->getGraspSets())
        {
            GraspSetSpec setSpec{set->getName(), set->getRobotType(), set->getEndEffector(), {}};
            for (const GraspPtr& g : set->getGrasps())
            {
                GraspSpec grasp;
                grasp.name = g->getName();
                grasp.creation = g->getCreationMethod();
                grasp.preshape = g->getPreshapeName();
                grasp.quality = g->getQuality();
                grasp.objectInTcp = simox::math::fromMatrix4f(g->getTransformation());
                if (!g->getConfiguration().empty())
                {
                    simox::model::ConfigurationSpec config;
                    config.name = g->getName();
                    for (const auto& [node, value] : g->getConfiguration())
                        config.values.emplace_back(node, value);
                    grasp.configuration = std::move(config);
                }
                setSpec.grasps.push_back(std::move(grasp));
            }
            spec.graspSets.push_back(std::move(setSpec));
        }
    return spec;
}

} // namespace VirtualRobot::xmlio
