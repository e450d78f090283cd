#pragma once

#include <VirtualRobot/Visualization/Visualization.h>
#include <simox/plugins/osg/export.hpp>

#include <osg/Group>
#include <osg/Node>
#include <osg/ref_ptr>

#include <memory>
#include <vector>

namespace VirtualRobot
{

/// The OpenSceneGraph view of a set of visualization nodes (manual 3.2.4.2):
///
///     auto visualization = robot->getVisualization<OSGVisualization>(SceneObject::Full);
///     osgRobot->addChild(visualization->getOSGVisualization());
///
/// Each node becomes a transform at the node's global pose above its mesh (meshes shared by
/// several nodes are built once), plus its coordinate axes when the node shows them. The graph is
/// built once; call update() after changing joint values to move the transforms. The graph has no
/// lights of its own: simox::osgviz::addDefaultLighting() gives a headlight and ambient.
class SIMOX_OSG_EXPORT OSGVisualization : public Visualization
{
  public:
    explicit OSGVisualization(std::vector<VisualizationNodePtr> nodes);
    ~OSGVisualization() override;

    static std::shared_ptr<OSGVisualization> create(const std::vector<VisualizationNodePtr>& nodes);

    /// The scene graph (owned by this object; keep a ref_ptr to outlive it).
    osg::Node* getOSGVisualization();

    /// Moves the transforms to the nodes' current global poses (after joint changes).
    void update();

  private:
    osg::ref_ptr<osg::Node> root_;
};

using OSGVisualizationPtr = std::shared_ptr<OSGVisualization>;

} // namespace VirtualRobot
