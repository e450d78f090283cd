#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/load_geometry.hpp>
#include <simox/geometry/mesh_operations.hpp>

#include <simox/core/exception.hpp>

#include <cmath>

namespace simox::geometry
{
namespace
{

PrimitiveShape scaledShape(const PrimitiveShape& shape, float s)
{
    if (const auto* b = std::get_if<Box>(&shape))
        return Box{b->width * s, b->height * s, b->depth * s};
    if (const auto* sp = std::get_if<Sphere>(&shape))
        return Sphere{sp->radius * s};
    const auto& c = std::get<Cylinder>(shape);
    return Cylinder{c.radius * s, c.height * s};
}

} // namespace

Geometry loadGeometry(const GeometrySource& source, const MeshLoaderSet& loaders,
                      const WarningSink& warnings)
{
    if (!source.files.empty() && !source.primitives.empty())
        throw simox::Exception(
            "Multiple visualization sources defined (files and primitives)");
    if (!std::isfinite(source.scaling) || source.scaling <= 0.0f)
        throw simox::Exception("geometry scaling must be finite and positive, got " +
                                                  std::to_string(source.scaling));
    Geometry geometry;
    for (const GeometryFile& file : source.files)
    {
        MeshLoadResult result = loaders.load(file.path, source.loadOptions);
        if (warnings)
            for (const Warning& w : result.warnings)
                warnings(w);
        geometry.loaders.push_back(result.loader);
        if (file.boundingBox)
            append(geometry.mesh, computeAABB(result.mesh).toMesh());
        else
            append(geometry.mesh, result.mesh);
    }
    if (!source.primitives.empty())
    {
        for (const PlacedPrimitive& p : source.primitives)
        {
            PlacedPrimitive scaled{scaledShape(p.shape, source.scaling), p.pose};
            scaled.pose.translation() *= source.scaling;
            geometry.primitives.push_back(scaled);
        }
        geometry.mesh = tessellate(geometry.primitives, source.tessellation);
    }
    else if (source.scaling != 1.0f)
        scaleInPlace(geometry.mesh, source.scaling);
    return geometry;
}

Geometry loadGeometry(const std::vector<GeometryFile>& files, const MeshLoaderSet& loaders,
                      float scaling, const WarningSink& warnings)
{
    GeometrySource source;
    source.files = files;
    source.scaling = scaling;
    return loadGeometry(source, loaders, warnings);
}

} // namespace simox::geometry
