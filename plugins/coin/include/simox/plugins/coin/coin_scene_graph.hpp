#pragma once

#include <simox/plugins/coin/visualization_export.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/draw_list.hpp>

class SoSeparator;
class SoPerspectiveCamera;
class SoDirectionalLight;

namespace simox::coin
{

/// Builds an Open Inventor scene for `content` (world mm). The caller owns the result: ref() it,
/// unref() it when done. Call with Coin initialised (initializeCoin()) and, as for
/// any Coin call, with coinMutex() held when other threads may use Coin.
///
/// The root holds, in this order, one SoSeparator per mesh, frame, point and line item:
/// - a mesh: SoTransform (the item's pose), its material(s) — TriMesh::materials bound per face
///   through triangleMaterial, MeshItem::color overriding them — and the geometry (SoCoordinate3,
///   SoNormal when the mesh has face normals, one SoIndexedFaceSet). Items that show the same
///   TriMesh share one geometry node. Wireframe items draw it with SoDrawStyle LINES, unlit.
/// - a frame: three unlit axes (x red, y green, z blue) of `length` mm as one SoLineSet, with the
///   label as SoText2 at the origin when it is non-empty;
/// - a point: a lit SoSphere of its radius at its position;
/// - a line: an unlit SoLineSet of its width (one strip, or one two-vertex part per segment).
/// Lights and the camera are not part of it: see makeCamera() and makeHeadlight().
SIMOX_COIN_VISUALIZATION_EXPORT SoSeparator*
toSceneGraph(const simox::visualization::DrawList& content);

/// Moves the items of a graph made by toSceneGraph(content0) to the poses in `content`, which must
/// have the same items in the same order (the same robot at other joint values): no geometry is
/// rebuilt; lines are replaced (they are cheap). Returns false and changes nothing when the item
/// counts differ: rebuild then.
SIMOX_COIN_VISUALIZATION_EXPORT bool
updateTransforms(SoSeparator& graph, const simox::visualization::DrawList& content);

/// Sets `target` to see what `camera` sees in a width x height viewport. Ours looks along +z with
/// +y down in the image; Coin's looks along -z with +y up, so its orientation is ours turned by
/// 180 degrees about the camera x axis. heightAngle = the vertical field of view; the viewport
/// mapping is LEAVE_ALONE with aspectRatio = width / height, so Coin does not widen the view of
/// portrait images (its default ADJUST_CAMERA would).
SIMOX_COIN_VISUALIZATION_EXPORT void applyCamera(SoPerspectiveCamera& target,
                                                 const simox::visualization::Camera& camera,
                                                 int width, int height);

/// A new camera node (refcount 0) set by applyCamera().
SIMOX_COIN_VISUALIZATION_EXPORT SoPerspectiveCamera*
makeCamera(const simox::visualization::Camera& camera, int width, int height);

/// A directional light shining along the camera's view direction (a headlight for a fixed view),
/// refcount 0. Together with kAmbientIntensity for SoEnvironment this is the lighting of the
/// osg backend: shaded meshes look solid from any side.
SIMOX_COIN_VISUALIZATION_EXPORT SoDirectionalLight*
makeHeadlight(const simox::visualization::Camera& camera);

/// The ambient light intensity the renderer sets (SoEnvironment::ambientIntensity).
constexpr float kAmbientIntensity = 0.3f;
/// The headlight's intensity.
constexpr float kHeadlightIntensity = 0.9f;

} // namespace simox::coin
