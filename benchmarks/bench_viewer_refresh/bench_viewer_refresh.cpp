// The viewer's cost per joint change, without GL: LoadedModel::draw (the DrawList at the new
// joint values), osgviz::updateTransforms (what a slider move does to the OSG scene) and
// osgviz::toSceneGraph (a full rebuild, what a mode or frame switch does). Median of N runs.
// Usage: bench_viewer_refresh [--runs N] [FILE ...] (default: the demo arm and ArmarIII)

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

void measure(const std::string& file, int runs)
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
    std::printf("| %s | %zu | %zu | %.3f | %.3f | %.3f |\n",
                std::filesystem::path(file).filename().c_str(), list.meshes.size(), joints.size(),
                medianMs(draw), medianMs(update), medianMs(rebuild));
}

} // namespace

int main(int argc, char** argv)
{
    int runs = 50;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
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
    std::printf("| robot | meshes | joints | draw ms | updateTransforms ms | toSceneGraph ms |\n");
    std::printf("| --- | --- | --- | --- | --- | --- |\n");
    for (const auto& file : files)
        measure(file, runs);
    return 0;
}
