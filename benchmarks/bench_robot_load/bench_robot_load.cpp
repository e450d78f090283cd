// Robot load time: RobotIO::loadRobotModel in each load mode, median of N runs, for the given
// robot files (default: ArmarIII from ../shared, the Panda benchmark robot, and the shared URDF
// and MJCF robots).
// Usage: bench_robot_load [--runs N] [--json] [FILE ...]
// Meshes load through the built-in loaders plus the mesh-loader plugins found (SIMOX_PLUGIN_PATH,
// the build tree's plugin folder); the table says how many triangles were loaded, so a run
// without the coin plugin (ArmarIII's .iv meshes skipped) is visible as such.

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/diagnostics.hpp>
#include <simox/model/robot_model.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using VirtualRobot::RobotIO;

struct Row
{
    std::string file;
    std::string mode;
    double medianMs = 0.0;
    double minMs = 0.0;
    std::size_t nodes = 0;
    std::size_t triangles = 0;
    std::size_t warnings = 0;
};

Row measure(const std::string& file, RobotIO::RobotDescription mode, const char* modeName, int runs)
{
    Row row{file, modeName};
    std::vector<double> times;
    for (int r = 0; r < runs; ++r)
    {
        std::vector<simox::Warning> warnings;
        RobotIO::LoadOptions options;
        options.description = mode;
        options.warnings = simox::collectingWarningSink(warnings);
        const auto start = std::chrono::steady_clock::now();
        const auto model = RobotIO::loadRobotModel(file, options);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        row.nodes = model->numberOfNodes();
        row.warnings = warnings.size();
        row.triangles = 0;
        for (const simox::model::Node& n : model->nodes())
        {
            if (n.visualization.hasMesh())
                row.triangles += n.visualization.mesh->numberOfTriangles();
            if (n.collision.hasMesh() && n.collision.mesh != n.visualization.mesh)
                row.triangles += n.collision.mesh->numberOfTriangles();
        }
    }
    std::sort(times.begin(), times.end());
    row.medianMs = times[times.size() / 2];
    row.minMs = times.front();
    return row;
}

} // namespace

int main(int argc, char** argv)
{
    int runs = 9;
    bool json = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else
            files.emplace_back(argv[i]);
    }
    if (files.empty())
    {
        const std::string shared = SIMOX_SHARED_DIR;
        files = {shared + "/data/simox/robots/ArmarIII/ArmarIII.xml", shared + "/bench/robots/panda.xml",
                 // URDF (issue 16): the readers pick the format by content.
                 shared + "/data/urdf/panda/robots/panda_description/urdf/panda.urdf",
                 shared + "/data/urdf/ur5/robots/ur_description/urdf/ur5_robot.urdf",
                 shared + "/data/urdf/allegro_hand/robots/allegro_hand_description/urdf/allegro_right_hand.urdf",
                 shared + "/data/urdf/pr2/robots/pr2_description/urdf/pr2.urdf",
                 // MJCF
                 shared + "/data/mjcf/wonik_allegro/wonik_allegro/right_hand.xml"};
    }

    std::vector<Row> rows;
    for (const std::string& f : files)
    {
        try
        {
            rows.push_back(measure(f, RobotIO::eStructure, "structure", runs));
            rows.push_back(measure(f, RobotIO::eCollisionModel, "collision", runs));
            rows.push_back(measure(f, RobotIO::eFull, "full", runs));
        }
        catch (const std::exception& e)
        {
            std::fprintf(stderr, "bench_robot_load: %s\n", e.what());
            return 2;
        }
    }
    if (json)
    {
        std::printf("[\n");
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const Row& r = rows[i];
            std::printf("  {\"file\": \"%s\", \"mode\": \"%s\", \"runs\": %d, \"load_ms_median\": %.3f, "
                        "\"load_ms_min\": %.3f, \"nodes\": %zu, \"triangles\": %zu, \"warnings\": %zu}%s\n",
                        r.file.c_str(), r.mode.c_str(), runs, r.medianMs, r.minMs, r.nodes, r.triangles, r.warnings,
                        i + 1 < rows.size() ? "," : "");
        }
        std::printf("]\n");
    }
    std::printf("%-60s %-10s %10s %10s %7s %10s %9s\n", "robot", "mode", "median ms", "min ms", "nodes", "triangles",
                "warnings");
    for (const Row& r : rows)
    {
        const std::string name = r.file.size() > 60 ? "..." + r.file.substr(r.file.size() - 57) : r.file;
        std::printf("%-60s %-10s %10.2f %10.2f %7zu %10zu %9zu\n", name.c_str(), r.mode.c_str(), r.medianMs, r.minMs,
                    r.nodes, r.triangles, r.warnings);
    }
    return 0;
}
