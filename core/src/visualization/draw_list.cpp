#include <simox/visualization/draw_list.hpp>

namespace simox::visualization
{

void DrawList::append(const DrawList& other)
{
    meshes.insert(meshes.end(), other.meshes.begin(), other.meshes.end());
    frames.insert(frames.end(), other.frames.begin(), other.frames.end());
    points.insert(points.end(), other.points.begin(), other.points.end());
    lines.insert(lines.end(), other.lines.begin(), other.lines.end());
}

Eigen::AlignedBox3d bounds(const DrawList& list)
{
    Eigen::AlignedBox3d box; // empty
    for (const MeshItem& item : list.meshes)
    {
        if (!item.mesh)
            continue;
        for (const Eigen::Vector3f& v : item.mesh->vertices)
            box.extend(item.pose * v.cast<double>());
    }
    for (const FrameItem& frame : list.frames)
    {
        box.extend(frame.pose.translation());
        for (int axis = 0; axis < 3; ++axis)
            box.extend(frame.pose * (Eigen::Vector3d::Unit(axis) * frame.length));
    }
    for (const PointItem& point : list.points)
    {
        box.extend(point.position - Eigen::Vector3d::Constant(point.radius));
        box.extend(point.position + Eigen::Vector3d::Constant(point.radius));
    }
    for (const LineItem& line : list.lines)
        for (const Eigen::Vector3d& p : line.points)
            box.extend(p);
    return box;
}

} // namespace simox::visualization
