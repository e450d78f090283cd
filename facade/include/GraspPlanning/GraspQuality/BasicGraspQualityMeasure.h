#pragma once

#include <GraspPlanning/GraspStudio.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/MathTools.h>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/grasping/wrench_space_measures.hpp>

#include <memory>
#include <string>
#include <vector>

namespace GraspStudio
{

/// Rates the contacts of a grasp on one object (Simox's BasicGraspQualityMeasure: the contact
/// count; its subclasses the wrench space). A facade over a simox::grasping measure and a
/// GraspObject made from the object's collision model, which caches the object's preparation.
class SIMOX_FACADE_EXPORT BasicGraspQualityMeasure
{
  public:
    /// Throws VirtualRobotException for a null object or one without a collision model.
    explicit BasicGraspQualityMeasure(VirtualRobot::SceneObjectPtr object);
    virtual ~BasicGraspQualityMeasure();

    /// The contacts of a closed hand (EndEffector::closeActors); the object's pose is read now.
    virtual void setContactPoints(const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts);
    /// Contacts given directly: p on the object's surface and n its outward normal, both in
    /// the global frame (mm); force 0 counts as 1. (Simox ignored this overload's argument.)
    virtual void setContactPoints(const std::vector<VirtualRobot::MathTools::ContactPoint>& contacts);

    /// Sets contacts already in the object's frame and rates them (the planner's last grasp).
    void rate(const std::vector<simox::grasping::GraspContact>& contacts);
    /// Rates the contacts set last; returns the quality (also getGraspQuality()).
    virtual float calculateGraspQuality();
    /// The quality of the last calculateGraspQuality() (calculated now if there was none).
    virtual float getGraspQuality();
    /// Simox's isValid: for this measure, at least 2 contacts; for wrench spaces, force closure.
    virtual bool isValid();
    /// Why the last quality was 0 ("" otherwise).
    const std::string& getReason() const { return last_.reason; }
    virtual std::string getName();

    VirtualRobot::SceneObjectPtr getObject() const { return object_; }
    const std::vector<simox::grasping::GraspContact>& getContacts() const { return contacts_; }
    /// The engine measure and object this facade uses.
    std::shared_ptr<const simox::grasping::GraspQualityMeasure> measure() const { return measure_; }
    const simox::grasping::GraspObjectPtr& graspObject() const { return graspObject_; }

  protected:
    BasicGraspQualityMeasure(VirtualRobot::SceneObjectPtr object,
                             std::shared_ptr<simox::grasping::GraspQualityMeasure> measure);
    simox::grasping::GraspQualityResult evaluate();

    VirtualRobot::SceneObjectPtr object_;
    simox::grasping::GraspObjectPtr graspObject_;
    std::shared_ptr<simox::grasping::GraspQualityMeasure> measure_;
    std::vector<simox::grasping::GraspContact> contacts_;
    simox::grasping::GraspQualityResult last_;
    bool rated_ = false;
};

} // namespace GraspStudio
