#include "offscreen_context.hpp"

#include <simox/core/exception.hpp>
#include <simox/visualization/headless_display.hpp>

#include <osg/GL>
#include <osgViewer/GraphicsWindow>

#if SIMOX_OSG_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace simox::osgviz
{
namespace
{

#if SIMOX_OSG_HAVE_EGL

std::string eglErrorName(EGLint error)
{
    switch (error)
    {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(error);
    }
}

/// A desktop-GL (compatibility profile: OSG 3.6 uses fixed-function state) EGL context with a
/// 1x1 pbuffer surface, or no surface where the display allows surfaceless contexts.
class EglContext final : public OffscreenContext
{
  public:
    /// Returns null and says why in `why` when this display gives no usable context.
    static std::unique_ptr<EglContext> open(EGLDisplay display, const std::string& label, std::string& why)
    {
        if (display == EGL_NO_DISPLAY)
        {
            why = label + ": no display (" + eglErrorName(eglGetError()) + ")";
            return nullptr;
        }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor))
        {
            why = label + ": eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
            return nullptr;
        }
        std::unique_ptr<EglContext> result(new EglContext(display));
        if (!eglBindAPI(EGL_OPENGL_API))
        {
            why = label + ": no desktop OpenGL API (" + eglErrorName(eglGetError()) + ")";
            return nullptr;
        }
        const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
        const bool surfaceless =
            extensions && std::string(extensions).find("EGL_KHR_surfaceless_context") != std::string::npos;
        for (const bool withPbuffer : {true, false})
        {
            if (!withPbuffer && !surfaceless)
                break;
            const EGLint configAttributes[] = {EGL_SURFACE_TYPE, withPbuffer ? EGL_PBUFFER_BIT : 0,
                                               EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                               EGL_DEPTH_SIZE, 24, EGL_NONE};
            EGLConfig config = nullptr;
            EGLint count = 0;
            if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count < 1)
            {
                why = label + ": no RGB8/depth24 OpenGL config" + (withPbuffer ? " with pbuffer" : "");
                continue;
            }
            result->context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
            if (result->context_ == EGL_NO_CONTEXT)
            {
                why = label + ": eglCreateContext failed (" + eglErrorName(eglGetError()) + ")";
                continue;
            }
            if (withPbuffer)
            {
                const EGLint surfaceAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
                result->surface_ = eglCreatePbufferSurface(display, config, surfaceAttributes);
                if (result->surface_ == EGL_NO_SURFACE)
                {
                    why = label + ": eglCreatePbufferSurface failed (" + eglErrorName(eglGetError()) + ")";
                    eglDestroyContext(display, result->context_);
                    result->context_ = EGL_NO_CONTEXT;
                    continue;
                }
            }
            try
            {
                result->makeCurrent();
            }
            catch (const simox::Exception& e)
            {
                why = label + ": " + e.what();
                return nullptr;
            }
            const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
            const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
            result->release();
            if (!renderer || !version)
            {
                why = label + ": the context answers no glGetString (GL calls do not reach it)";
                return nullptr;
            }
            result->description_ = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " " + label +
                                   (withPbuffer ? ", 1x1 pbuffer" : ", surfaceless") + ": " + renderer + ", GL " +
                                   version;
            return result;
        }
        return nullptr;
    }

    ~EglContext() override
    {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface_ != EGL_NO_SURFACE)
            eglDestroySurface(display_, surface_);
        if (context_ != EGL_NO_CONTEXT)
            eglDestroyContext(display_, context_);
        // No eglTerminate: the platform display is one handle per process, shared by every
        // backend object, and terminating it would break the contexts of the others.
    }

    osg::ref_ptr<osg::GraphicsContext> graphicsContext(int width, int height) override
    {
        // Draws into whatever context is current: ours, made current in makeCurrent().
        return new osgViewer::GraphicsWindowEmbedded(0, 0, width, height);
    }

    void makeCurrent() override
    {
        if (!eglMakeCurrent(display_, surface_, surface_, context_))
            throw simox::Exception("osg: eglMakeCurrent failed (" + eglErrorName(eglGetError()) +
                                                      ")");
    }

    void release() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

  private:
    explicit EglContext(EGLDisplay display) : display_(display) {}
    EGLDisplay display_;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
};

std::unique_ptr<OffscreenContext> tryEgl(std::vector<std::string>& attempts)
{
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string client = clientExtensions ? clientExtensions : "";
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::string why;
    if (getPlatformDisplay && client.find("EGL_MESA_platform_surfaceless") != std::string::npos)
    {
        if (auto context = EglContext::open(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                                               nullptr),
                                            "surfaceless platform", why))
            return context;
        attempts.push_back(why);
    }
    else
        attempts.push_back("EGL surfaceless platform: EGL_MESA_platform_surfaceless not offered");

    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (getPlatformDisplay && queryDevices && client.find("EGL_EXT_platform_device") != std::string::npos)
    {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (queryDevices(8, devices, &count) && count > 0)
        {
            for (EGLint i = 0; i < count; ++i)
            {
                if (auto context = EglContext::open(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                                                    "device " + std::to_string(i), why))
                    return context;
                attempts.push_back(why);
            }
        }
        else
            attempts.push_back("EGL devices: none found");
    }
    else
        attempts.push_back("EGL devices: EGL_EXT_platform_device not offered");

    if (auto context = EglContext::open(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default display", why))
        return context;
    attempts.push_back(why);
    return nullptr;
}

#endif // SIMOX_OSG_HAVE_EGL

/// A pbuffer OSG makes through GLX on an X display (ours, Xvfb, when there is none).
class GlxPbufferContext final : public OffscreenContext
{
  public:
    static std::unique_ptr<GlxPbufferContext> open(std::string& why)
    {
        std::unique_ptr<GlxPbufferContext> result(new GlxPbufferContext);
        try
        {
            result->display_ = visualization::HeadlessDisplay::acquire();
        }
        catch (const simox::Exception& e)
        {
            why = std::string("GLX pbuffer: no X display: ") + e.what();
            return nullptr;
        }
        // Probe once, so a display without GLX pbuffers is reported here and not at render time.
        osg::ref_ptr<osg::GraphicsContext> probe = result->makePbuffer(16, 16);
        if (!probe || !probe->realize())
        {
            why = "GLX pbuffer on " + result->display_->name() + ": OSG could not create or realize the pbuffer";
            return nullptr;
        }
        probe->close(true);
        result->description_ = "GLX pbuffer on X display " + result->display_->name() +
                               (result->display_->ownsServer() ? " (Xvfb started by Simox)" : "");
        return result;
    }

    osg::ref_ptr<osg::GraphicsContext> graphicsContext(int width, int height) override
    {
        osg::ref_ptr<osg::GraphicsContext> context = makePbuffer(width, height);
        if (!context)
            throw simox::Exception("osg: cannot create a GLX pbuffer on " + display_->name());
        return context;
    }
    void makeCurrent() override {} // the viewer makes its pbuffer current
    void release() override {}

  private:
    osg::ref_ptr<osg::GraphicsContext> makePbuffer(int width, int height) const
    {
        osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
        traits->readDISPLAY(); // HeadlessDisplay set $DISPLAY
        traits->setUndefinedScreenDetailsToDefaultScreen();
        traits->x = 0;
        traits->y = 0;
        traits->width = width;
        traits->height = height;
        traits->red = traits->green = traits->blue = 8;
        traits->alpha = 8;
        traits->depth = 24;
        traits->windowDecoration = false;
        traits->pbuffer = true;
        traits->doubleBuffer = false;
        traits->sharedContext = nullptr;
        return osg::GraphicsContext::createGraphicsContext(traits.get());
    }

    std::shared_ptr<visualization::HeadlessDisplay> display_;
};

} // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create()
{
    std::vector<std::string> attempts;
    // SIMOX_OSG_CONTEXT=glx skips EGL (to test the fallback, or where EGL misbehaves).
    const char* forced = std::getenv("SIMOX_OSG_CONTEXT");
    const std::string choice = forced ? forced : "";
#if SIMOX_OSG_HAVE_EGL
    if (choice != "glx")
    {
        if (auto context = tryEgl(attempts))
            return context;
    }
    else
        attempts.push_back("EGL: skipped (SIMOX_OSG_CONTEXT=glx)");
#else
    attempts.push_back("EGL: the plugin was built without EGL (libegl-dev missing)");
#endif
    if (choice != "egl")
    {
        std::string why;
        if (auto context = GlxPbufferContext::open(why))
            return context;
        attempts.push_back(why);
    }
    else
        attempts.push_back("GLX: skipped (SIMOX_OSG_CONTEXT=egl)");
    std::ostringstream message;
    message << "osg: no offscreen OpenGL context could be created; tried:";
    for (const std::string& attempt : attempts)
        message << "\n  - " << attempt;
    message << "\n(install libegl1 and libegl-mesa0 for EGL, or xvfb for the GLX fallback)";
    throw simox::Exception(message.str());
}

} // namespace simox::osgviz
