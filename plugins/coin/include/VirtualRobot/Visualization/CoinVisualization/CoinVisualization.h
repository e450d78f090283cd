#pragma once

#include <VirtualRobot/Visualization/Visualization.h>
#include <simox/plugins/coin/visualization_export.hpp>
#include <simox/visualization/draw_list.hpp>

#include <memory>
#include <vector>

class SoNode;
class SoSeparator;

namespace VirtualRobot
{

/// The manual's Coin3D view of a robot or objects (manual 3.2.4.1):
///
///     auto visualization = robot->getVisualization<CoinVisualization>(SceneObject::Full);
///     robotSep->addChild(visualization->getCoinVisualization());
///
/// or, for objects, `std::make_shared<CoinVisualization>(nodes)`. Each node with geometry becomes
/// one mesh (one SoIndexedFaceSet) below a transform at the node's global pose; a node that asks
/// for its coordinate system (<CoordinateAxis>) also gets the three axes and its label.
///
/// The graph is built on the first getCoinVisualization() and kept (so a viewer can hold it);
/// every later call, and updatePoses(), moves the transforms to the nodes' current global poses
/// (after joint changes) without rebuilding geometry. Like all Coin use it takes the process-wide
/// Coin lock (simox::coin::coinMutex()).
class SIMOX_COIN_VISUALIZATION_EXPORT CoinVisualization : public Visualization
{
  public:
    explicit CoinVisualization(std::vector<VisualizationNodePtr> nodes);
    ~CoinVisualization() override;
    CoinVisualization(const CoinVisualization&) = delete;
    CoinVisualization& operator=(const CoinVisualization&) = delete;

    static std::shared_ptr<CoinVisualization>
    create(const std::vector<VisualizationNodePtr>& nodes);

    /// The scene graph (an SoSeparator, owned by this object: add it as a child, or ref() it to
    /// keep it beyond this object's life), posed at the nodes' current global poses.
    SoNode* getCoinVisualization();

    /// Moves the graph's transforms to the nodes' current global poses (no-op before the graph
    /// exists).
    void updatePoses();

    /// What the graph shows, in world coordinates: one MeshItem per node with geometry and one
    /// FrameItem per node that shows its coordinate system, at the nodes' current poses.
    simox::visualization::DrawList toDrawList() const;

  private:
    SoSeparator* root_ = nullptr;
};

using CoinVisualizationPtr = std::shared_ptr<CoinVisualization>;

} // namespace VirtualRobot
