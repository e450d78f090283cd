#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugin/plugin_registry.hpp>

namespace simox::grasping
{

void registerBuiltinQualityMeasures(plugin::PluginRegistry& registry)
{
    using plugin::makeDescriptor;
    using plugin::PluginDescriptor;
    static constexpr PluginDescriptor kMeasures[] = {
        makeDescriptor<GraspQualityMeasure, WrenchSpaceQuality>(
            "wrench-space", "Ferrari-Canny epsilon of the grasp wrench space over the object's (qhull)"),
        makeDescriptor<GraspQualityMeasure, WrenchSpaceRawQuality>(
            "wrench-space-raw", "Ferrari-Canny epsilon of the grasp wrench space"),
        makeDescriptor<GraspQualityMeasure, WrenchSpaceSimoxQuality>(
            "wrench-space-simox", "Simox's GraspQualityMeasureWrenchSpace, quirks included"),
        makeDescriptor<GraspQualityMeasure, WrenchSpaceRawSimoxQuality>(
            "wrench-space-raw-simox", "Simox's GraspQualityMeasureWrenchSpaceNotNormalized"),
        makeDescriptor<GraspQualityMeasure, WrenchSpaceVolumeQuality>(
            "wrench-space-volume", "volume of the grasp wrench space over the object's"),
        makeDescriptor<GraspQualityMeasure, ForceClosureQuality>(
            "force-closure", "1 for a force-closure grasp, 0 otherwise"),
        makeDescriptor<GraspQualityMeasure, BasicQuality>(
            "basic", "Simox's BasicGraspQualityMeasure: min(1, contacts / 5)")};
    for (const PluginDescriptor& measure : kMeasures)
        registry.addBuiltin(measure);
}

} // namespace simox::grasping
