#include <simox/visualization/model_drawing.hpp>

#include <ostream>

namespace simox::visualization
{

const char* geometryKindName(GeometryKind kind)
{
    switch (kind)
    {
    case GeometryKind::Full:
        return "full";
    case GeometryKind::Collision:
        return "collision";
    case GeometryKind::CollisionData:
        return "colldata";
    }
    return "unknown";
}

std::ostream& operator<<(std::ostream& out, GeometryKind kind) { return out << geometryKindName(kind); }

void addMesh(DrawList& list, std::shared_ptr<const geometry::TriMesh> mesh, const Pose& pose,
             GeometryKind mode, std::string name)
{
    if (!mesh || mesh->empty())
        return;
    MeshItem item;
    item.mesh = std::move(mesh);
    item.pose = pose;
    item.style = mode == GeometryKind::CollisionData ? MeshStyle::Wireframe : MeshStyle::Shaded;
    item.name = std::move(name);
    list.meshes.push_back(std::move(item));
}

void addRobot(DrawList& list, const model::RobotModel& model, const model::RobotData& data,
              const DrawOptions& options, const std::string& name)
{
    const std::string& robotName = name.empty() ? model.name() : name;
    for (std::size_t i = 0; i < model.numberOfNodes(); ++i)
    {
        const model::Node& node = model.nodes()[i];
        const Pose& pose = data.globalPose(static_cast<model::NodeIndex>(i));
        addMesh(list,
                options.mode == GeometryKind::Full ? node.visualization.mesh : node.collision.mesh,
                pose, options.mode, robotName + "/" + node.name);
        const model::CoordinateAxisSpec& axis = node.coordinateAxis;
        if (options.allFrames || (options.declaredFrames && axis.enabled))
        {
            FrameItem frame;
            frame.pose = pose;
            frame.length = options.frameLength * (axis.enabled ? axis.scaling : 1.0);
            frame.label = axis.enabled && !axis.text.empty() ? axis.text : node.name;
            list.frames.push_back(std::move(frame));
        }
    }
}

} // namespace simox::visualization
