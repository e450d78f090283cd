#pragma once
// The manual's workspace base class (3.2.6): a 6-D grid over TCP poses relative to a base node,
// held as the engine's simox::workspace::WorkspaceMap and filled by the engine's free functions
// (all cores, per-block seeds: the same map on any number of threads).

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <simox/workspace/workspace_fill.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace VirtualRobot
{

class WorkspaceRepresentation;
using WorkspaceRepresentationPtr = std::shared_ptr<WorkspaceRepresentation>;

class SIMOX_FACADE_EXPORT WorkspaceRepresentation : public std::enable_shared_from_this<WorkspaceRepresentation>
{
  public:
    enum eOrientationType
    {
        RPY,
        EulerXYZ,
        EulerXYZExtrinsic,
        Hopf
    };

    struct WorkspaceCut2D
    {
        Eigen::Matrix4f referenceGlobalPose = Eigen::Matrix4f::Identity();
        Eigen::MatrixXi entries;
        float minBounds[2] = {0, 0};
        float maxBounds[2] = {0, 0};
        float cellSize = 0; ///< mm (an addition: the cut's cells are cellSize wide from minBounds)
    };
    using WorkspaceCut2DPtr = std::shared_ptr<WorkspaceCut2D>;

    struct WorkspaceCut2DTransformation
    {
        int value = 0;
        Eigen::Matrix4f transformation = Eigen::Matrix4f::Identity();
    };
    using WorkspaceCut2DTransformationPtr = std::shared_ptr<WorkspaceCut2DTransformation>;

    explicit WorkspaceRepresentation(RobotPtr robot);
    virtual ~WorkspaceRepresentation();

    /// Orientation parametrisation of new maps (before initialize; files decide their own).
    void setOrientationType(eOrientationType type);

    /// The grid over `nodeSet`'s TCP poses relative to `baseNode` (world when null). Throws
    /// VirtualRobotException for a set that is not a chain, a base node inside the set, steps
    /// <= 0, inverted bounds, or a grid too large for the memory. The collision sets (may be
    /// null) are checked against each other when addRandomTCPPoses checks self-collisions.
    virtual void initialize(RobotNodeSetPtr nodeSet, float discretizeStepTranslation, float discretizeStepRotation,
                            const float minBounds[6], const float maxBounds[6],
                            SceneObjectSetPtr staticCollisionModel = SceneObjectSetPtr(),
                            SceneObjectSetPtr dynamicCollisionModel = SceneObjectSetPtr(),
                            RobotNodePtr baseNode = RobotNodePtr(), RobotNodePtr tcpNode = RobotNodePtr(),
                            bool adjustOnOverflow = true);

    /// `loops` random configurations of the set, their TCP poses added (in parallel when
    /// numThreads > 1; the same map for any number of threads). The seed advances per call.
    virtual void addRandomTCPPoses(unsigned int loops, bool checkForSelfCollisions = true);
    virtual void addRandomTCPPoses(unsigned int loops, unsigned int numThreads, bool checkForSelfCollisions = true);
    /// The TCP's current pose.
    virtual void addCurrentTCPPose();
    /// A global TCP pose (the base node's current pose is used to express it).
    virtual void addPose(const Eigen::Matrix4f& globalPose);
    /// The seed of the next addRandomTCPPoses call.
    void setRandomSeed(std::uint64_t seed) { seed_ = seed; }

    void save(const std::string& filename);
    /// Reads a Simox binary file; throws when its robot type differs or its node set, TCP or base
    /// node does not exist on this robot.
    void load(const std::string& filename);
    void print() const;
    void clear();

    bool isCovered(const Eigen::Matrix4f& globalPose) const;
    bool isReachable(const Eigen::Matrix4f& globalPose) const { return isCovered(globalPose); }
    int getEntry(const Eigen::Matrix4f& globalPose) const;
    bool getVoxelFromPose(const Eigen::Matrix4f& globalPose, unsigned int v[6]) const;
    Eigen::Matrix4f getPoseFromVoxel(const unsigned int v[6], bool transformToGlobalPose = true) const;
    int getVoxelEntry(unsigned int a, unsigned int b, unsigned int c, unsigned int d, unsigned int e,
                      unsigned int f) const;
    int getMaxEntry() const;
    int getNumVoxels(int dim) const;
    float getMinBound(int dim) const;
    float getMaxBound(int dim) const;
    /// Number of filled 6-D cells.
    int getNumFilledVoxels() const;
    int getNumCollisionConfigs() const;
    int getBuildUpLoops() const;

    /// A random reachable pose (global), from up to 10000 random cells; throws when none found.
    Eigen::Matrix4f sampleReachablePose();
    WorkspaceCut2DPtr createCut(const Eigen::Matrix4f& referencePose, float cellSize, bool sumAngles = false) const;
    std::vector<WorkspaceCut2DTransformationPtr> createCutTransformations(const WorkspaceCut2DPtr& cutXY,
                                                                          RobotNodePtr referenceNode = RobotNodePtr()) const;
    void fillHoles(unsigned int minNeighbors = 1);
    void binarize();
    void computeVolumeInformation(long& filledVoxels, long& borderVoxels, double& filledVolumeM3,
                                  double& borderVolumeM3) const;
    /// The map's x/y/z bounds in global coordinates (the base node's current pose applied).
    void getWorkspaceExtends(Eigen::Vector3f& minBB, Eigen::Vector3f& maxBB) const;
    float getDiscretizeParameterTranslation() const;
    float getDiscretizeParameterRotation() const;

    RobotPtr getRobot() const { return robot_; }
    RobotNodeSetPtr getNodeSet() const { return nodeSet_; }
    RobotNodePtr getTCP() const;
    RobotNodePtr getBaseNode() const;
    /// The global pose of the map's frame (base node or identity).
    Eigen::Matrix4f getToGlobalTransformation() const;

    /// The engine's map and chain (for batch queries and the tools).
    const simox::workspace::WorkspaceMap& map() const;
    simox::workspace::WorkspaceMap& map();
    const simox::workspace::WorkspaceChain& chain() const;

  protected:
    virtual simox::workspace::MapKind kind() const = 0;
    /// Fills `loops` poses with the engine (the subclass picks counts or manipulability).
    virtual void fill(const simox::workspace::FillRequest& request) = 0;
    /// The map's header fields of this class (Manipulability adds its measure).
    virtual void describe(simox::workspace::WorkspaceInfo& info) const;
    virtual void loaded(const simox::workspace::WorkspaceInfo& info);
    void requireInitialized(const char* what) const;
    simox::Pose toBase(const Eigen::Matrix4f& globalPose) const;
    /// Counts one added pose in info() (loops, achieved bounds); v is its voxel, false outside the grid.
    bool recordPose(const Eigen::Matrix4f& globalPose, simox::workspace::Voxel& v);
    simox::Pose baseGlobal() const;

    RobotPtr robot_;
    RobotNodeSetPtr nodeSet_;
    SceneObjectSetPtr staticCollision_, dynamicCollision_;
    std::optional<simox::workspace::WorkspaceChain> chain_;
    std::unique_ptr<simox::workspace::WorkspaceMap> map_;
    simox::workspace::OrientationType orientation_ = simox::workspace::OrientationType::Hopf;
    bool adjustOnOverflow_ = true;
    std::uint64_t seed_ = 0;
    std::mt19937_64 random_{0};
};

} // namespace VirtualRobot
