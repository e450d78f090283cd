#pragma once
// Drawing workspace maps into a backend-neutral DrawList (so every visualization plugin draws
// them): a reachability map as voxels coloured by entry, a cut through it, and a base-placement
// grid (WorkspaceGrid) as a heat map. Each drawing is one mesh whose triangles carry one of
// `levels` heat colours (TriMesh::triangleMaterial), so a map of a million positions is one item.

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <simox/visualization/draw_list.hpp>
#include <simox/workspace/workspace_grid.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace simox::visualization
{

/// The heat colour of t in [0, 1] (clamped): blue (0), cyan (0.25), green (0.5), yellow (0.75),
/// red (1), linear in between; alpha 1.
SIMOX_CORE_EXPORT geometry::Color heatColor(double t);

struct WorkspaceStyle
{
    /// Orientation cells (or grid cells) with an entry below this are ignored (>= 1).
    int minEntry = 1;
    /// Colour levels: value v of maximum m gets heatColor(round((levels - 1) * v / m) / (levels - 1))
    /// (levels 1: red only). In [1, 256].
    int levels = 16;
    float alpha = 1.0f;
    std::string name = "reachability";
};

/// What a drawing added.
struct WorkspaceDrawing
{
    std::size_t cells = 0;       ///< voxels or squares drawn
    std::uint64_t maxValue = 0;  ///< the value coloured red
    std::size_t triangles = 0;
};

/// The value of every (x,y,z) position of `map` (index spec.xyzIndex): the sum of its orientation
/// cells' entries that are >= minEntry (Simox's sumAngleReachabilities).
SIMOX_CORE_EXPORT std::vector<std::uint64_t> positionValues(const workspace::WorkspaceMap& map, int minEntry = 1);

/// Every position of value > 0 as a cube of the grid's cell size (max - min) / n per axis, at its
/// cell in the map's base frame placed by `baseGlobal`, coloured by value / the largest value.
/// Only the faces towards an empty (or outside) neighbour are drawn: the hull, as it is seen.
/// Nothing is added when no position has a value. Throws simox::Exception for a bad style.
SIMOX_CORE_EXPORT WorkspaceDrawing addReachabilityVoxels(DrawList& list, const workspace::WorkspaceMap& map,
                                                         const Pose& baseGlobal, const WorkspaceStyle& style = {});

/// A cut: the layer of positions whose cell on `axis` (0 x, 1 y, 2 z) contains `coordinate` (mm,
/// base frame) as squares in the plane axis = coordinate, each the cell's extent in the two other
/// axes, both sides drawn; coloured by value / the largest value in the layer. Throws
/// simox::Exception for an axis not in 0..2 or a coordinate outside the map's bounds on that axis
/// (saying the bounds).
SIMOX_CORE_EXPORT WorkspaceDrawing addReachabilityCut(DrawList& list, const workspace::WorkspaceMap& map,
                                                      const Pose& baseGlobal, int axis, double coordinate,
                                                      const WorkspaceStyle& style = {});

/// A base-placement grid as a heat map: every cell with entry >= style.minEntry as a square of
/// the grid's cell size in the plane z = `z` (world mm), coloured by entry / the grid's largest
/// entry, both sides drawn.
SIMOX_CORE_EXPORT WorkspaceDrawing addWorkspaceGridHeatMap(DrawList& list, const workspace::WorkspaceGrid& grid,
                                                           double z, const WorkspaceStyle& style = {});

} // namespace simox::visualization
