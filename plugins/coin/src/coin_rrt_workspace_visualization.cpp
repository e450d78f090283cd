#include <MotionPlanning/Visualization/CoinVisualization/CoinRrtWorkspaceVisualization.h>
#include <simox/plugins/coin/coin_runtime.hpp>
#include <simox/plugins/coin/coin_scene_graph.hpp>

#include <Inventor/nodes/SoSeparator.h>

namespace Saba
{

CoinRrtWorkspaceVisualization::CoinRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot,
                                                             CSpacePtr cspace,
                                                             const std::string& TCPName)
    : RrtWorkspaceVisualization(std::move(robot), std::move(cspace), TCPName)
{
}

CoinRrtWorkspaceVisualization::CoinRrtWorkspaceVisualization(
    VirtualRobot::RobotPtr robot, VirtualRobot::RobotNodeSetPtr robotNodeSet,
    const std::string& TCPName)
    : RrtWorkspaceVisualization(std::move(robot), std::move(robotNodeSet), TCPName)
{
}

CoinRrtWorkspaceVisualization::~CoinRrtWorkspaceVisualization()
{
    if (root_ != nullptr)
    {
        std::lock_guard<std::mutex> lock(simox::coin::coinMutex());
        root_->unref();
    }
}

SoSeparator* CoinRrtWorkspaceVisualization::getCoinVisualization()
{
    std::lock_guard<std::mutex> lock(simox::coin::coinMutex());
    simox::coin::initializeCoin();
    if (root_ == nullptr)
    {
        root_ = new SoSeparator;
        root_->ref();
    }
    if (!built_ || builtRevision_ != getRevision())
    {
        // Same root, new children, so parents holding the root see the change.
        SoSeparator* fresh = simox::coin::toSceneGraph(getDrawList());
        fresh->ref();
        root_->removeAllChildren();
        for (int i = 0; i < fresh->getNumChildren(); ++i)
            root_->addChild(fresh->getChild(i));
        fresh->unref();
        builtRevision_ = getRevision();
        built_ = true;
    }
    return root_;
}

} // namespace Saba
