#include <simox/plugins/coin/coin_offscreen.hpp>
#include <simox/plugins/coin/coin_runtime.hpp>
#include <simox/plugins/coin/coin_scene_graph.hpp>

#include <simox/core/exception.hpp>

#include <Inventor/C/errors/debugerror.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/elements/SoGLCacheContextElement.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoEnvironment.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstring>
#include <memory>
#include <string>

namespace simox::coin
{

namespace viz = simox::visualization;

namespace
{

/// Unrefs on every path out, exceptions included.
struct NodeRef
{
    explicit NodeRef(SoNode* n) : node(n) { node->ref(); }
    ~NodeRef() { node->unref(); }
    NodeRef(const NodeRef&) = delete;
    NodeRef& operator=(const NodeRef&) = delete;
    SoNode* node;
};

std::string sizeText(const viz::RenderOptions& options)
{
    return std::to_string(options.width) + "x" + std::to_string(options.height);
}

[[noreturn]] void noContext(const std::string& why)
{
    throw simox::Exception(
        "coin renderer: no OpenGL context: " + why +
        " (the renderer uses EGL on Mesa's surfaceless platform; install libegl-mesa0 and "
        "libgl1-mesa-dri)");
}

/// An EGL display for offscreen GL without any window system: Mesa's surfaceless platform when
/// the EGL library offers it, else the default display. Opened once per process and kept, like
/// Coin's own GL glue state, which is cached per context id for the life of the process.
EGLDisplay eglDisplay()
{
    static EGLDisplay display = []
    {
        EGLDisplay found = EGL_NO_DISPLAY;
        const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        const auto platformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (clientExtensions != nullptr &&
            std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless") &&
            platformDisplay != nullptr)
            found = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (found != EGL_NO_DISPLAY && eglInitialize(found, &major, &minor))
            return found;
        found = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (found != EGL_NO_DISPLAY && eglInitialize(found, &major, &minor))
            return found;
        return EGL_NO_DISPLAY;
    }();
    return display;
}

/// A desktop-GL context and a pbuffer of the picture's size, current while this lives.
class EglPbuffer
{
  public:
    EglPbuffer(int width, int height)
    {
        display_ = eglDisplay();
        EGLint major = 0, minor = 0;
        // The platform display is one handle per process: another GL user (the osg plugin) may
        // have terminated it since; initialising an initialised display is a no-op.
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
            noContext("no EGL display (eglGetError " + std::to_string(eglGetError()) + ")");
        if (!eglBindAPI(EGL_OPENGL_API))
            noContext("EGL offers no desktop OpenGL");
        const EGLint attributes[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(display_, attributes, &config, 1, &count) || count < 1)
            noContext("no EGL config with an RGB pbuffer and a 24-bit depth buffer");
        const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        surface_ = eglCreatePbufferSurface(display_, config, size);
        if (surface_ == EGL_NO_SURFACE)
            noContext("eglCreatePbufferSurface failed for " + std::to_string(width) + "x" +
                      std::to_string(height) + " (eglGetError " + std::to_string(eglGetError()) +
                      ")");
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
        if (context_ == EGL_NO_CONTEXT)
        {
            eglDestroySurface(display_, surface_);
            noContext("eglCreateContext failed (eglGetError " + std::to_string(eglGetError()) +
                      ")");
        }
        if (!eglMakeCurrent(display_, surface_, surface_, context_))
        {
            eglDestroyContext(display_, context_);
            eglDestroySurface(display_, surface_);
            noContext("eglMakeCurrent failed (eglGetError " + std::to_string(eglGetError()) + ")");
        }
    }
    ~EglPbuffer()
    {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglDestroySurface(display_, surface_);
    }
    EglPbuffer(const EglPbuffer&) = delete;
    EglPbuffer& operator=(const EglPbuffer&) = delete;

  private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLSurface surface_ = EGL_NO_SURFACE;
    EGLContext context_ = EGL_NO_CONTEXT;
};

/// Coin's GL glue asks for the current GLX context on every new context and warns when there is
/// none; with EGL there never is. This drops that one warning while it lives and passes every
/// other message on to the handler that was installed before.
class GlxWarningFilter
{
  public:
    GlxWarningFilter()
    {
        previous_ = cc_debugerror_get_handler(&previousData_);
        cc_debugerror_set_handler_callback(&GlxWarningFilter::onMessage, this);
    }
    ~GlxWarningFilter() { cc_debugerror_set_handler_callback(previous_, previousData_); }
    GlxWarningFilter(const GlxWarningFilter&) = delete;
    GlxWarningFilter& operator=(const GlxWarningFilter&) = delete;

  private:
    static void onMessage(const cc_debugerror* error, void* data)
    {
        const auto* self = static_cast<GlxWarningFilter*>(data);
        const char* text = cc_string_get_text(cc_error_get_debug_string(&error->super));
        if (text != nullptr && std::strstr(text, "glxglue_isdirect") != nullptr)
            return;
        if (self->previous_ != nullptr)
            self->previous_(error, self->previousData_);
    }

    cc_debugerror_cb* previous_ = nullptr;
    void* previousData_ = nullptr;
};

/// Call with coinMutex() held.
viz::Image renderLocked(SoNode& content, const viz::Camera& camera,
                        const viz::RenderOptions& options)
{
    if (options.width <= 0 || options.height <= 0 || options.width > 16384 ||
        options.height > 16384)
        throw simox::Exception(
            "coin renderer: expected an image size from 1x1 to 16384x16384, got " +
            sizeText(options));
    initializeCoin();

    auto* root = new SoSeparator;
    NodeRef keep(root);
    root->addChild(makeCamera(camera, options.width, options.height));
    auto* environment = new SoEnvironment;
    environment->ambientIntensity = kAmbientIntensity;
    environment->ambientColor.setValue(1.0f, 1.0f, 1.0f);
    root->addChild(environment);
    root->addChild(makeHeadlight(camera));
    root->addChild(&content);

    const EglPbuffer context(options.width, options.height);
    const GlxWarningFilter quiet;
    glViewport(0, 0, options.width, options.height);
    glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    SoGLRenderAction action(
        SbViewportRegion(static_cast<short>(options.width), static_cast<short>(options.height)));
    // Coin caches display lists and textures per context id; every context here is new.
    action.setCacheContext(SoGLCacheContextElement::getUniqueCacheContext());
    action.setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
    action.apply(root);
    glFinish();

    viz::Image image(options.width, options.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        throw simox::Exception("coin renderer: OpenGL error " +
                                                  std::to_string(error) + " while drawing a " +
                                                  sizeText(options) + " image");
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        image.rgba[i] = 255;
    image.flipVertically(); // GL reads the bottom row first
    return image;
}

} // namespace

viz::Image renderOffscreen(SoNode& content, const viz::Camera& camera,
                           const viz::RenderOptions& options)
{
    std::lock_guard<std::mutex> lock(coinMutex());
    NodeRef keep(&content);
    return renderLocked(content, camera, options);
}

viz::Image renderOffscreen(const viz::DrawList& content, const viz::Camera& camera,
                           const viz::RenderOptions& options)
{
    std::lock_guard<std::mutex> lock(coinMutex());
    initializeCoin();
    NodeRef graph(toSceneGraph(content));
    return renderLocked(*graph.node, camera, options);
}

} // namespace simox::coin
