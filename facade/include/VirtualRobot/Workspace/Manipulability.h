#pragma once
// The manual's manipulability map (3.2.6): each cell keeps the best quality seen,
// round(255 * min(1, m / maxManip)) and at least 1.

#include <VirtualRobot/Workspace/PoseQualityManipulability.h>
#include <VirtualRobot/Workspace/WorkspaceRepresentation.h>

namespace VirtualRobot
{

class Manipulability;
using ManipulabilityPtr = std::shared_ptr<Manipulability>;

class SIMOX_FACADE_EXPORT Manipulability : public WorkspaceRepresentation
{
  public:
    explicit Manipulability(RobotPtr robot);

    void setManipulabilityMeasure(PoseQualityManipulabilityPtr measure);
    PoseQualityManipulabilityPtr getManipulabilityMeasure() const { return measure_; }
    void setMaxManipulability(float maxManip);
    float getMaxManipulability() const;

    /// Simox's checkForParameters: `steps` random configurations give the bounds (widened by
    /// 20 % / 5 %) and the largest measure value (needs a measure).
    bool checkForParameters(RobotNodeSetPtr rns, float steps, float storeMinBounds[6], float storeMaxBounds[6],
                            float& storeMaxManipulability, RobotNodePtr baseNode = RobotNodePtr(),
                            RobotNodePtr tcpNode = RobotNodePtr());
    /// Cells with at least `minNeighbors` non-zero face neighbours get the mean of them and themselves.
    void smooth(unsigned int minNeighbors = 1);

    void addPose(const Eigen::Matrix4f& globalPose) override;
    /// The measure's entry at the current configuration.
    int getCurrentEntry();

  protected:
    simox::workspace::MapKind kind() const override { return simox::workspace::MapKind::Manipulability; }
    void fill(const simox::workspace::FillRequest& request) override;
    void describe(simox::workspace::WorkspaceInfo& info) const override;
    void loaded(const simox::workspace::WorkspaceInfo& info) override;

    PoseQualityManipulabilityPtr measure_;
    float maxManip_ = 1.0f;
};

} // namespace VirtualRobot
