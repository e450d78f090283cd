#include "offscreen_context.hpp"

#include <simox/core/exception.hpp>
#include <simox/plugins/osg/osg_backend.hpp>
#include <simox/plugins/osg/osg_scene_graph.hpp>
#include <simox/plugin/library_pinning.hpp>

#include <osg/Image>
#include <osgViewer/Viewer>

#include <cstdint>
#include <cstring>
#include <mutex>

namespace simox::osgviz
{
namespace
{

/// OSG's global GL bookkeeping (context ids, deleted-object lists) and the one current EGL
/// context per thread make GL work simplest to reason about when only one render runs at a time.
std::mutex& glMutex()
{
    static std::mutex mutex;
    return mutex;
}

/// Releases the offscreen context on every way out of a render.
struct CurrentContext
{
    explicit CurrentContext(OffscreenContext& c) : context(c) { context.makeCurrent(); }
    ~CurrentContext() { context.release(); }
    CurrentContext(const CurrentContext&) = delete;
    CurrentContext& operator=(const CurrentContext&) = delete;
    OffscreenContext& context;
};

/// Averages factor x factor blocks of `large` (whose size is a multiple of factor).
visualization::Image downsample(const visualization::Image& large, int factor)
{
    visualization::Image small(large.width / factor, large.height / factor);
    const int area = factor * factor;
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
        {
            int sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx)
                {
                    const std::uint8_t* p = large.pixel(x * factor + dx, y * factor + dy);
                    for (int c = 0; c < 4; ++c)
                        sum[c] += p[c];
                }
            std::uint8_t* q = small.pixel(x, y);
            for (int c = 0; c < 4; ++c)
                q[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
        }
    return small;
}

} // namespace

OsgBackend::OsgBackend()
{
    // OSG's registries and the GL driver keep exit handlers and static state: once a backend
    // exists this library (and with it OSG and EGL) stays loaded until the process ends.
    static const char anchorInThisLibrary = 0;
    simox::plugin::keepLibraryLoaded(&anchorInThisLibrary);
}
OsgBackend::~OsgBackend()
{
    std::lock_guard<std::mutex> lock(glMutex());
    context_.reset();
}

OffscreenContext& OsgBackend::context()
{
    if (!context_)
    {
        if (!contextError_.empty())
            throw simox::Exception(contextError_);
        try
        {
            context_ = OffscreenContext::create();
        }
        catch (const simox::Exception& e)
        {
            contextError_ = e.what();
            throw;
        }
    }
    return *context_;
}

std::string OsgBackend::contextDescription()
{
    std::lock_guard<std::mutex> lock(glMutex());
    return context().description();
}

visualization::Image OsgBackend::doRender(const visualization::DrawList& content, const visualization::Camera& camera,
                                          const visualization::RenderOptions& options)
{
    constexpr int kMaximumSize = 16384;
    if (options.width <= 0 || options.height <= 0 || options.width > kMaximumSize || options.height > kMaximumSize)
        throw simox::Exception("osg: image size " + std::to_string(options.width) + "x" +
                                                  std::to_string(options.height) + " is not in 1.." +
                                                  std::to_string(kMaximumSize));
    // Antialiasing by supersampling: render `factor` times larger and average factor x factor
    // blocks. OSG 3.6's multisampled FBO with an image attachment comes out incomplete on Mesa
    // (GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT, OSG then silently drops to one sample), while a
    // larger FBO works everywhere.
    int factor = 1;
    while (factor * factor < options.samples && factor < 4)
        ++factor;
    while (factor > 1 && (options.width * factor > kMaximumSize || options.height * factor > kMaximumSize))
        --factor;
    const int width = options.width * factor;
    const int height = options.height * factor;
    // Build the scene before taking the lock: it needs no GL.
    osg::ref_ptr<osg::Node> scene = addDefaultLighting(toSceneGraph(content));

    std::lock_guard<std::mutex> lock(glMutex());
    OffscreenContext& offscreen = context();
    CurrentContext current(offscreen);

    osg::ref_ptr<osg::Image> pixels = new osg::Image;
    pixels->allocateImage(width, height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    {
        osg::ref_ptr<osgViewer::Viewer> viewer = new osgViewer::Viewer;
        viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
        viewer->setLightingMode(osg::View::NO_LIGHT); // addDefaultLighting() lights the scene
        viewer->setKeyEventSetsDone(0);
        osg::ref_ptr<osg::GraphicsContext> graphics = offscreen.graphicsContext(width, height);
        osg::Camera* osgCamera = viewer->getCamera();
        osgCamera->setGraphicsContext(graphics.get());
        applyCamera(*osgCamera, camera, width, height);
        setBackground(*osgCamera, options.background);
        osgCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
        osgCamera->attach(osg::Camera::COLOR_BUFFER, pixels.get());
        osgCamera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
        viewer->setSceneData(scene.get());
        viewer->realize();
        if (!viewer->isRealized())
            throw simox::Exception("osg: the viewer could not be realized on " +
                                                      offscreen.description());
        viewer->frame();
        // Free this render's GL objects while the context is still current.
        graphics->close(true);
    }

    visualization::Image image(width, height);
    const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
    for (int row = 0; row < height; ++row)
        std::memcpy(image.pixel(0, row), pixels->data(0, static_cast<unsigned int>(row)), rowBytes);
    image.flipVertically(); // GL rows start at the bottom
    return factor == 1 ? image : downsample(image, factor);
}

} // namespace simox::osgviz
