#include <simox/core/exception.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/plugin/option_value.hpp>

#include <cstdio>
#include <limits>
#include <utility>

namespace simox::grasping
{

GraspObject::GraspObject(std::shared_ptr<const geometry::TriMesh> mesh, std::string name)
    : name_(std::move(name)), mesh_(std::move(mesh))
{
    SIMOX_THROW_IF(!mesh_, "grasp object '" + name_ + "': expected a collision mesh, got none");
    SIMOX_THROW_IF(mesh_->triangles.empty() || mesh_->vertices.empty(),
                   "grasp object '" + name_ +
                       "': expected a collision mesh with triangles, got " +
                       std::to_string(mesh_->triangles.size()) + " triangles");
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const Eigen::Vector3f& v : mesh_->vertices)
    {
        SIMOX_THROW_IF(!v.allFinite(), "grasp object '" + name_ + "': a vertex is not finite");
        const Eigen::Vector3d p = v.cast<double>();
        center_ += p;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    center_ /= static_cast<double>(mesh_->vertices.size());
    size_ = (hi - lo).maxCoeff();
}

std::shared_ptr<const ObjectPreparation>
GraspObject::preparation(const GraspQualityMeasure& measure) const
{
    const std::string key = measure.preparationKey();
    // Held while preparing: a second thread asking for the same object waits instead of
    // computing the same wrench space again.
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = preparations_.find(key);
    if (found != preparations_.end())
        return found->second;
    std::shared_ptr<const ObjectPreparation> made = measure.prepare(*this);
    preparations_.emplace(key, made);
    return made;
}

std::size_t GraspObject::numberOfPreparations() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return preparations_.size();
}

std::string GraspQualityMeasure::preparationKey() const
{
    std::string key = name();
    for (const plugin::ParameterInfo& p : params())
    {
        // Doubles at full precision: two settings that differ in the 7th digit are two keys.
        char text[32];
        if (const double* d = std::get_if<double>(&p.value))
            std::snprintf(text, sizeof text, "%.17g", *d);
        key += ";" + p.name + "=" +
               (std::holds_alternative<double>(p.value) ? std::string(text)
                                                        : plugin::optionToString(p.value));
    }
    return key;
}

} // namespace simox::grasping
