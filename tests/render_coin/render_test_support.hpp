#pragma once
// Shared by the coin rendering tests: backends by name, the demo robot, analytic projections.

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/visualization_backend.hpp>

#include "shared_data.hpp"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace simox::test
{

/// The build tree's plugins (SIMOX_PLUGIN_PATH), as `simox render` finds them.
inline plugin::PluginRegistry& pluginRegistry()
{
    static plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    return registry;
}

inline bool hasVisualizationBackend(const std::string& name)
{
    return pluginRegistry().contains(visualization::VisualizationBackend::kPluginKind, name);
}

inline std::shared_ptr<visualization::VisualizationBackend>
visualizationBackend(const std::string& name)
{
    return pluginRegistry().create<visualization::VisualizationBackend>(name);
}

inline std::string projectFile(const std::string& relative)
{
    return (projectDataDir() / relative).string();
}

inline VirtualRobot::RobotPtr loadDemoArm()
{
    return VirtualRobot::RobotIO::loadRobot(projectFile("robots/demo_arm/demo_arm.xml"));
}

/// Area of the convex hull of `points` (Andrew's monotone chain, then the shoelace formula).
inline double convexHullArea(std::vector<Eigen::Vector2d> points)
{
    std::sort(points.begin(), points.end(),
              [](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
              { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
    { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); };
    std::vector<Eigen::Vector2d> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i)
    {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0)
            --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i)
    {
        const Eigen::Vector2d& a = hull[i];
        const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
        twiceArea += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twiceArea) / 2.0;
}

/// Every node of `type` below `root` (including nodes below switches).
inline std::vector<SoNode*> findAll(SoNode* root, SoType type)
{
    SoSearchAction search;
    search.setType(type);
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(TRUE);
    search.apply(root);
    std::vector<SoNode*> found;
    for (int i = 0; i < search.getPaths().getLength(); ++i)
        found.push_back(search.getPaths()[i]->getTail());
    return found;
}

} // namespace simox::test
