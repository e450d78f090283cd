// The workspace engine (simox/workspace): the grid's parametrisation and index rule, a 2-joint
// planar arm whose reachable set is the annulus 100 <= r <= 500 mm (links 300 and 200 mm),
// Simox's 255 rule, thread- and share-count invariance of a seeded fill, manipulability by hand,
// and ArmarIII's TorsoRightArm answering isReachable for poses of its own forward kinematics.
#include "shared_data.hpp"

#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/core/exception.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>
#include <simox/workspace/manipulability.hpp>
#include <simox/workspace/workspace_fill.hpp>
#include <simox/workspace/workspace_grid.hpp>
#include <simox/workspace/workspace_queries.hpp>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace simox;
using namespace simox::workspace;

namespace
{

const char* kPlanarArm = R"(<Robot Type="PlanarArm" RootNode="Base">
  <RobotNode name="Base"><Child name="Joint1"/></RobotNode>
  <RobotNode name="Joint1">
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-180" hi="180" units="degree"/></Joint>
    <Child name="Joint2"/>
  </RobotNode>
  <RobotNode name="Joint2">
    <Transform><Translation x="300" y="0" z="0"/></Transform>
    <Joint type="revolute"><Axis x="0" y="0" z="1"/><Limits lo="-180" hi="180" units="degree"/></Joint>
    <Child name="TCP"/>
  </RobotNode>
  <RobotNode name="TCP"><Transform><Translation x="200" y="0" z="0"/></Transform></RobotNode>
  <RobotNodeSet name="Arm" kinematicRoot="Base" tcp="TCP"><Node name="Joint1"/><Node name="Joint2"/></RobotNodeSet>
  <RobotNodeSet name="Backwards" tcp="TCP"><Node name="Joint2"/><Node name="Joint1"/></RobotNodeSet>
</Robot>)";

// Simox's WorkspaceGrid test robot: one joint (0..90 deg about z), the TCP 100 mm out.
const char* kOneJoint = R"(<Robot Type="MyDemoRobotType" RootNode="root">
  <RobotNode name="root"><Child name="joint1"/></RobotNode>
  <RobotNode name="joint1">
    <Joint type="revolute"><Limits unit="degree" lo="0" hi="90"/><Axis x="0" y="0" z="1"/></Joint>
    <Child name="tcp"/>
  </RobotNode>
  <RobotNode name="tcp"><Transform><Translation x="100" y="0" z="0"/></Transform></RobotNode>
  <RobotNodeSet name="rns" tcp="tcp"><Node name="joint1"/></RobotNodeSet>
</Robot>)";

std::shared_ptr<const model::RobotModel> planarArm()
{
    return io::loadRobotModelFromString(kPlanarArm, ".", io::LoadOptions{});
}

WorkspaceGridSpec planarSpec()
{
    return WorkspaceGridSpec::make(20.0f, 0.4f, {-520, -520, -10, 0, 0, 0},
                                   {520, 520, 10, float(2 * M_PI), float(2 * M_PI), float(M_PI / 2)});
}

WorkspaceMap planarMap(const WorkspaceChain& chain)
{
    return WorkspaceMap(planarSpec(), chain.describe(MapKind::Reachability));
}

bool xyCovered(const WorkspaceMap& map, int i, int j)
{
    const WorkspaceGridSpec& s = map.spec();
    for (int k = 0; k < s.numVoxels[2]; ++k)
        if (const std::uint8_t* b = map.block(s.xyzIndex({i, j, k, 0, 0, 0})))
            for (std::uint64_t o = 0; o < s.orientationBlockSize(); ++o)
                if (b[o])
                    return true;
    return false;
}

} // namespace

TEST(WorkspaceParametrisation, HopfCoordinatesRoundTripAndStayInRange)
{
    std::mt19937_64 random(7);
    std::normal_distribution<double> n;
    for (int i = 0; i < 500; ++i)
    {
        const Eigen::Quaterniond q = Eigen::Quaterniond(n(random), n(random), n(random), n(random)).normalized();
        const Eigen::Vector3d h = hopfFromRotation(q.toRotationMatrix());
        EXPECT_GE(h[0], 0);
        EXPECT_LT(h[0], 2 * M_PI);
        EXPECT_GE(h[1], 0);
        EXPECT_LT(h[1], 2 * M_PI);
        EXPECT_GE(h[2], 0);
        EXPECT_LE(h[2], M_PI / 2 + 1e-12);
        EXPECT_LT(math::rotationAngleBetween(rotationFromHopf(h), q.toRotationMatrix()), 1e-9);
    }
    // By hand: identity -> (0, 0, 0); 90 deg about z: q = (c, 0, 0, s), psi = pi/4, phi = 0.
    EXPECT_LT(hopfFromRotation(Eigen::Matrix3d::Identity()).norm(), 1e-12);
    const Eigen::Vector3d h = hopfFromRotation(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    EXPECT_NEAR(h[0], 2 * M_PI - M_PI / 4, 1e-12);
    EXPECT_NEAR(h[1], M_PI / 4, 1e-12);
    EXPECT_NEAR(h[2], 0, 1e-12);
    for (OrientationType t : {OrientationType::EulerXYZ, OrientationType::EulerXYZExtrinsic, OrientationType::RPY})
    {
        Pose p = Pose::Identity();
        p.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        p.translation() << 1, 2, 3;
        const Pose back = vectorToPose(poseToVector(p, t), t);
        EXPECT_LT(math::rotationAngleBetween(back.linear(), p.linear()), 1e-6);
        EXPECT_LT((back.translation() - p.translation()).norm(), 1e-5);
    }
}

TEST(WorkspaceParametrisation, GridSizesAndSimoxIndexRule)
{
    const WorkspaceGridSpec s = WorkspaceGridSpec::make(20, 0.5f, {-100, 0, 0, 0, 0, 0}, {100, 30, 10, 1, 1, 1});
    EXPECT_EQ(s.numVoxels, (Voxel{11, 2, 1, 3, 3, 3})); // floor(range/step) + 1
    Voxel v;
    // p = (x - min) / (max - min) * n; x = -100 - 10 -> p = -0.55 -> (int) 0.
    ASSERT_TRUE(s.voxelOf({-110, 0, 0, 0, 0, 0}, v));
    EXPECT_EQ(v[0], 0);
    // p in (-1.5, -1]: clamped to 0; x = -100 - 24 -> p = -1.32.
    ASSERT_TRUE(s.voxelOf({-124, 0, 0, 0, 0, 0}, v));
    EXPECT_EQ(v[0], 0);
    // p = -1.65: outside.
    EXPECT_FALSE(s.voxelOf({-130, 0, 0, 0, 0, 0}, v));
    // p = n exactly and up to n + 0.5: the last cell; x = 100 + 8 -> p = 11.44.
    ASSERT_TRUE(s.voxelOf({108, 0, 0, 0, 0, 0}, v));
    EXPECT_EQ(v[0], 10);
    EXPECT_FALSE(s.voxelOf({112, 0, 0, 0, 0, 0}, v)); // p = 11.66
    // Cell centres map back to their cell.
    const Vector6f c = s.cellCentre({3, 1, 0, 2, 0, 1});
    ASSERT_TRUE(s.voxelOf(c, v));
    EXPECT_EQ(v, (Voxel{3, 1, 0, 2, 0, 1}));

    EXPECT_THROW(WorkspaceGridSpec::make(0, 0.5f, {0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}), Exception);
    EXPECT_THROW(WorkspaceGridSpec::make(-5, 0.5f, {0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}), Exception);
    EXPECT_THROW(WorkspaceGridSpec::make(10, 0, {0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}), Exception);
    try
    {
        WorkspaceGridSpec::make(10, 0.5f, {0, 5, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1});
        FAIL() << "inverted bounds accepted";
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("dimension 1"), std::string::npos) << e.what();
    }
}

TEST(WorkspaceChainCheck, RefusesNonChainsAndBaseInsideTheSet)
{
    const auto model = planarArm();
    EXPECT_NO_THROW(WorkspaceChain::make(model, "Arm", "", "Base"));
    EXPECT_THROW(WorkspaceChain::make(model, "Backwards"), Exception);
    EXPECT_THROW(WorkspaceChain::make(model, "Arm", "", "Joint2"), Exception);
    EXPECT_THROW(WorkspaceChain::make(model, "NoSuchSet"), Exception);
    EXPECT_THROW(WorkspaceChain::make(model, "Arm", "NoSuchTcp"), Exception);
    try
    {
        WorkspaceChain::make(model, "Arm", "", "Joint1");
        FAIL();
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("belongs to node set"), std::string::npos) << e.what();
    }
}

TEST(WorkspaceFill, PlanarArmFillsTheAnnulusComputedByHand)
{
    const WorkspaceChain chain = WorkspaceChain::make(planarArm(), "Arm", "", "Base");
    WorkspaceMap map = planarMap(chain);
    FillRequest request;
    request.samples = 200000;
    request.seed = 3;
    request.threads = 2;
    const FillResult r = fillReachability(chain, map, request);
    EXPECT_EQ(r.posesAdded, 200000u);
    EXPECT_EQ(map.info().buildUpLoops, 200000);
    // Every pose lies in the plane z = 0 at 100 <= r <= 500.
    EXPECT_NEAR(r.achievedMin[2], 0, 1e-3);
    EXPECT_NEAR(r.achievedMax[2], 0, 1e-3);
    const WorkspaceGridSpec& s = map.spec();
    const double cx = double(s.maxBounds[0] - s.minBounds[0]) / s.numVoxels[0];
    const double cy = double(s.maxBounds[1] - s.minBounds[1]) / s.numVoxels[1];
    int inside = 0, outside = 0;
    for (int i = 0; i < s.numVoxels[0]; ++i)
        for (int j = 0; j < s.numVoxels[1]; ++j)
        {
            // The cell's nearest and farthest points from the origin.
            const double x0 = s.minBounds[0] + i * cx, x1 = x0 + cx, y0 = s.minBounds[1] + j * cy, y1 = y0 + cy;
            const double nx = std::clamp(0.0, x0, x1), ny = std::clamp(0.0, y0, y1);
            const double rMin = std::hypot(nx, ny);
            const double rMax = std::max({std::hypot(x0, y0), std::hypot(x0, y1), std::hypot(x1, y0), std::hypot(x1, y1)});
            const bool covered = xyCovered(map, i, j);
            if (rMin > 500.0 + 1e-6 || rMax < 100.0 - 1e-6)
            {
                EXPECT_FALSE(covered) << "cell " << i << "," << j << " outside the annulus is filled";
                ++outside;
            }
            else if (rMin >= 100.0 && rMax <= 500.0)
            {
                EXPECT_TRUE(covered) << "cell " << i << "," << j << " inside the annulus is empty";
                ++inside;
            }
        }
    EXPECT_GT(inside, 1500);
    EXPECT_GT(outside, 500);
    // The orientation of a pose is Rz(q1 + q2): h2 = 0, so only the first h2 layer is used.
    Voxel v;
    ASSERT_TRUE(s.voxelOf(poseToVector(Pose(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())), s.orientation), v));
    EXPECT_EQ(v[5], 0);
    // Queries by hand: (300, 200, 0) at the elbow-up orientation is reachable; (600, 0) is not.
    model::RobotData data(*chain.model);
    chain.group.setValues(*chain.model, data, (Eigen::VectorXd(2) << 0.3, 0.9).finished());
    EXPECT_TRUE(map.isReachable(chain.relativeTcpPose(data)));
    Pose far = Pose::Identity();
    far.translation() << 600, 0, 0;
    EXPECT_FALSE(map.isReachable(far));
    Pose hole = Pose::Identity();
    hole.translation() << 20, 20, 0;
    EXPECT_EQ(map.entry(hole), 0);
    // A sampled reachable pose is reachable.
    std::mt19937_64 random(1);
    const auto sample = sampleReachablePose(map, random);
    ASSERT_TRUE(sample.has_value());
    EXPECT_TRUE(map.isReachable(*sample));
    const double rr = sample->translation().head<2>().norm();
    EXPECT_GT(rr, 100.0 - 30);
    EXPECT_LT(rr, 500.0 + 30);
    // Volume: the filled 3-D voxels cover about the annulus' area (0.754 m^2) times the z layer.
    const VolumeInformation vol = computeVolumeInformation(map);
    const double layer = double(s.maxBounds[2] - s.minBounds[2]) / s.numVoxels[2] / 1000.0;
    EXPECT_NEAR(vol.filledVolumeM3 / layer, M_PI * (0.25 - 0.01), 0.08);
    // One z layer is filled (z = 0 lies in the second of the two layers of [-10, 10]), so every
    // filled voxel has an empty z neighbour: all of them are border voxels.
    EXPECT_EQ(vol.borderVoxels, vol.filledVoxels);
}

TEST(WorkspaceFill, OverflowHalvesEveryEntryAsSimoxDoes)
{
    WorkspaceMap map(planarSpec());
    const Voxel a{1, 1, 0, 0, 0, 0}, b{2, 1, 0, 0, 0, 0}, c{3, 1, 0, 0, 0, 0}, d{4, 1, 0, 0, 0, 0};
    for (int i = 0; i < 255; ++i)
        map.increment(a);
    map.increment(b);
    map.increment(b);
    map.increment(b); // 3
    map.increment(c); // 1
    map.increment(d);
    map.increment(d); // 2
    EXPECT_EQ(map.get(a), 255);
    EXPECT_EQ(map.increment(a), 128); // every cell > 1 halved (255 -> 127), then + 1
    EXPECT_EQ(map.get(b), 1);
    EXPECT_EQ(map.get(c), 1);
    EXPECT_EQ(map.get(d), 1);
    EXPECT_EQ(map.maxEntry(), 128);
    // Without adjustOnOverflow the entry stays at 255.
    WorkspaceMap capped(planarSpec());
    for (int i = 0; i < 300; ++i)
        capped.increment(a, false);
    EXPECT_EQ(capped.get(a), 255);

    // Exact counts: 600, 10, 1 need two halvings (600 -> 300 -> 150).
    CountGrid counts(planarSpec());
    counts.add(a, 600);
    counts.add(b, 10);
    counts.add(c, 1);
    WorkspaceMap fromCounts(planarSpec());
    applyCounts(fromCounts, counts);
    EXPECT_EQ(fromCounts.get(a), 150);
    EXPECT_EQ(fromCounts.get(b), 2);
    EXPECT_EQ(fromCounts.get(c), 1);
    EXPECT_EQ(fromCounts.filledCells(), 3u);
    WorkspaceMap clamped(planarSpec());
    applyCounts(clamped, counts, false);
    EXPECT_EQ(clamped.get(a), 255);
    EXPECT_EQ(clamped.get(b), 10);
}

TEST(WorkspaceFill, SameSeedSameMapOnAnyNumberOfThreadsAndShares)
{
    const WorkspaceChain chain = WorkspaceChain::make(planarArm(), "Arm", "", "Base");
    FillRequest request;
    request.samples = 150001; // not a multiple of the block size
    request.seed = 11;
    request.blockSize = 1000;
    std::vector<WorkspaceMap> maps;
    for (int threads : {1, 2, 3})
    {
        request.threads = threads;
        WorkspaceMap map = planarMap(chain);
        fillReachability(chain, map, request);
        maps.push_back(std::move(map));
    }
    EXPECT_GT(maps[0].maxEntry(), 200); // the 255 rule was exercised
    for (std::size_t i = 1; i < maps.size(); ++i)
    {
        EXPECT_TRUE(maps[0].sameEntries(maps[i])) << "threads " << i + 1;
        EXPECT_EQ(maps[0].info().buildUpLoops, maps[i].info().buildUpLoops);
        EXPECT_EQ(maps[0].info().achievedMin, maps[i].info().achievedMin);
    }
    // Two shares (as two MPI ranks) summed give the same map.
    request.threads = 1;
    FillResult r0, r1;
    request.shareCount = 2;
    request.shareIndex = 0;
    CountGrid sum = countPoses(chain, planarSpec(), request, r0);
    request.shareIndex = 1;
    sum.merge(countPoses(chain, planarSpec(), request, r1));
    EXPECT_EQ(r0.posesAdded + r1.posesAdded, 150001u);
    WorkspaceMap shared = planarMap(chain);
    applyCounts(shared, sum);
    EXPECT_TRUE(maps[0].sameEntries(shared));
    // Another seed gives another map.
    request.shareCount = 1;
    request.shareIndex = 0;
    request.seed = 12;
    WorkspaceMap other = planarMap(chain);
    fillReachability(chain, other, request);
    EXPECT_FALSE(maps[0].sameEntries(other));
}

// Two threads share one collision world for the self-collision check (and the progress callback,
// which the fill serialises); the map, the counters and the rejected samples are those of one
// thread. Small enough for `make tsan` (its name has "Thread").
TEST(WorkspaceFill, TwoThreadsWithSelfCollisionChecksGiveTheMapOfOne)
{
    const auto model = io::loadRobotModel(SIMOX_PROJECT_DATA_DIR "/robots/demo_arm/demo_arm.xml", io::LoadOptions{});
    WorkspaceChain chain = WorkspaceChain::make(model, "Arm", "", "Base");
    chain.setCollisionCheck(
        collision::CollisionWorldBuilder(std::make_shared<const collision::PqpBackend>()).setRobot(model).build(),
        "ArmColModel", "HandColModel");
    ASSERT_FALSE(chain.collisionPairs.empty());
    const ParameterEstimate e = estimateParameters(chain, 2000, 1);
    const WorkspaceGridSpec spec = WorkspaceGridSpec::make(100, 1.0f, e.minBounds, e.maxBounds);
    FillRequest request;
    request.samples = 3000;
    request.seed = 21;
    request.blockSize = 250;
    request.checkSelfCollisions = true;
    std::vector<WorkspaceMap> maps;
    std::vector<FillResult> results;
    int calls = 0;
    for (int threads : {1, 2})
    {
        request.threads = threads;
        request.progress = [&](const FillProgress& p) {
            ++calls; // unsynchronised on purpose: the fill promises to serialise the calls
            EXPECT_LE(p.samplesDone, p.samplesTotal);
        };
        WorkspaceMap map(spec, chain.describe(MapKind::Reachability));
        results.push_back(fillReachability(chain, map, request));
        maps.push_back(std::move(map));
    }
    EXPECT_EQ(results[0].posesAdded + results[0].failedSamples, 3000u);
    EXPECT_GT(results[0].collisionConfigs, 0u) << "no sample was in self-collision: the check was not exercised";
    EXPECT_EQ(results[0].posesAdded, results[1].posesAdded);
    EXPECT_EQ(results[0].collisionConfigs, results[1].collisionConfigs);
    EXPECT_TRUE(maps[0].sameEntries(maps[1]));
    EXPECT_GT(maps[0].filledCells(), 0u);
}

TEST(WorkspaceManipulability, PlanarArmByHand)
{
    const auto model = planarArm();
    const WorkspaceChain chain = WorkspaceChain::make(model, "Arm");
    model::RobotData data(*model);
    const double q2 = 0.8;
    chain.group.setValues(*model, data, (Eigen::VectorXd(2) << 0.4, q2).finished());
    // Planar 2-link: position Jacobian determinant l1 l2 sin q2 (m^2); the rotation row (1, 1)
    // times 0.15 adds a third row. Yoshikawa = sqrt(det(J J^T)).
    Eigen::MatrixXd j;
    manipulabilityJacobian(*model, data, chain.group, chain.tcp, 0.15, j);
    EXPECT_EQ(j.rows(), 6);
    ManipulabilityOptions o;
    o.index = ManipulabilityIndex::MultiplySV;
    // J J^T has rank 2: the product of the two singular values equals sqrt of the sum of the
    // squared 2x2 minors (Cauchy-Binet) of the 3 non-zero rows (x, y, wz) of the TCP-frame J.
    // In the TCP frame: x-row = (l1 sin q2, 0), y-row = (l1 cos q2 + l2, l2), wz = 0.15 (1, 1).
    const double l1 = 0.3, l2 = 0.2;
    const Eigen::Matrix<double, 3, 2> jt =
        (Eigen::Matrix<double, 3, 2>() << l1 * std::sin(q2), 0, l1 * std::cos(q2) + l2, l2, 0.15, 0.15).finished();
    double minors = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
        {
            const double m = jt(a, 0) * jt(b, 1) - jt(a, 1) * jt(b, 0);
            minors += m * m;
        }
    EXPECT_NEAR(manipulability(*model, data, chain.group, chain.tcp, o), std::sqrt(minors), 1e-9);
    // Inverse condition number from the 3x2 matrix's singular values.
    const Eigen::MatrixXd jtDynamic = jt;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jtDynamic);
    o.index = ManipulabilityIndex::MinMaxRatio;
    EXPECT_NEAR(manipulability(*model, data, chain.group, chain.tcp, o),
                svd.singularValues()[1] / svd.singularValues()[0], 1e-9);
    // Joint-limit penalty: P = prod (q - lo)(hi - q)/(hi - lo)^2 over both joints.
    o.penalizeJointLimits = true;
    o.jointLimitsK = 50;
    const double pi = M_PI;
    const double p = ((0.4 + pi) * (pi - 0.4) / (4 * pi * pi)) * ((q2 + pi) * (pi - q2) / (4 * pi * pi));
    EXPECT_NEAR(manipulability(*model, data, chain.group, chain.tcp, o),
                svd.singularValues()[1] / svd.singularValues()[0] * (1 - std::exp(-50 * p)), 1e-9);
    // The extended measure's weight: 1e10 at a limit, 0 in the middle, and the measure never
    // exceeds the unweighted one.
    EXPECT_DOUBLE_EQ(jointLimitGradientWeight(-pi, -pi, pi), 1e10);
    EXPECT_NEAR(jointLimitGradientWeight(0, -pi, pi), 0, 1e-12);
    o.penalizeJointLimits = false;
    o.extended = true;
    const double ext = manipulability(*model, data, chain.group, chain.tcp, o);
    EXPECT_GT(ext, 0);
    EXPECT_LE(ext, svd.singularValues()[1] / svd.singularValues()[0] + 1e-12);
    // Near a joint limit the extended measure drops.
    chain.group.setValues(*model, data, (Eigen::VectorXd(2) << pi - 1e-3, q2).finished());
    EXPECT_LT(manipulability(*model, data, chain.group, chain.tcp, o), 0.2 * ext);
    // Entries: round(255 m / max), at least 1, clamped to 255.
    EXPECT_EQ(manipulabilityEntry(0.5, 1.0f), 128);
    EXPECT_EQ(manipulabilityEntry(0.0, 1.0f), 1);
    EXPECT_EQ(manipulabilityEntry(2.0, 1.0f), 255);
}

TEST(WorkspaceManipulability, FillKeepsTheMaximumAndIsThreadInvariant)
{
    const WorkspaceChain chain = WorkspaceChain::make(planarArm(), "Arm", "", "Base");
    ManipulabilityOptions o;
    const ParameterEstimate e = estimateParameters(chain, 2000, 5, OrientationType::Hopf, &o);
    EXPECT_GT(e.maxManipulability, 0.5f); // sigma_min / sigma_max of a well-conditioned pose
    EXPECT_LT(e.minBounds[0], -500.0f);   // widened by 20 % of the range
    EXPECT_GT(e.maxBounds[0], 500.0f);
    FillRequest request;
    request.samples = 20000;
    request.seed = 2;
    WorkspaceMap one(planarSpec()), two(planarSpec());
    one.info().kind = two.info().kind = MapKind::Manipulability;
    one.info().maxManipulability = two.info().maxManipulability = e.maxManipulability;
    request.threads = 1;
    fillManipulability(chain, one, o, request);
    request.threads = 2;
    fillManipulability(chain, two, o, request);
    EXPECT_TRUE(one.sameEntries(two));
    EXPECT_GT(one.filledCells(), 1000u);
    EXPECT_GT(one.maxEntry(), 200);
}

TEST(WorkspaceQueries, CutHolesBinarizeSmooth)
{
    WorkspaceMap map(WorkspaceGridSpec::make(20.0f, 0.4f, {-100, -100, -10, 0, 0, 0},
                                             {100, 100, 10, float(2 * M_PI), float(2 * M_PI), float(M_PI / 2)}));
    // A 3x3 block of cells in x/y at the identity orientation, its centre left empty.
    Voxel centre;
    Pose p = Pose::Identity();
    ASSERT_TRUE(map.spec().voxelOf(poseToVector(p, OrientationType::Hopf), centre));
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            if (dx || dy)
            {
                Voxel v = centre;
                v[0] += dx;
                v[1] += dy;
                map.set(v, 10);
            }
    EXPECT_EQ(map.get(centre), 0);
    EXPECT_EQ(fillHoles(map, 5), 0u); // the centre has 4 face neighbours in x/y
    EXPECT_EQ(fillHoles(map, 4), 1u);
    EXPECT_EQ(map.get(centre), 10);
    // Cut cells as wide as the map's: 200 / 11 mm (n = floor(200 / 20) + 1 = 11).
    const double cell = 200.0 / 11.0;
    const WorkspaceCut2D cut = createCut(map, p, cell);
    EXPECT_EQ(cut.entries.rows(), 11);
    EXPECT_EQ((cut.entries.array() > 0).count(), 9);
    const auto ts = cutTransformations(cut);
    ASSERT_EQ(ts.size(), 9u);
    for (const auto& t : ts)
    {
        EXPECT_EQ(t.value, 10);
        EXPECT_TRUE(map.isReachable(t.transformation));
    }
    // Another orientation: nothing there; summing over angles finds the cells again.
    const Pose turned(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
    EXPECT_EQ((createCut(map, turned, cell).entries.array() > 0).count(), 0);
    EXPECT_EQ((createCut(map, turned, cell, true).entries.array() > 0).count(), 9);
    EXPECT_THROW(createCut(map, p, 0.0), Exception);
    smooth(map, 1);
    EXPECT_EQ(map.get(centre), 10);
    map.set(centre, 200);
    map.binarize();
    EXPECT_EQ(map.get(centre), 1);
    EXPECT_EQ(map.maxEntry(), 1);
}

TEST(WorkspaceGridTest, SimoxCaseOneJointArmSinglePose)
{
    // Simox's test (spec 1.11): 20 mm / 0.5 rad, bounds +-200 mm and [0, 2 pi] for the angles,
    // one pose at (40, -80, 120); the grid centred at the grasp.
    const auto model = io::loadRobotModelFromString(kOneJoint, ".", io::LoadOptions{});
    const WorkspaceChain chain = WorkspaceChain::make(model, "rns", "tcp", "root");
    const float tp = float(2 * M_PI);
    WorkspaceMap map(WorkspaceGridSpec::make(20, 0.5f, {-200, -200, -200, 0, 0, 0}, {200, 200, 200, tp, tp, tp}),
                     chain.describe(MapKind::Reachability));
    Pose m = Pose::Identity();
    m.translation() << 40, -80, 120;
    Voxel v;
    ASSERT_TRUE(map.spec().voxelOf(poseToVector(m, map.spec().orientation), v));
    map.increment(v);
    EXPECT_TRUE(map.isReachable(m));
    Pose back = vectorToPose(map.spec().cellCentre(v), map.spec().orientation);
    EXPECT_LE((back.translation() - m.translation()).norm(), 20 * std::sqrt(3.0));

    Pose ref = Pose::Identity();
    ref.translation().z() = 120;
    const WorkspaceCut2D cut = createCut(map, ref, 20.0);
    const auto ts = cutTransformations(cut);
    ASSERT_EQ(ts.size(), 1u);
    EXPECT_EQ(ts[0].value, 1);
    EXPECT_LE((ts[0].transformation.translation() - m.translation()).norm(), 20 * std::sqrt(3.0));

    Eigen::Vector3d minBB, maxBB;
    workspaceExtends(map, minBB, maxBB);
    WorkspaceGrid grid(minBB.x(), maxBB.x(), minBB.y(), maxBB.y(), 20.0);
    EXPECT_EQ(grid.cellsX(), 21);
    grid.setGridPosition(40, -80);
    grid.fill(ts, m, 0);
    EXPECT_GT(grid.entry(0, 0), 0);
    EXPECT_GT(grid.cellEntry(8, 14), 0);
    EXPECT_EQ(grid.cellGrasps(8, 14), std::vector<int>{0});
    double x = 0, y = 0;
    std::vector<int> grasps;
    std::mt19937_64 random(4);
    ASSERT_TRUE(grid.randomPosition(1, random, x, y, grasps, 100000));
    EXPECT_LT(std::hypot(x, y), 3 * 20.0); // around the base (0, 0)
    EXPECT_EQ(grasps, std::vector<int>{0});
    EXPECT_FALSE(grid.randomPosition(2, random, x, y, grasps));
    // Merging keeps the maximum.
    WorkspaceGrid other(minBB.x(), maxBB.x(), minBB.y(), maxBB.y(), 20.0);
    other.setGridPosition(40, -80);
    other.setCellEntry(1, 1, 7, 3);
    grid.merge(other);
    EXPECT_EQ(grid.cellEntry(1, 1), 7);
    EXPECT_GT(grid.cellEntry(8, 14), 0);
    EXPECT_THROW(WorkspaceGrid(1, 0, 0, 1, 1), Exception);
    EXPECT_THROW(WorkspaceGrid(0, 1, 0, 1, 0), Exception);
}

TEST(WorkspaceMemory, RefusesAGridThatWouldNotFit)
{
    const WorkspaceGridSpec huge = WorkspaceGridSpec::make(1, 0.01f, {0, 0, 0, 0, 0, 0}, {2000, 2000, 2000, 6, 6, 1.5f});
    try
    {
        checkMemory(huge, 2, MapKind::Reachability);
        FAIL() << "a grid of ~1e20 cells accepted";
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(checkMemory(planarSpec(), 2, MapKind::Reachability));
    EXPECT_THROW(checkMemory(planarSpec(), 2, MapKind::Reachability, 1024), Exception);
}

TEST(WorkspaceArmar, TorsoRightArmMapAnswersForItsOwnForwardKinematics)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    io::LoadOptions options;
    options.robotDescription = io::RobotDescription::Structure;
    const auto model = io::loadRobotModel(test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml"), options);
    const WorkspaceChain chain = WorkspaceChain::make(model, "TorsoRightArm", "", "Platform");
    const ParameterEstimate e = estimateParameters(chain, 5000, 1);
    WorkspaceMap map(WorkspaceGridSpec::make(100, 0.8f, e.minBounds, e.maxBounds),
                     chain.describe(MapKind::Reachability));
    // Poses of configurations added one by one are all reachable, wherever the robot stands.
    std::mt19937_64 random(9);
    model::RobotData data(*model);
    Eigen::VectorXd q;
    std::vector<Pose> added;
    for (int i = 0; i < 300; ++i)
    {
        model::randomConfiguration(*model, random, q);
        data.q = q;
        model::forwardKinematics(*model, data);
        Voxel v;
        ASSERT_TRUE(map.spec().voxelOf(poseToVector(chain.relativeTcpPose(data), map.spec().orientation), v));
        map.increment(v);
        added.push_back(data.globalPose(chain.base).inverse(Eigen::Isometry) * data.globalPose(chain.tcp));
    }
    for (const Pose& p : added)
        EXPECT_TRUE(map.isReachable(p));
    // A seeded fill answers for fresh configurations' poses.
    FillRequest request;
    request.samples = 300000;
    request.threads = 2;
    request.seed = 5;
    WorkspaceMap filled(map.spec(), chain.describe(MapKind::Reachability));
    fillReachability(chain, filled, request);
    int reachable = 0;
    const int n = 2000;
    Pose moved = Pose::Identity();
    moved.translation() << 1000, -500, 0;
    data.basePose = moved; // the robot's place in the world does not matter (base-relative map)
    for (int i = 0; i < n; ++i)
    {
        model::randomConfiguration(*model, random, q);
        data.q = q;
        model::forwardKinematics(*model, data);
        reachable += filled.isReachable(chain.relativeTcpPose(data));
    }
    // At 100 mm / 0.8 rad and 300000 samples of a 10-joint chain about 80 % of fresh poses fall
    // into filled cells (79.6 % measured); a wrong frame or parametrisation gives next to none.
    EXPECT_GT(reachable, 0.7 * n) << reachable << " of " << n;
    // Poses far outside the arm's reach are not.
    Pose far = Pose::Identity();
    far.translation() << 5000, 0, 0;
    EXPECT_FALSE(filled.isReachable(far));
}
