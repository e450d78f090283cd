#pragma once

#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// A free object of a scene with a stored pose: a table, a wall, a box.
class SIMOX_FACADE_EXPORT Obstacle : public SceneObject
{
  public:
    Obstacle(const std::string& name, VisualizationNodePtr visualization = {},
             CollisionModelPtr collisionModel = {}, const Physics& physics = {});
    ~Obstacle() override;

    /// A box centred on its frame: width along x, height along y, depth along z (mm).
    static ObstaclePtr createBox(float width, float height, float depth,
                                 const simox::geometry::Color& color = {},
                                 const std::string& name = "Box");
    /// A sphere centred on its frame (mm), tessellated.
    static ObstaclePtr createSphere(float radius, const simox::geometry::Color& color = {},
                                    const std::string& name = "Sphere");
    /// A cylinder centred on its frame, axis along y (mm), tessellated.
    static ObstaclePtr createCylinder(float radius, float height,
                                      const simox::geometry::Color& color = {},
                                      const std::string& name = "Cylinder");
    /// An obstacle whose visual and collision geometry is `mesh`.
    static ObstaclePtr createFromMesh(const std::string& name,
                                      std::shared_ptr<const simox::geometry::TriMesh> mesh);

    /// The exact primitive shapes, when the obstacle was made from primitives (for collision
    /// backends with native shapes); empty otherwise.
    const std::vector<simox::geometry::PlacedPrimitive>& getPrimitives() const
    {
        return primitives_;
    }
    void setPrimitives(std::vector<simox::geometry::PlacedPrimitive> primitives)
    {
        primitives_ = std::move(primitives);
    }

    /// The file the obstacle was loaded from ("" when made in code).
    const std::string& getFilename() const { return filename_; }
    void setFilename(const std::string& filename) { filename_ = filename; }

    /// A copy at the same pose with its own visualization and collision model (meshes shared).
    ObstaclePtr clone(const std::string& newName = "") const;

  protected:
    /// Copies pose, geometry, physics, primitives and filename into `copy`.
    void copyInto(Obstacle& copy) const;

    std::vector<simox::geometry::PlacedPrimitive> primitives_;
    std::string filename_;
};

} // namespace VirtualRobot
