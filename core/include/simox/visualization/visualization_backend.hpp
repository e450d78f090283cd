#pragma once

#include <simox/core/guarded_call.hpp>
#include <simox/plugin/parameters.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/draw_list.hpp>
#include <simox/visualization/image.hpp>

#include <string>

namespace simox::visualization
{

/// What a picture looks like beyond its content.
struct RenderOptions
{
    int width = 800;
    int height = 600;
    geometry::Color background{1.0f, 1.0f, 1.0f, 1.0f};
    /// Multisampling; backends may ignore it where the context cannot do it.
    int samples = 0;
};

/// Plugin kind "visualization": turns a DrawList into pixels without a window (tests, tools,
/// `simox render`). Interactive viewing uses the backend's own scene graph (OSGVisualization,
/// CoinVisualization) through the plugin's public headers.
///
/// render() may be called from any thread; a backend serialises its GL work internally if it
/// must. It throws simox::Exception (naming the plugin) when no GL context can be had.
///
/// Backends declare their settings with declareParam (plugin::Parameterized), set from a
/// config's [visualization.NAME] table.
class VisualizationBackend : public plugin::Parameterized<VisualizationBackend>
{
  public:
    static constexpr const char* kPluginKind = "visualization";

    VisualizationBackend() = default;
    virtual ~VisualizationBackend() = default;

    virtual std::string name() const = 0;

    Image render(const DrawList& content, const Camera& camera, const RenderOptions& options)
    {
        return plugin::guardedCall(kPluginKind, name(),
                                   [&] { return doRender(content, camera, options); });
    }

  protected:
    virtual Image doRender(const DrawList& content, const Camera& camera,
                           const RenderOptions& options) = 0;
};

} // namespace simox::visualization
