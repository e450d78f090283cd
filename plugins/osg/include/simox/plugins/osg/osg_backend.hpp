#pragma once

#include <simox/plugins/osg/export.hpp>
#include <simox/visualization/visualization_backend.hpp>

#include <memory>
#include <mutex>
#include <string>

namespace simox::osgviz
{

class OffscreenContext;

/// The "osg" visualization backend: renders a DrawList offscreen (no window) with
/// OpenSceneGraph into a framebuffer object and reads the pixels back.
///
/// The GL context (EGL without X, else a GLX pbuffer on Xvfb; see offscreen_context.hpp) is made
/// on the first render and kept for the object's life. All GL work of all OsgBackend objects in
/// the process is serialised by one mutex, so render() may be called from any thread.
class SIMOX_OSG_EXPORT OsgBackend : public visualization::VisualizationBackend
{
  public:
    OsgBackend();
    ~OsgBackend() override;

    std::string name() const override { return "osg"; }

    /// How pictures are made ("EGL 1.5 surfaceless platform, 1x1 pbuffer: llvmpipe ..."); creates
    /// the context when there is none yet (and throws like render() when none can be had).
    std::string contextDescription();

  protected:
    visualization::Image doRender(const visualization::DrawList& content, const visualization::Camera& camera,
                                  const visualization::RenderOptions& options) override;

  private:
    OffscreenContext& context(); ///< called with the GL mutex held
    std::unique_ptr<OffscreenContext> context_;
    std::string contextError_; ///< why the context could not be made, so later calls fail fast
};

} // namespace simox::osgviz
