#include <VirtualRobot/Visualization/Visualization.h>

namespace VirtualRobot
{

Visualization::Visualization(std::vector<VisualizationNodePtr> nodes) : nodes_(std::move(nodes)) {}

Visualization::~Visualization() = default;

std::shared_ptr<Visualization> Visualization::create(const std::vector<VisualizationNodePtr>& nodes)
{
    return std::make_shared<Visualization>(nodes);
}

} // namespace VirtualRobot
