#pragma once

#include <simox/plugins/coin/visualization_export.hpp>
#include <simox/visualization/visualization_backend.hpp>

class SoNode;

namespace simox::coin
{

/// Renders `content` (a graph without camera or lights, e.g. from toSceneGraph() or
/// CoinVisualization::getCoinVisualization()) with an SoGLRenderAction as `camera` sees it, under
/// a headlight and an ambient term, on options.background. Row 0 of the image is the top; alpha
/// is 255 everywhere (the colour channels carry the picture). options.samples is ignored.
///
/// The GL context is an EGL pbuffer on Mesa's surfaceless platform: no X server is needed (Coin's
/// SoOffscreenRenderer is not used because it always starts from an indirect GLX pixmap context,
/// which current X servers, Xvfb included, do not render into). Holds coinMutex() for the whole
/// call, so it may be called from any thread. Throws simox::Exception saying why when the
/// size is out of range or no GL context can be had.
SIMOX_COIN_VISUALIZATION_EXPORT simox::visualization::Image
renderOffscreen(SoNode& content, const simox::visualization::Camera& camera,
                const simox::visualization::RenderOptions& options);

/// The same for a DrawList (toSceneGraph() under the lock).
SIMOX_COIN_VISUALIZATION_EXPORT simox::visualization::Image
renderOffscreen(const simox::visualization::DrawList& content,
                const simox::visualization::Camera& camera,
                const simox::visualization::RenderOptions& options);

} // namespace simox::coin
