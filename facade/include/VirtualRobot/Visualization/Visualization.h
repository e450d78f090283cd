#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <vector>

namespace VirtualRobot
{

/// A set of visualization nodes handed to a viewer (Robot::getVisualization<T>()).
///
/// Viewer plugins derive from this (CoinVisualization, OSGVisualization). A type T used with
/// getVisualization<T>() must provide
/// `static std::shared_ptr<T> create(const std::vector<VisualizationNodePtr>& nodes)`.
class SIMOX_FACADE_EXPORT Visualization
{
  public:
    explicit Visualization(std::vector<VisualizationNodePtr> nodes);
    virtual ~Visualization();

    static std::shared_ptr<Visualization> create(const std::vector<VisualizationNodePtr>& nodes);

    const std::vector<VisualizationNodePtr>& getVisualizationNodes() const { return nodes_; }
    std::size_t getNumberOfNodes() const { return nodes_.size(); }

  protected:
    std::vector<VisualizationNodePtr> nodes_;
};

} // namespace VirtualRobot
