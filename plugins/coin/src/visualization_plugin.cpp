// The descriptor that makes this library a visualization plugin named "coin".
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/coin/coin_offscreen.hpp>

namespace
{

/// Coin3D's SoOffscreenRenderer behind the VisualizationBackend interface.
class CoinVisualizationBackend final : public simox::visualization::VisualizationBackend
{
  public:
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
             "Coin3D (Open Inventor) offscreen rendering through SoOffscreenRenderer and GLX");
