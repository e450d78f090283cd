#pragma once
// Plugin kind "grasp-quality": rates the contacts of a grasp on an object. A measure may prepare
// something per object once (the object wrench space); the GraspObject caches it.

#include <simox/core/export.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/grasping/grasp_contact.hpp>
#include <simox/plugin/library_pinning.hpp>
#include <simox/plugin/parameters.hpp>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace simox::grasping
{

class GraspQualityMeasure;

/// What a measure computed once for one object (its wrench space, ...).
class ObjectPreparation
{
  public:
    virtual ~ObjectPreparation() = default;
};

/// The object grasps are rated on: its collision mesh (own frame, mm), the centre and size the
/// wrench-space measures normalise by, and the measures' preparations, each made once (on
/// first use, thread-safe) and kept with the object.
class SIMOX_CORE_EXPORT GraspObject
{
  public:
    /// Throws simox::Exception for a null mesh or one without triangles.
    explicit GraspObject(std::shared_ptr<const geometry::TriMesh> mesh, std::string name = "");

    const std::string& name() const { return name_; }
    const geometry::TriMesh& mesh() const { return *mesh_; }
    const std::shared_ptr<const geometry::TriMesh>& meshPtr() const { return mesh_; }
    /// Mean of the mesh's vertices (Simox's centre; not the volume centroid), mm.
    const Eigen::Vector3d& center() const { return center_; }
    /// Largest extent of the mesh's axis-aligned box, mm.
    double size() const { return size_; }

    /// The preparation of `measure` for this object (null when it needs none), made the first
    /// time a measure of the same name and parameters asks and then reused.
    std::shared_ptr<const ObjectPreparation> preparation(const GraspQualityMeasure& measure) const;
    /// How many preparations were made so far (tests check that the cache is used).
    std::size_t numberOfPreparations() const;

  private:
    std::string name_;
    std::shared_ptr<const geometry::TriMesh> mesh_;
    Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
    double size_ = 0.0;
    mutable std::mutex mutex_;
    mutable std::map<std::string, std::shared_ptr<const ObjectPreparation>> preparations_;
};

using GraspObjectPtr = std::shared_ptr<const GraspObject>;

struct GraspQualityInput
{
    std::vector<GraspContact> contacts;
    /// The object. Without one, objectCenter and objectSize describe it, and measures that
    /// normalise by the object's wrench space give 0 with a reason.
    const GraspObject* object = nullptr;
    /// Torques are taken about this point (mm; ignored when `object` is set).
    Eigen::Vector3d objectCenter = Eigen::Vector3d::Zero();
    /// Largest extent of the object (mm; ignored when `object` is set); torques are divided by
    /// half of it (0: not normalised).
    double objectSize = 0.0;
};

struct GraspQualityResult
{
    /// The measure's value, larger is better; 0 for a grasp the measure cannot rate.
    double quality = 0.0;
    bool forceClosure = false;
    /// Why the quality is 0 (too few contacts, a degenerate wrench space, ...); "" otherwise.
    std::string reason;
};

/// Measures declare their settings with declareParam (plugin::Parameterized), set from a
/// config's [grasp-quality.NAME] table. evaluate() and prepare() are const and thread-safe.
class SIMOX_CORE_EXPORT GraspQualityMeasure : public plugin::Parameterized<GraspQualityMeasure>
{
  public:
    static constexpr const char* kPluginKind = "grasp-quality";

    GraspQualityMeasure() = default;
    virtual ~GraspQualityMeasure() = default;

    virtual std::string name() const = 0;

    /// Rates the contacts. Bad contacts (too few, not finite) give quality 0 with a reason.
    GraspQualityResult evaluate(const GraspQualityInput& input) const
    {
        return plugin::guardedCall(kPluginKind, name(), [&] { return doEvaluate(input); });
    }

    /// What this measure needs of `object`, computed now; usually called through
    /// GraspObject::preparation, which caches it.
    std::shared_ptr<const ObjectPreparation> prepare(const GraspObject& object) const
    {
        // Cached beyond the measure's life (GraspObject): it keeps its own library loaded.
        return plugin::keepLibraryWhileAlive(
            plugin::guardedCall(kPluginKind, name(), [&] { return doPrepare(object); }));
    }

    /// The cache key of prepare()'s result: the name and every parameter's value.
    std::string preparationKey() const;

  protected:
    virtual GraspQualityResult doEvaluate(const GraspQualityInput& input) const = 0;
    virtual std::shared_ptr<const ObjectPreparation> doPrepare(const GraspObject& object) const
    {
        (void)object;
        return nullptr;
    }
};

} // namespace simox::grasping
