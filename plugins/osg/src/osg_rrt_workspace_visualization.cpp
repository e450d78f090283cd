#include <MotionPlanning/Visualization/OSGVisualization/OSGRrtWorkspaceVisualization.h>
#include <simox/plugins/osg/osg_scene_graph.hpp>

namespace Saba
{

OSGRrtWorkspaceVisualization::OSGRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot,
                                                           CSpacePtr cspace,
                                                           const std::string& TCPName)
    : RrtWorkspaceVisualization(std::move(robot), std::move(cspace), TCPName)
{
}

OSGRrtWorkspaceVisualization::OSGRrtWorkspaceVisualization(
    VirtualRobot::RobotPtr robot, VirtualRobot::RobotNodeSetPtr robotNodeSet,
    const std::string& TCPName)
    : RrtWorkspaceVisualization(std::move(robot), std::move(robotNodeSet), TCPName)
{
}

OSGRrtWorkspaceVisualization::~OSGRrtWorkspaceVisualization() = default;

osg::Node* OSGRrtWorkspaceVisualization::getOSGVisualization()
{
    if (!root_)
        root_ = new osg::Group;
    if (!built_ || builtRevision_ != getRevision())
    {
        // Same group, new children, so parents holding the root see the change.
        osg::ref_ptr<osg::Node> fresh = simox::osgviz::toSceneGraph(getDrawList());
        osg::Group* source = fresh->asGroup();
        root_->removeChildren(0, root_->getNumChildren());
        for (unsigned int i = 0; source != nullptr && i < source->getNumChildren(); ++i)
            root_->addChild(source->getChild(i));
        builtRevision_ = getRevision();
        built_ = true;
    }
    return root_.get();
}

} // namespace Saba
