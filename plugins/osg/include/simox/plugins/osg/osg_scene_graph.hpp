#pragma once

#include <simox/plugins/osg/export.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/draw_list.hpp>

#include <osg/Camera>
#include <osg/Node>
#include <osg/ref_ptr>

namespace simox::osgviz
{

/// Builds an OpenSceneGraph scene for `content` (world mm): one osg::MatrixTransform per item,
/// meshes share one osg::Geode per TriMesh (cached by pointer within this call), materials from
/// TriMesh::materials / triangleMaterial unless MeshItem::color overrides them, Wireframe drawn
/// as lines, frames as three coloured axes (x red, y green, z blue) with an osgText label when
/// the label is non-empty, points as spheres, lines with their width.
///
/// The returned node is an osg::Group holding, in this order, one child per mesh, frame, point and line item, so
/// updateTransforms() can move them later. Lighting is not part of it: see addDefaultLighting().
SIMOX_OSG_EXPORT osg::ref_ptr<osg::Node> toSceneGraph(const simox::visualization::DrawList& content);

/// Moves the items of a graph made by toSceneGraph(content0) to the poses in `content`, which must
/// have the same items in the same order (the same robot, other joint values): no geometry is
/// rebuilt. Returns false (and changes nothing) when the item counts differ; rebuild then.
/// Points and lines are moved/rebuilt as needed (they are cheap).
SIMOX_OSG_EXPORT bool updateTransforms(osg::Node& graph, const simox::visualization::DrawList& content);

/// Sets the view and projection matrices of `target` so it sees what `camera` sees in a
/// width x height viewport (camera looks along +z, +y down in the image; OSG's looks along -z,
/// +y up). Also sets the viewport.
SIMOX_OSG_EXPORT void applyCamera(osg::Camera& target, const simox::visualization::Camera& camera, int width,
                                  int height);

/// A headlight (a light fixed to the camera) plus a moderate ambient term, so shaded meshes look
/// solid from any side. Put `scene` below the returned node.
SIMOX_OSG_EXPORT osg::ref_ptr<osg::Group> addDefaultLighting(osg::ref_ptr<osg::Node> scene);

/// Rebuilds nothing: sets the clear colour of `target` from an RGBA colour in [0, 1].
SIMOX_OSG_EXPORT void setBackground(osg::Camera& target, const simox::geometry::Color& background);

} // namespace simox::osgviz
