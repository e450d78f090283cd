#pragma once

#include <MotionPlanning/Visualization/RrtWorkspaceVisualization.h>
#include <simox/plugins/osg/export.hpp>

#include <osg/Group>
#include <osg/Node>
#include <osg/ref_ptr>

#include <memory>

namespace Saba
{

/// The OpenSceneGraph twin of CoinRrtWorkspaceVisualization:
///
///     auto w = std::make_shared<Saba::OSGRrtWorkspaceVisualization>(robot, cspace, "TCP L");
///     w->addTree(planner->getTree());
///     w->addCSpacePath(solution);
///     osgRoot->addChild(w->getOSGVisualization());
///
/// The backend-neutral RrtWorkspaceVisualization's DrawList, turned into OSG by
/// simox::osgviz::toSceneGraph. The root group is made once and kept; getOSGVisualization()
/// refills it when something was added or reset since the last call. No lights of its own:
/// simox::osgviz::addDefaultLighting() gives a headlight and ambient.
class SIMOX_OSG_EXPORT OSGRrtWorkspaceVisualization : public RrtWorkspaceVisualization
{
  public:
    OSGRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot, CSpacePtr cspace,
                                 const std::string& TCPName);
    OSGRrtWorkspaceVisualization(VirtualRobot::RobotPtr robot,
                                 VirtualRobot::RobotNodeSetPtr robotNodeSet,
                                 const std::string& TCPName);
    ~OSGRrtWorkspaceVisualization() override;

    /// The scene graph (owned by this object; keep a ref_ptr to outlive it) with everything
    /// added so far.
    osg::Node* getOSGVisualization();

  private:
    osg::ref_ptr<osg::Group> root_;
    unsigned long builtRevision_ = 0;
    bool built_ = false;
};

using OSGRrtWorkspaceVisualizationPtr = std::shared_ptr<OSGRrtWorkspaceVisualization>;

} // namespace Saba
