#include <VirtualRobot/Workspace/Manipulability.h>
#include <VirtualRobot/Workspace/PoseQualityExtendedManipulability.h>
#include <VirtualRobot/Workspace/Reachability.h>
#include <VirtualRobot/Workspace/WorkspaceRepresentation.h>

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>
#include <simox/workspace/workspace_file.hpp>
#include <simox/workspace/workspace_queries.hpp>

#include <cmath>
#include <iostream>
#include <thread>

namespace VirtualRobot
{

namespace ws = simox::workspace;
using simox::math::fromMatrix4f;
using simox::math::toMatrix4f;

namespace
{

std::vector<simox::model::NodeIndex> nodesOf(const SceneObjectSetPtr& set)
{
    std::vector<simox::model::NodeIndex> nodes;
    if (!set)
        return nodes;
    for (const SceneObjectPtr& o : set->getSceneObjects())
        if (auto node = std::dynamic_pointer_cast<RobotNode>(o))
            nodes.push_back(node->getIndex());
    return nodes;
}

ws::OrientationType toEngine(WorkspaceRepresentation::eOrientationType t)
{
    switch (t)
    {
    case WorkspaceRepresentation::RPY:
        return ws::OrientationType::RPY;
    case WorkspaceRepresentation::EulerXYZ:
        return ws::OrientationType::EulerXYZ;
    case WorkspaceRepresentation::EulerXYZExtrinsic:
        return ws::OrientationType::EulerXYZExtrinsic;
    case WorkspaceRepresentation::Hopf:
        break;
    }
    return ws::OrientationType::Hopf;
}

} // namespace

WorkspaceRepresentation::WorkspaceRepresentation(RobotPtr robot) : robot_(std::move(robot))
{
    if (!robot_)
        throw VirtualRobotException("WorkspaceRepresentation: no robot");
}

WorkspaceRepresentation::~WorkspaceRepresentation() = default;

void WorkspaceRepresentation::setOrientationType(eOrientationType type)
{
    orientation_ = toEngine(type);
}

void WorkspaceRepresentation::initialize(RobotNodeSetPtr nodeSet, float discretizeStepTranslation,
                                         float discretizeStepRotation, const float minBounds[6],
                                         const float maxBounds[6], SceneObjectSetPtr staticCollisionModel,
                                         SceneObjectSetPtr dynamicCollisionModel, RobotNodePtr baseNode,
                                         RobotNodePtr tcpNode, bool adjustOnOverflow)
{
    if (!nodeSet)
        throw VirtualRobotException("WorkspaceRepresentation::initialize: no node set");
    if (!robot_->getRobotNodeSet(nodeSet->getName()))
        throw VirtualRobotException("WorkspaceRepresentation::initialize: node set '" + nodeSet->getName() +
                                    "' is not one of robot '" + robot_->getType() + "'");
    ws::WorkspaceChain chain = ws::WorkspaceChain::make(robot_->modelPtr(), nodeSet->getName(),
                                                        tcpNode ? tcpNode->getName() : "",
                                                        baseNode ? baseNode->getName() : "");
    ws::Vector6f lo, hi;
    for (std::size_t k = 0; k < 6; ++k)
    {
        lo[k] = minBounds[k];
        hi[k] = maxBounds[k];
    }
    const ws::WorkspaceGridSpec spec =
        ws::WorkspaceGridSpec::make(discretizeStepTranslation, discretizeStepRotation, lo, hi, orientation_);
    ws::checkMemory(spec, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), kind());
    staticCollision_ = std::move(staticCollisionModel);
    dynamicCollision_ = std::move(dynamicCollisionModel);
    chain.staticCollisionSet = staticCollision_ ? staticCollision_->getName() : "";
    chain.dynamicCollisionSet = dynamicCollision_ ? dynamicCollision_->getName() : "";
    nodeSet_ = std::move(nodeSet);
    chain_ = std::move(chain);
    map_ = std::make_unique<ws::WorkspaceMap>(spec);
    describe(map_->info());
    adjustOnOverflow_ = adjustOnOverflow;
}

void WorkspaceRepresentation::describe(ws::WorkspaceInfo& info) const
{
    const std::int64_t loops = info.buildUpLoops, rejected = info.collisionConfigs;
    const ws::Vector6f amin = info.achievedMin, amax = info.achievedMax;
    info = chain_->describe(kind());
    info.buildUpLoops = loops;
    info.collisionConfigs = rejected;
    info.achievedMin = amin;
    info.achievedMax = amax;
}

void WorkspaceRepresentation::loaded(const ws::WorkspaceInfo&) {}

void WorkspaceRepresentation::requireInitialized(const char* what) const
{
    if (!map_ || !chain_)
        throw VirtualRobotException(std::string("WorkspaceRepresentation::") + what +
                                    ": not initialized (call initialize or load first)");
}

void WorkspaceRepresentation::addRandomTCPPoses(unsigned int loops, bool checkForSelfCollisions)
{
    addRandomTCPPoses(loops, 1, checkForSelfCollisions);
}

void WorkspaceRepresentation::addRandomTCPPoses(unsigned int loops, unsigned int numThreads,
                                                bool checkForSelfCollisions)
{
    requireInitialized("addRandomTCPPoses");
    ws::FillRequest request;
    request.samples = loops;
    request.seed = seed_++;
    request.threads = static_cast<int>(std::max(1u, numThreads));
    request.adjustOnOverflow = adjustOnOverflow_;
    request.checkSelfCollisions = checkForSelfCollisions && staticCollision_ && dynamicCollision_;
    if (request.checkSelfCollisions && !chain_->world)
        chain_->setCollisionCheck(
            buildCollisionWorld(*robot_, CollisionChecker::getGlobalCollisionChecker()->getBackend()),
            nodesOf(staticCollision_), nodesOf(dynamicCollision_), staticCollision_->getName(),
            dynamicCollision_->getName());
    fill(request);
}

simox::Pose WorkspaceRepresentation::baseGlobal() const
{
    if (!chain_ || chain_->base == simox::model::kNoIndex)
        return simox::Pose::Identity();
    return robot_->data().globalPose(chain_->base);
}

simox::Pose WorkspaceRepresentation::toBase(const Eigen::Matrix4f& globalPose) const
{
    return baseGlobal().inverse(Eigen::Isometry) * fromMatrix4f(globalPose);
}

void WorkspaceRepresentation::addCurrentTCPPose()
{
    requireInitialized("addCurrentTCPPose");
    addPose(toMatrix4f(robot_->data().globalPose(chain_->tcp)));
}

bool WorkspaceRepresentation::recordPose(const Eigen::Matrix4f& globalPose, ws::Voxel& v)
{
    const ws::Vector6f x = ws::poseToVector(toBase(globalPose), map_->spec().orientation);
    ws::FillResult r;
    r.posesAdded = 1;
    r.any = true;
    r.achievedMin = r.achievedMax = x;
    ws::recordFill(*map_, r);
    return map_->spec().voxelOf(x, v);
}

void WorkspaceRepresentation::addPose(const Eigen::Matrix4f& globalPose)
{
    requireInitialized("addPose");
    ws::Voxel v;
    if (recordPose(globalPose, v))
        map_->increment(v, adjustOnOverflow_);
}

void WorkspaceRepresentation::save(const std::string& filename)
{
    requireInitialized("save");
    describe(map_->info());
    ws::saveWorkspace(*map_, filename);
}

void WorkspaceRepresentation::load(const std::string& filename)
{
    ws::WorkspaceMap m = ws::loadWorkspace(filename);
    const ws::WorkspaceInfo& info = m.info();
    if (info.kind != kind())
        throw VirtualRobotException(filename + ": a " +
                                    (info.kind == ws::MapKind::Manipulability ? "manipulability" : "reachability") +
                                    " file, expected a " +
                                    (kind() == ws::MapKind::Manipulability ? "manipulability" : "reachability") + " file");
    if (info.robotType != robot_->getType())
        throw VirtualRobotException(filename + ": the map is of robot type '" + info.robotType + "', this robot is '" +
                                    robot_->getType() + "'");
    RobotNodeSetPtr set = robot_->getRobotNodeSet(info.nodeSet);
    if (!set)
        throw VirtualRobotException(filename + ": robot '" + robot_->getType() + "' has no node set '" + info.nodeSet +
                                    "'");
    ws::WorkspaceChain chain = ws::WorkspaceChain::make(robot_->modelPtr(), info.nodeSet, info.tcp, info.base);
    if (!info.jointLimits.empty())
    {
        if (static_cast<Eigen::Index>(info.jointLimits.size()) != chain.group.size())
            std::cerr << "Warning: " << filename << ": " << info.jointLimits.size() << " joint limits in the file, node set '"
                      << info.nodeSet << "' has " << chain.group.size() << " joints\n";
        else
            for (Eigen::Index j = 0; j < chain.group.size(); ++j)
                if (std::abs(info.jointLimits[static_cast<std::size_t>(j)].first - chain.group.lo[j]) > 0.01 ||
                    std::abs(info.jointLimits[static_cast<std::size_t>(j)].second - chain.group.hi[j]) > 0.01)
                    std::cerr << "Warning: " << filename << ": the limits of joint " << j << " differ from the robot's\n";
    }
    chain.staticCollisionSet = info.staticCollisionSet;
    chain.dynamicCollisionSet = info.dynamicCollisionSet;
    staticCollision_ = info.staticCollisionSet.empty() ? nullptr : robot_->getSceneObjectSet(info.staticCollisionSet);
    dynamicCollision_ = info.dynamicCollisionSet.empty() ? nullptr : robot_->getSceneObjectSet(info.dynamicCollisionSet);
    chain_ = std::move(chain);
    nodeSet_ = set;
    orientation_ = m.spec().orientation;
    loaded(info);
    map_ = std::make_unique<ws::WorkspaceMap>(std::move(m));
}

void WorkspaceRepresentation::print() const
{
    if (!map_)
    {
        std::cout << "WorkspaceRepresentation: not initialized\n";
        return;
    }
    const ws::WorkspaceGridSpec& s = map_->spec();
    const ws::WorkspaceInfo& i = map_->info();
    std::cout << "-----------------------------------------------------------\n"
              << (kind() == ws::MapKind::Manipulability ? "Manipulability" : "Reachability") << " data\n"
              << "Robot type: " << i.robotType << "\nNode set: " << i.nodeSet << "\nTCP: " << i.tcp
              << "\nBase: " << (i.base.empty() ? "<world>" : i.base) << "\nSteps: " << s.stepTranslation << " mm, "
              << s.stepRotation << " rad\nVoxels:";
    for (int n : s.numVoxels)
        std::cout << ' ' << n;
    std::cout << " (" << s.numberOfCells() << " cells)\nBounds:";
    for (std::size_t k = 0; k < 6; ++k)
        std::cout << " [" << s.minBounds[k] << ", " << s.maxBounds[k] << "]";
    std::cout << "\nPoses added: " << i.buildUpLoops << "\nCollision configurations: " << i.collisionConfigs
              << "\nFilled cells: " << map_->filledCells() << "\nMax entry: " << int(map_->maxEntry())
              << "\n-----------------------------------------------------------\n";
}

void WorkspaceRepresentation::clear()
{
    if (map_)
        map_->clear();
}

bool WorkspaceRepresentation::isCovered(const Eigen::Matrix4f& globalPose) const
{
    return getEntry(globalPose) > 0;
}

int WorkspaceRepresentation::getEntry(const Eigen::Matrix4f& globalPose) const
{
    requireInitialized("getEntry");
    return map_->entry(toBase(globalPose));
}

bool WorkspaceRepresentation::getVoxelFromPose(const Eigen::Matrix4f& globalPose, unsigned int v[6]) const
{
    requireInitialized("getVoxelFromPose");
    ws::Voxel voxel;
    if (!map_->spec().voxelOf(ws::poseToVector(toBase(globalPose), map_->spec().orientation), voxel))
        return false;
    for (std::size_t k = 0; k < 6; ++k)
        v[k] = static_cast<unsigned int>(voxel[k]);
    return true;
}

Eigen::Matrix4f WorkspaceRepresentation::getPoseFromVoxel(const unsigned int v[6], bool transformToGlobalPose) const
{
    requireInitialized("getPoseFromVoxel");
    ws::Voxel voxel;
    for (std::size_t k = 0; k < 6; ++k)
        voxel[k] = static_cast<int>(v[k]);
    const simox::Pose p = ws::vectorToPose(map_->spec().cellCentre(voxel), map_->spec().orientation);
    return toMatrix4f(transformToGlobalPose ? baseGlobal() * p : p);
}

int WorkspaceRepresentation::getVoxelEntry(unsigned int a, unsigned int b, unsigned int c, unsigned int d,
                                           unsigned int e, unsigned int f) const
{
    requireInitialized("getVoxelEntry");
    const ws::Voxel v{int(a), int(b), int(c), int(d), int(e), int(f)};
    for (std::size_t k = 0; k < 6; ++k)
        if (v[k] >= map_->spec().numVoxels[k])
            return 0;
    return map_->get(v);
}

int WorkspaceRepresentation::getMaxEntry() const
{
    requireInitialized("getMaxEntry");
    return map_->maxEntry();
}

int WorkspaceRepresentation::getNumVoxels(int dim) const
{
    requireInitialized("getNumVoxels");
    if (dim < 0 || dim > 5)
        throw VirtualRobotException("getNumVoxels: expected a dimension in [0, 5], got " + std::to_string(dim));
    return map_->spec().numVoxels[static_cast<std::size_t>(dim)];
}

float WorkspaceRepresentation::getMinBound(int dim) const
{
    getNumVoxels(dim);
    return map_->spec().minBounds[static_cast<std::size_t>(dim)];
}

float WorkspaceRepresentation::getMaxBound(int dim) const
{
    getNumVoxels(dim);
    return map_->spec().maxBounds[static_cast<std::size_t>(dim)];
}

int WorkspaceRepresentation::getNumFilledVoxels() const
{
    requireInitialized("getNumFilledVoxels");
    return static_cast<int>(map_->filledCells());
}

int WorkspaceRepresentation::getNumCollisionConfigs() const
{
    requireInitialized("getNumCollisionConfigs");
    return static_cast<int>(map_->info().collisionConfigs);
}

int WorkspaceRepresentation::getBuildUpLoops() const
{
    requireInitialized("getBuildUpLoops");
    return static_cast<int>(map_->info().buildUpLoops);
}

Eigen::Matrix4f WorkspaceRepresentation::sampleReachablePose()
{
    requireInitialized("sampleReachablePose");
    const auto p = ws::sampleReachablePose(*map_, random_);
    if (!p)
        throw VirtualRobotException("sampleReachablePose: no reachable cell found in 10000 random cells");
    return toMatrix4f(baseGlobal() * *p);
}

WorkspaceRepresentation::WorkspaceCut2DPtr WorkspaceRepresentation::createCut(const Eigen::Matrix4f& referencePose,
                                                                              float cellSize, bool sumAngles) const
{
    requireInitialized("createCut");
    const ws::WorkspaceCut2D cut = ws::createCut(*map_, toBase(referencePose), cellSize, sumAngles);
    auto out = std::make_shared<WorkspaceCut2D>();
    out->referenceGlobalPose = referencePose;
    out->entries = cut.entries;
    out->minBounds[0] = static_cast<float>(cut.minX);
    out->minBounds[1] = static_cast<float>(cut.minY);
    out->maxBounds[0] = static_cast<float>(cut.maxX);
    out->maxBounds[1] = static_cast<float>(cut.maxY);
    out->cellSize = cellSize;
    return out;
}

std::vector<WorkspaceRepresentation::WorkspaceCut2DTransformationPtr>
WorkspaceRepresentation::createCutTransformations(const WorkspaceCut2DPtr& cutXY, RobotNodePtr referenceNode) const
{
    requireInitialized("createCutTransformations");
    if (!cutXY)
        throw VirtualRobotException("createCutTransformations: no cut");
    ws::WorkspaceCut2D cut;
    cut.reference = toBase(cutXY->referenceGlobalPose);
    cut.entries = cutXY->entries;
    cut.minX = cutXY->minBounds[0];
    cut.minY = cutXY->minBounds[1];
    cut.maxX = cutXY->maxBounds[0];
    cut.maxY = cutXY->maxBounds[1];
    cut.cellSize = cutXY->cellSize;
    const simox::Pose toRef = referenceNode ? referenceNode->globalPose().inverse(Eigen::Isometry) * baseGlobal()
                                            : baseGlobal();
    std::vector<WorkspaceCut2DTransformationPtr> out;
    for (const ws::CutTransformation& t : ws::cutTransformations(cut))
    {
        auto o = std::make_shared<WorkspaceCut2DTransformation>();
        o->value = t.value;
        o->transformation = toMatrix4f(toRef * t.transformation);
        out.push_back(o);
    }
    return out;
}

void WorkspaceRepresentation::fillHoles(unsigned int minNeighbors)
{
    requireInitialized("fillHoles");
    ws::fillHoles(*map_, static_cast<int>(std::max(1u, minNeighbors)));
}

void WorkspaceRepresentation::binarize()
{
    requireInitialized("binarize");
    map_->binarize();
}

void WorkspaceRepresentation::computeVolumeInformation(long& filledVoxels, long& borderVoxels, double& filledVolumeM3,
                                                       double& borderVolumeM3) const
{
    requireInitialized("computeVolumeInformation");
    const ws::VolumeInformation v = ws::computeVolumeInformation(*map_);
    filledVoxels = static_cast<long>(v.filledVoxels);
    borderVoxels = static_cast<long>(v.borderVoxels);
    filledVolumeM3 = v.filledVolumeM3;
    borderVolumeM3 = v.borderVolumeM3;
}

void WorkspaceRepresentation::getWorkspaceExtends(Eigen::Vector3f& minBB, Eigen::Vector3f& maxBB) const
{
    requireInitialized("getWorkspaceExtends");
    Eigen::Vector3d lo, hi;
    ws::workspaceExtends(*map_, lo, hi);
    // The eight corners of the base-frame box in global coordinates.
    const simox::Pose g = baseGlobal();
    Eigen::Vector3d mn = Eigen::Vector3d::Constant(1e300), mx = Eigen::Vector3d::Constant(-1e300);
    for (int c = 0; c < 8; ++c)
    {
        const Eigen::Vector3d p(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
        const Eigen::Vector3d q = g * p;
        mn = mn.cwiseMin(q);
        mx = mx.cwiseMax(q);
    }
    minBB = mn.cast<float>();
    maxBB = mx.cast<float>();
}

float WorkspaceRepresentation::getDiscretizeParameterTranslation() const
{
    requireInitialized("getDiscretizeParameterTranslation");
    return map_->spec().stepTranslation;
}

float WorkspaceRepresentation::getDiscretizeParameterRotation() const
{
    requireInitialized("getDiscretizeParameterRotation");
    return map_->spec().stepRotation;
}

RobotNodePtr WorkspaceRepresentation::getTCP() const
{
    requireInitialized("getTCP");
    return robot_->getRobotNodeAt(chain_->tcp);
}

RobotNodePtr WorkspaceRepresentation::getBaseNode() const
{
    requireInitialized("getBaseNode");
    return chain_->base == simox::model::kNoIndex ? nullptr : robot_->getRobotNodeAt(chain_->base);
}

Eigen::Matrix4f WorkspaceRepresentation::getToGlobalTransformation() const
{
    return toMatrix4f(baseGlobal());
}

const ws::WorkspaceMap& WorkspaceRepresentation::map() const
{
    requireInitialized("map");
    return *map_;
}

ws::WorkspaceMap& WorkspaceRepresentation::map()
{
    requireInitialized("map");
    return *map_;
}

const ws::WorkspaceChain& WorkspaceRepresentation::chain() const
{
    requireInitialized("chain");
    return *chain_;
}

// ------------------------------------------------------------------------------------ Reachability

Reachability::Reachability(RobotPtr robot) : WorkspaceRepresentation(std::move(robot)) {}

void Reachability::fill(const ws::FillRequest& request)
{
    ws::fillReachability(*chain_, *map_, request);
}

GraspSetPtr Reachability::getReachableGrasps(GraspSetPtr grasps, ManipulationObjectPtr object) const
{
    if (!grasps || !object)
        throw VirtualRobotException("Reachability::getReachableGrasps: no grasp set or no object");
    auto result = std::make_shared<GraspSet>(grasps->getName(), grasps->getRobotType(), grasps->getEndEffector());
    const Eigen::Matrix4f objectPose = object->getGlobalPose();
    for (const GraspPtr& g : grasps->getGrasps())
        if (isReachable(g->getTcpPoseGlobal(objectPose)))
            result->addGrasp(g);
    return result;
}

// ---------------------------------------------------------------------------------- Manipulability

Manipulability::Manipulability(RobotPtr robot) : WorkspaceRepresentation(std::move(robot)) {}

void Manipulability::setManipulabilityMeasure(PoseQualityManipulabilityPtr measure)
{
    measure_ = std::move(measure);
}

void Manipulability::setMaxManipulability(float maxManip)
{
    if (!(maxManip > 0))
        throw VirtualRobotException("Manipulability::setMaxManipulability: expected a value > 0, got " +
                                    std::to_string(maxManip));
    maxManip_ = maxManip;
    if (map_)
        map_->info().maxManipulability = maxManip;
}

float Manipulability::getMaxManipulability() const
{
    return maxManip_;
}

bool Manipulability::checkForParameters(RobotNodeSetPtr rns, float steps, float storeMinBounds[6],
                                        float storeMaxBounds[6], float& storeMaxManipulability, RobotNodePtr baseNode,
                                        RobotNodePtr tcpNode)
{
    if (!rns || !measure_)
        throw VirtualRobotException("Manipulability::checkForParameters: needs a node set and a measure");
    const ws::WorkspaceChain chain = ws::WorkspaceChain::make(robot_->modelPtr(), rns->getName(),
                                                              tcpNode ? tcpNode->getName() : "",
                                                              baseNode ? baseNode->getName() : "");
    const ws::ParameterEstimate e =
        ws::estimateParameters(chain, std::max(1, static_cast<int>(steps)), seed_, orientation_, &measure_->options());
    for (std::size_t k = 0; k < 6; ++k)
    {
        storeMinBounds[k] = e.minBounds[k];
        storeMaxBounds[k] = e.maxBounds[k];
    }
    storeMaxManipulability = e.maxManipulability;
    return e.maxManipulability > 0;
}

void Manipulability::smooth(unsigned int minNeighbors)
{
    requireInitialized("smooth");
    ws::smooth(*map_, static_cast<int>(std::max(1u, minNeighbors)));
}

void Manipulability::fill(const ws::FillRequest& request)
{
    if (!measure_)
        throw VirtualRobotException("Manipulability: no measure (setManipulabilityMeasure)");
    map_->info().maxManipulability = maxManip_;
    ws::fillManipulability(*chain_, *map_, measure_->options(), request);
}

int Manipulability::getCurrentEntry()
{
    requireInitialized("getCurrentEntry");
    if (!measure_)
        throw VirtualRobotException("Manipulability: no measure (setManipulabilityMeasure)");
    return ws::manipulabilityEntry(
        ws::manipulability(robot_->model(), robot_->data(), chain_->group, chain_->tcp, measure_->options()), maxManip_);
}

void Manipulability::addPose(const Eigen::Matrix4f& globalPose)
{
    requireInitialized("addPose");
    const std::uint8_t e = static_cast<std::uint8_t>(getCurrentEntry());
    ws::Voxel v;
    if (recordPose(globalPose, v))
        map_->set(v, std::max(map_->get(v), e));
}

void Manipulability::describe(ws::WorkspaceInfo& info) const
{
    WorkspaceRepresentation::describe(info);
    info.maxManipulability = maxManip_;
    if (measure_)
    {
        info.measureName = measure_->getName();
        info.considerJointLimits = measure_->consideringJointLimits();
    }
}

void Manipulability::loaded(const ws::WorkspaceInfo& info)
{
    maxManip_ = info.maxManipulability;
    if (!measure_ && nodeSet_)
    {
        if (info.measureName == "PoseQualityExtendedManipulability_JLWeightsQuadrants")
            measure_ = std::make_shared<PoseQualityExtendedManipulability>(nodeSet_);
        else
            measure_ = std::make_shared<PoseQualityManipulability>(nodeSet_);
        measure_->penalizeJointLimits(info.considerJointLimits);
    }
}

} // namespace VirtualRobot
