#include <algorithm>
#include <simox/collision/collision_backend.hpp>
#include <simox/geometry/mesh_loader.hpp>
#include <simox/geometry/obj_loader.hpp>
#include <simox/geometry/stl_loader.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/physics/physics_engine.hpp>
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/visualization/visualization_backend.hpp>

namespace simox::plugin
{

namespace
{

template <class Interface>
PluginParameters describe(Interface& object, const Config& config, const std::string& name)
{
    applyOptions(object, config, name);
    PluginParameters result;
    result.kind = Interface::kPluginKind;
    result.name = name;
    const auto entries = config.optionEntries(Interface::kPluginKind, name);
    for (ParameterInfo& info : object.params())
    {
        PluginParameter parameter;
        auto found = entries.find(info.name);
        if (found != entries.end())
            parameter.origin = found->second.origin;
        parameter.info = std::move(info);
        result.parameters.push_back(std::move(parameter));
    }
    return result;
}

template <class Interface>
void describeKind(PluginRegistry& registry, const Config& config,
                  std::vector<PluginParameters>& out)
{
    for (const std::string& name : registry.names(Interface::kPluginKind))
    {
        std::shared_ptr<Interface> object;
        try
        {
            object = registry.create<Interface>(name);
        }
        catch (const simox::Exception& e)
        {
            // A throwing factory: the registry now lists it as refused, with the reason.
            PluginParameters failed;
            failed.kind = Interface::kPluginKind;
            failed.name = name;
            failed.available = false;
            failed.error = e.what();
            out.push_back(std::move(failed));
            continue;
        }
        out.push_back(describe(*object, config, name));
    }
}

} // namespace

std::vector<PluginParameters> describePluginParameters(PluginRegistry& registry,
                                                       const Config& config)
{
    std::vector<PluginParameters> result;
    describeKind<collision::CollisionBackend>(registry, config, result);
    // The STL and OBJ readers are part of every loader set (MeshLoaderSet), not registry entries.
    if (!registry.contains(geometry::MeshLoader::kPluginKind, "stl"))
    {
        geometry::StlLoader stl;
        result.push_back(describe(stl, config, "stl"));
    }
    if (!registry.contains(geometry::MeshLoader::kPluginKind, "obj"))
    {
        geometry::ObjLoader obj;
        result.push_back(describe(obj, config, "obj"));
    }
    describeKind<geometry::MeshLoader>(registry, config, result);
    describeKind<visualization::VisualizationBackend>(registry, config, result);
    describeKind<ik::IkSolverPlugin>(registry, config, result);
    describeKind<planning::Planner>(registry, config, result);
    describeKind<grasping::GraspQualityMeasure>(registry, config, result);
    describeKind<physics::PhysicsEngine>(registry, config, result);

    // A table for a plugin that is not here (not installed on this machine, or a misspelt
    // name) cannot be checked: listed with its values, the plugins found and any refusal.
    const std::vector<std::string>& kinds = Config::standardKinds();
    const std::size_t available = result.size();
    for (const auto& [key, entry] : config.entries())
    {
        const std::size_t dot = key.find('.');
        const std::size_t last = key.rfind('.');
        if (dot == std::string::npos || last == dot || entry.origin.builtInDefault())
            continue;
        const std::string kind = key.substr(0, dot);
        const std::string name = key.substr(dot + 1, last - dot - 1);
        if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
            continue;
        auto same = [&](const PluginParameters& p) { return p.kind == kind && p.name == name; };
        if (std::any_of(result.begin(), result.begin() + static_cast<std::ptrdiff_t>(available),
                        same))
            continue;
        auto missing = std::find_if(result.begin(), result.end(), same);
        if (missing == result.end())
        {
            std::string found;
            for (std::size_t i = 0; i < available; ++i)
                if (result[i].kind == kind)
                    found += (found.empty() ? "" : ", ") + result[i].name;
            PluginParameters absent;
            absent.kind = kind;
            absent.name = name;
            absent.available = false;
            absent.error = "no " + kind + " plugin named '" + name + "' was found (found: " +
                           (found.empty() ? std::string("(none)") : found) + ")" +
                           registry.refusalsFor(kind, name) + "; its options are not checked";
            result.push_back(std::move(absent));
            missing = result.end() - 1;
        }
        PluginParameter unchecked;
        unchecked.info.name = key.substr(last + 1);
        unchecked.info.value = entry.value;
        unchecked.info.defaultValue = entry.value;
        unchecked.origin = entry.origin;
        missing->parameters.push_back(std::move(unchecked));
    }
    return result;
}

} // namespace simox::plugin
