// Path post-processing: Simox's own ShortcutProcessor case (spec/simox-algorithms.md 2.6), the
// arc-length shortcuts and pruning on the maze, lengths and resampling.
#include "planning_test_support.hpp"

#include <simox/planning/path.hpp>
#include <simox/planning/path_shortcutting.hpp>
#include <simox/planning/planners/birrt.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using simox::planning::Path;
using simox::planning::State;

namespace
{

std::shared_ptr<const simox::planning::SpaceInformation> freePlane()
{
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(-2, -2),
                                                               Eigen::Vector2d(2, 2));
    auto free = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State&) { return true; });
    return std::make_shared<simox::planning::SpaceInformation>(space, free, 0.01);
}

Path simoxCase() // (-1, 0) -> (0, 1) -> (1, 1) -> (1, 0)
{
    return {Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1),
            Eigen::Vector2d(1, 0)};
}

} // namespace

TEST(ShortenSolutionRandom, SimoxsCaseTakesOnlyTheThreeValidShortcuts)
{
    const auto si = freePlane();
    const double before = simox::planning::pathLength(si->space(), simoxCase());
    EXPECT_NEAR(before, std::sqrt(2.0) + 2.0, 1e-12);
    // One loop each: the shortcut (0,2) leaves sqrt(5) + 1, (0,3) leaves 2, (1,3) sqrt(2) x 2.
    const std::set<long> expected{std::lround(1e6 * (std::sqrt(5.0) + 1.0)), 2000000,
                                  std::lround(1e6 * 2.0 * std::sqrt(2.0))};
    std::set<long> seen;
    for (std::uint64_t seed = 0; seed < 200; ++seed)
    {
        simox::planning::ShortcutStatistics stats;
        const Path shortened = simox::planning::shortenSolutionRandom(*si, simoxCase(), 1, 30, 10.0,
                                                                      seed, &stats);
        EXPECT_EQ(stats.accepted, 1);
        EXPECT_EQ(shortened.front(), simoxCase().front());
        EXPECT_EQ(shortened.back(), simoxCase().back());
        const double after = simox::planning::pathLength(si->space(), shortened);
        EXPECT_LE(after, before);
        const long key = std::lround(1e6 * after);
        EXPECT_TRUE(expected.count(key)) << "length " << after;
        seen.insert(key);
    }
    EXPECT_EQ(seen, expected);
}

TEST(ShortenSolutionRandom, ResamplesTheShortcutEverySamplingSize)
{
    const auto si = freePlane();
    // The seeds whose one loop takes the shortcut (0, 3): the straight line from (-1, 0) to
    // (1, 0), 2 long, resampled every 0.25 (9 states).
    int straightened = 0;
    for (std::uint64_t seed = 0; seed < 50; ++seed)
    {
        const Path shortened =
            simox::planning::shortenSolutionRandom(*si, simoxCase(), 1, 30, 0.25, seed);
        if (std::abs(simox::planning::pathLength(si->space(), shortened) - 2.0) > 1e-9)
            continue;
        ++straightened;
        ASSERT_EQ(shortened.size(), 9u);
        for (std::size_t i = 0; i + 1 < shortened.size(); ++i)
            EXPECT_NEAR((shortened[i + 1] - shortened[i]).norm(), 0.25, 1e-12);
    }
    EXPECT_GT(straightened, 0);
}

TEST(PrunePath, RemovesStatesWhoseNeighboursSeeEachOther)
{
    const auto si = simox::test::mazeSpace();
    // Five states on a line on the left side: only the ends stay.
    const Path line{Eigen::Vector2d(1, 1), Eigen::Vector2d(1.5, 2), Eigen::Vector2d(2, 3),
                    Eigen::Vector2d(2.5, 4), Eigen::Vector2d(1, 8)};
    const Path pruned = simox::planning::prunePath(*si, line);
    ASSERT_EQ(pruned.size(), 2u);
    EXPECT_EQ(pruned.front(), line.front());
    EXPECT_EQ(pruned.back(), line.back());
}

TEST(ShortcutPath, ShortensAMazePathAndKeepsItValid)
{
    const auto si = simox::test::mazeSpace();
    simox::planning::BiRrt planner;
    planner.setup(si, {{"seed", std::int64_t{3}}});
    const auto result = planner.solve(Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 9), 10.0);
    ASSERT_TRUE(result.status.solved());
    simox::planning::ShortcutOptions options;
    options.attempts = 200;
    simox::planning::ShortcutStatistics stats;
    const Path shortened = simox::planning::shortcutPath(*si, result.path, options, &stats);
    EXPECT_TRUE(simox::test::pathIsFree(shortened));
    EXPECT_EQ(shortened.front(), result.path.front());
    EXPECT_EQ(shortened.back(), result.path.back());
    EXPECT_LE(stats.lengthAfter, stats.lengthBefore);
    // The shortest path bends once in the passage: (1,1) -> (4.5..5.5, 4.8..5.2) -> (9,9) is at
    // least |(4.5,4.8)-(1,1)| + |(9,9)-(5.5,5.2)| = 5.17 + 5.17; within 5 % of it after 200 tries.
    const double shortest = (Eigen::Vector2d(4.5, 4.8) - Eigen::Vector2d(1, 1)).norm() + 1.0 +
                            (Eigen::Vector2d(9, 9) - Eigen::Vector2d(5.5, 5.2)).norm();
    EXPECT_GE(stats.lengthAfter, shortest - 1e-6);
    EXPECT_LE(stats.lengthAfter, 1.05 * shortest);
    // The same seed, the same result.
    const Path again = simox::planning::shortcutPath(*si, result.path, options);
    EXPECT_EQ(again, shortened);
}

TEST(Path, LengthDensifyAndStateAt)
{
    const auto si = freePlane();
    const Path path = simoxCase();
    const Path dense = simox::planning::densifyPath(si->space(), path, 0.3);
    EXPECT_NEAR(simox::planning::pathLength(si->space(), dense),
                simox::planning::pathLength(si->space(), path), 1e-12);
    for (std::size_t i = 0; i + 1 < dense.size(); ++i)
        EXPECT_LE((dense[i + 1] - dense[i]).norm(), 0.3 + 1e-12);
    // Half of sqrt(2) + 2 lies on the second segment.
    const State middle = simox::planning::pathStateAt(si->space(), path, 0.5);
    EXPECT_NEAR(middle[1], 1.0, 1e-12);
    EXPECT_NEAR(middle[0], (std::sqrt(2.0) + 2.0) / 2.0 - std::sqrt(2.0), 1e-12);
    EXPECT_THROW(simox::planning::densifyPath(si->space(), path, 0.0), simox::Exception);
}
