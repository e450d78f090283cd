#pragma once
// An OpenGL context without a window, for the osg backend's render().

#include <osg/GraphicsContext>
#include <osg/ref_ptr>

#include <memory>
#include <string>

namespace simox::osgviz
{

/// A GL context that draws into framebuffer objects only, never on screen.
///
/// create() tries, in this order:
///  1. EGL with Mesa's surfaceless platform, then an EGL device, then EGL's default display.
///     This needs no X server at all, so it is the robust choice on CI machines and in
///     containers (Debian 12: libegl1 + libegl-mesa0 render with llvmpipe). OSG 3.6 has no EGL
///     window type, so OSG draws through an osgViewer::GraphicsWindowEmbedded on the EGL context
///     we make current ourselves (glvnd dispatches OSG's GL calls to whichever API made the
///     context current).
///  2. A GLX pbuffer made by OSG on an X display from HeadlessDisplay::acquire() ($DISPLAY when
///     it answers, else a private Xvfb), for machines whose EGL cannot give a desktop GL context.
/// It throws simox::Exception listing every attempt and why it failed.
class OffscreenContext
{
  public:
    static std::unique_ptr<OffscreenContext> create();
    virtual ~OffscreenContext() = default;

    /// The graphics context for one viewer, sized width x height (the size is nominal: pictures
    /// go to a framebuffer object). Called between makeCurrent() and release().
    virtual osg::ref_ptr<osg::GraphicsContext> graphicsContext(int width, int height) = 0;
    /// Makes the context current on the calling thread (EGL), or does nothing when OSG manages
    /// currency itself (GLX). Throws when the context cannot be made current.
    virtual void makeCurrent() = 0;
    virtual void release() = 0;

    /// "EGL (surfaceless, llvmpipe)", "GLX pbuffer on :99": for messages and docs.
    const std::string& description() const { return description_; }

  protected:
    std::string description_;
};

} // namespace simox::osgviz
