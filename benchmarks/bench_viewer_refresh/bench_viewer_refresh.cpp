// The viewer's cost per joint change, without GL: LoadedModel::draw (the DrawList at the new
// joint values), osgviz::updateTransforms (what a slider move does to the OSG scene) and
// osgviz::toSceneGraph (a full rebuild, what a mode or frame switch does). Median of N runs.
// Usage: bench_viewer_refresh [--runs N] [--json] [FILE ...] (default: the demo arm and ArmarIII)
// Prints a table, then the same figures as one JSON line (only the JSON with --json).

#include "loaded_model.hpp"

#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <simox/plugins/osg/osg_scene_graph.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace
{

double medianMs(std::vector<double> times)
{
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

template <typename F> double timeMs(F&& f)
{
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

struct Refresh
{
    std::string robot;
    std::size_t meshes = 0, joints = 0;
    double drawMs = 0.0, updateMs = 0.0, rebuildMs = 0.0;
};

Refresh measure(const std::string& file, int runs)
{
    auto model = simox::viewer::LoadedModel::load(file);
    const VirtualRobot::RobotPtr robot = model->robots().at(0);
    std::vector<VirtualRobot::RobotNodePtr> joints;
    for (const auto& node : robot->getRobotNodes())
    {
        if (node->isJoint())
            joints.push_back(node);
    }
    const simox::viewer::ViewSettings settings;
    simox::visualization::DrawList list = model->draw(settings);
    osg::ref_ptr<osg::Node> graph = simox::osgviz::toSceneGraph(list);

    std::vector<double> draw, update, rebuild;
    for (int r = 0; r < runs; ++r)
    {
        // A slider move: one joint to a new value inside its limits.
        const auto& joint = joints[static_cast<std::size_t>(r) % joints.size()];
        const float t = (r % 2 == 0) ? 0.25f : 0.75f;
        joint->setJointValue(joint->getJointLimitLo() +
                             t * (joint->getJointLimitHi() - joint->getJointLimitLo()));
        draw.push_back(timeMs([&] { list = model->draw(settings); }));
        bool moved = false;
        update.push_back(timeMs([&] { moved = simox::osgviz::updateTransforms(*graph, list); }));
        if (!moved)
            std::fprintf(stderr, "updateTransforms refused the list (item counts differ)\n");
        rebuild.push_back(timeMs([&] { graph = simox::osgviz::toSceneGraph(list); }));
    }
    return {std::filesystem::path(file).filename().string(), list.meshes.size(), joints.size(), medianMs(draw),
            medianMs(update), medianMs(rebuild)};
}

} // namespace

int main(int argc, char** argv)
{
    int runs = 50;
    bool jsonOnly = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--json") == 0)
            jsonOnly = true;
        else
            files.emplace_back(argv[i]);
    }
    if (files.empty())
    {
        files.push_back(std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml");
        const std::string armar =
            std::string(SIMOX_SHARED_DIR) + "/data/simox/robots/ArmarIII/ArmarIII.xml";
        if (std::filesystem::exists(armar))
            files.push_back(armar);
    }
    std::vector<Refresh> results;
    for (const auto& file : files)
        results.push_back(measure(file, runs));
    if (!jsonOnly)
    {
        std::printf("| robot | meshes | joints | draw ms | updateTransforms ms | toSceneGraph ms |\n");
        std::printf("| --- | --- | --- | --- | --- | --- |\n");
        for (const Refresh& r : results)
            std::printf("| %s | %zu | %zu | %.3f | %.3f | %.3f |\n", r.robot.c_str(), r.meshes, r.joints, r.drawMs,
                        r.updateMs, r.rebuildMs);
    }
    std::printf("{\"benchmark\": \"bench_viewer_refresh\", \"runs\": %d, \"results\": [", runs);
    for (std::size_t i = 0; i < results.size(); ++i)
    {
        const Refresh& r = results[i];
        std::printf("%s{\"robot\": \"%s\", \"meshes\": %zu, \"joints\": %zu, \"draw_ms_median\": %.4f, "
                    "\"update_transforms_ms_median\": %.4f, \"to_scene_graph_ms_median\": %.4f}",
                    i ? ", " : "", r.robot.c_str(), r.meshes, r.joints, r.drawMs, r.updateMs, r.rebuildMs);
    }
    std::printf("]}\n");
    return 0;
}
