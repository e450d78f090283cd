#pragma once

#include <Eigen/Core>
#include <simox/core/guarded_call.hpp>
#include <simox/plugin/parameters.hpp>
#include <string>
#include <vector>

namespace simox::grasping
{

/// A point contact on the object surface, in object coordinates (mm).
struct GraspContact
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Unit normal pointing into the object (the direction the finger pushes).
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct GraspQualityInput
{
    std::vector<GraspContact> contacts;
    /// The object's centre of mass (mm): torques are taken about it.
    Eigen::Vector3d objectCenter = Eigen::Vector3d::Zero();
    /// Coulomb friction coefficient at every contact.
    double frictionCoefficient = 0.5;
};

struct GraspQualityResult
{
    /// The measure's value, larger is better; 0 for a grasp without force closure.
    double quality = 0.0;
    bool forceClosure = false;
};

/// Plugin kind "grasp-quality": rates a set of contacts. Measures declare their settings with
/// declareParam (plugin::Parameterized), set from a config's [grasp-quality.NAME] table.
class GraspQualityMeasure : public plugin::Parameterized<GraspQualityMeasure>
{
  public:
    static constexpr const char* kPluginKind = "grasp-quality";

    GraspQualityMeasure() = default;
    virtual ~GraspQualityMeasure() = default;

    virtual std::string name() const = 0;

    GraspQualityResult evaluate(const GraspQualityInput& input) const
    {
        return plugin::guardedCall(kPluginKind, name(), [&] { return doEvaluate(input); });
    }

  protected:
    virtual GraspQualityResult doEvaluate(const GraspQualityInput& input) const = 0;
};

} // namespace simox::grasping
