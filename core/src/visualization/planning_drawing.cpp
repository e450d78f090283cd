#include <simox/visualization/planning_drawing.hpp>

#include <simox/core/exception.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/joint_state_space.hpp>

#include <algorithm>
#include <map>
#include <string>

namespace simox::visualization
{
namespace
{

void checkTcp(const model::RobotModel& model, model::NodeIndex tcp)
{
    if (tcp < 0 || static_cast<std::size_t>(tcp) >= model.numberOfNodes())
        throw Exception("planning drawing: expected a TCP node index in [0, " +
                        std::to_string(model.numberOfNodes()) + "), got " + std::to_string(tcp));
}

void checkState(const std::vector<model::NodeIndex>& joints, const planning::State& state)
{
    if (static_cast<std::size_t>(state.size()) != joints.size())
        throw Exception("planning drawing: expected a state of " + std::to_string(joints.size()) +
                        " values (one per joint), got " + std::to_string(state.size()));
}

const geometry::Color& pick(const std::vector<geometry::Color>& colors, int k,
                            const geometry::Color& fallback)
{
    if (colors.empty())
        return fallback;
    return colors[static_cast<std::size_t>(k) % colors.size()];
}

} // namespace

Pose tcpPoseAt(const model::RobotModel& model, model::RobotData& data,
               const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
               const planning::State& state)
{
    checkTcp(model, tcp);
    checkState(joints, state);
    model::setJointValues(model, data, joints, state);
    return data.globalPose(tcp);
}

std::vector<Eigen::Vector3d> tcpTrace(const model::RobotModel& model,
                                      const model::RobotData& reference,
                                      const std::vector<model::NodeIndex>& joints,
                                      model::NodeIndex tcp, const planning::Path& path,
                                      double maxStep)
{
    std::vector<Eigen::Vector3d> points;
    if (path.empty())
        return points;
    checkTcp(model, tcp);
    const planning::Path dense =
        maxStep > 0.0 ? planning::densifyPath(*planning::jointStateSpace(model, joints), path, maxStep)
                      : path;
    model::RobotData data = reference;
    points.reserve(dense.size());
    for (const planning::State& state : dense)
        points.push_back(tcpPoseAt(model, data, joints, tcp, state).translation());
    return points;
}

void addTcpTrace(DrawList& list, const model::RobotModel& model, const model::RobotData& reference,
                 const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
                 const planning::Path& path, const PathStyle& style)
{
    if (path.empty())
        return;
    LineItem line;
    line.points = tcpTrace(model, reference, joints, tcp, path, style.maxStep);
    line.strip = true;
    line.width = style.lineWidth;
    line.color = style.lineColor;
    list.lines.push_back(std::move(line));
    if (style.nodeRadius <= 0.0)
        return;
    model::RobotData data = reference;
    for (const planning::State& state : path)
    {
        PointItem point;
        point.position = tcpPoseAt(model, data, joints, tcp, state).translation();
        point.radius = style.nodeRadius;
        point.color = style.nodeColor;
        list.points.push_back(point);
    }
}

std::vector<planning::State> ghostStates(const model::RobotModel& model,
                                         const std::vector<model::NodeIndex>& joints,
                                         const planning::Path& path, std::size_t count)
{
    std::vector<planning::State> states;
    if (count == 0 || path.empty())
        return states;
    for (const planning::State& state : path)
        checkState(joints, state);
    if (count == 1)
    {
        states.push_back(path.back());
        return states;
    }
    const std::shared_ptr<const planning::StateSpace> space = planning::jointStateSpace(model, joints);
    for (std::size_t k = 0; k < count; ++k)
    {
        const double t = static_cast<double>(k) / static_cast<double>(count - 1);
        // The ends exactly (pathStateAt interpolates, which may round).
        if (k == 0)
            states.push_back(path.front());
        else if (k + 1 == count)
            states.push_back(path.back());
        else
            states.push_back(planning::pathStateAt(*space, path, t));
    }
    return states;
}

void addGhosts(DrawList& list, const model::RobotModel& model, const model::RobotData& reference,
               const std::vector<model::NodeIndex>& joints, const planning::Path& path,
               std::size_t count, const GhostStyle& style)
{
    const std::vector<planning::State> states = ghostStates(model, joints, path, count);
    DrawOptions options;
    options.mode = style.mode;
    options.declaredFrames = false;
    const std::string& base = style.name.empty() ? model.name() : style.name;
    model::RobotData data = reference;
    for (std::size_t k = 0; k < states.size(); ++k)
    {
        model::setJointValues(model, data, joints, states[k]);
        const std::size_t first = list.meshes.size();
        addRobot(list, model, data, options, base + "#" + std::to_string(k));
        const geometry::Color& color = k + 1 == states.size() ? style.lastColor : style.color;
        for (std::size_t i = first; i < list.meshes.size(); ++i)
            list.meshes[i].color = color;
    }
}

TreeDrawing addPlannerTree(DrawList& list, const model::RobotModel& model,
                           const model::RobotData& reference,
                           const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
                           const planning::PlannerData& data, const TreeStyle& style, int tree)
{
    checkTcp(model, tcp);
    const std::size_t n = data.vertices.size();
    // Every vertex's TCP once (an edge's parent is shared by many children).
    std::vector<Eigen::Vector3d> positions(n);
    model::RobotData work = reference;
    for (std::size_t i = 0; i < n; ++i)
    {
        const planning::PlannerData::Vertex& vertex = data.vertices[i];
        if (tree >= 0 && vertex.tree != tree)
            continue;
        if (vertex.parent < -1 || vertex.parent >= static_cast<long>(n))
            throw Exception("planning drawing: vertex " + std::to_string(i) +
                            " has parent " + std::to_string(vertex.parent) + ", expected -1 or an index in [0, " +
                            std::to_string(n) + ")");
        positions[i] = tcpPoseAt(model, work, joints, tcp, vertex.state).translation();
    }
    // One segment list per tree, by tree id.
    std::map<int, LineItem> edges;
    std::map<int, std::size_t> vertexCount;
    for (std::size_t i = 0; i < n; ++i)
    {
        const planning::PlannerData::Vertex& vertex = data.vertices[i];
        if (tree >= 0 && vertex.tree != tree)
            continue;
        ++vertexCount[vertex.tree];
        LineItem& line = edges[vertex.tree];
        if (vertex.parent < 0)
            continue;
        const std::size_t parent = static_cast<std::size_t>(vertex.parent);
        if (tree >= 0 && data.vertices[parent].tree != tree)
            positions[parent] = tcpPoseAt(model, work, joints, tcp, data.vertices[parent].state).translation();
        line.points.push_back(positions[parent]);
        line.points.push_back(positions[i]);
    }
    TreeDrawing drawing;
    for (auto& [id, line] : edges)
    {
        drawing.vertices += vertexCount[id];
        drawing.edges += line.points.size() / 2;
        if (line.points.empty())
            continue;
        line.strip = false;
        line.width = style.lineWidth;
        line.color = pick(style.lineColors, id, {0.5f, 0.5f, 0.5f, 1.0f});
        list.lines.push_back(std::move(line));
    }
    if (style.nodeRadius > 0.0)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const planning::PlannerData::Vertex& vertex = data.vertices[i];
            if (tree >= 0 && vertex.tree != tree)
                continue;
            PointItem point;
            point.position = positions[i];
            point.radius = style.nodeRadius;
            point.color = pick(style.nodeColors, vertex.tree, {1.0f, 0.0f, 0.0f, 1.0f});
            list.points.push_back(point);
        }
    }
    return drawing;
}

void addConfigurationMarker(DrawList& list, const model::RobotModel& model,
                            const model::RobotData& reference,
                            const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
                            const planning::State& state, const geometry::Color& color,
                            double radius)
{
    model::RobotData data = reference;
    PointItem point;
    point.position = tcpPoseAt(model, data, joints, tcp, state).translation();
    point.radius = radius;
    point.color = color;
    list.points.push_back(point);
}

} // namespace simox::visualization
