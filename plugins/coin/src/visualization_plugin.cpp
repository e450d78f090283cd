// The descriptor that makes this library a visualization plugin named "coin".
#include <simox/plugin/library_pinning.hpp>
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/coin/coin_offscreen.hpp>

namespace
{

/// Coin3D rendering (SoGLRenderAction into an EGL pbuffer) behind the VisualizationBackend interface.
class CoinVisualizationBackend final : public simox::visualization::VisualizationBackend
{
  public:
    CoinVisualizationBackend()
    {
        // Coin and the GL driver keep exit handlers and static state: once a backend exists
        // this library stays loaded until the process ends.
        static const char anchorInThisLibrary = 0;
        simox::plugin::keepLibraryLoaded(&anchorInThisLibrary);
    }

    std::string name() const override { return "coin"; }

  protected:
    simox::visualization::Image
    doRender(const simox::visualization::DrawList& content,
             const simox::visualization::Camera& camera,
             const simox::visualization::RenderOptions& options) override
    {
        return simox::coin::renderOffscreen(content, camera, options);
    }
};

} // namespace

SIMOX_PLUGIN(simox::visualization::VisualizationBackend, CoinVisualizationBackend, "coin",
             "Coin3D (Open Inventor) offscreen rendering into an EGL pbuffer (no X server)");
