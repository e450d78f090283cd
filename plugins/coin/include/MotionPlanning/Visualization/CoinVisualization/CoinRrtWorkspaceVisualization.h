#pragma once

#include <MotionPlanning/Visualization/RrtWorkspaceVisualization.h>
#include <simox/plugins/coin/visualization_export.hpp>

#include <memory>

class SoSeparator;

namespace Saba
{

/// The manual's Coin3D view of planning results (4.1.4):
///
///     Saba::CoinRrtWorkspaceVisualizationPtr w(
///         new Saba::CoinRrtWorkspaceVisualization(robot, cspace, "TCP L"));
///     w->addTree(planner->getTree());
///     w->addCSpacePath(solution);
///     w->addConfiguration(start, Saba::CoinRrtWorkspaceVisualization::eGreen, 3.0f);
///     sceneSep->addChild(w->getCoinVisualization());
///
/// What is drawn is the backend-neutral RrtWorkspaceVisualization's DrawList, turned into Open
/// Inventor by simox::coin::toSceneGraph. The root separator is made once and kept (a viewer may
/// hold it); getCoinVisualization() refills it when something was added or reset since the last
/// call. Like all Coin use it takes the process-wide Coin lock (simox::coin::coinMutex()).
class SIMOX_COIN_VISUALIZATION_EXPORT CoinRrtWorkspaceVisualization : public RrtWorkspaceVisualization
{
  public:
    CoinRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot, CSpacePtr cspace,
                                  const std::string& TCPName);
    CoinRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot,
                                  VirtualRobot::RobotNodeSetPtr robotNodeSet,
                                  const std::string& TCPName);
    ~CoinRrtWorkspaceVisualization() override;
    CoinRrtWorkspaceVisualization(const CoinRrtWorkspaceVisualization&) = delete;
    CoinRrtWorkspaceVisualization& operator=(const CoinRrtWorkspaceVisualization&) = delete;

    /// The scene graph (owned by this object: add it as a child, or ref() it to keep it beyond
    /// this object's life) with everything added so far.
    SoSeparator* getCoinVisualization();

  private:
    SoSeparator* root_ = nullptr;
    unsigned long builtRevision_ = 0;
    bool built_ = false;
};

using CoinRrtWorkspaceVisualizationPtr = std::shared_ptr<CoinRrtWorkspaceVisualization>;

} // namespace Saba
