#pragma once
// Locating ../shared (robots, objects, benchmark problems) from tests. When it is absent
// (a user's fresh clone) tests that need it skip with a message naming what is missing; under
// CI with ../shared present (and every plugin built) a missing file fails (skip_policy.hpp).

#include "skip_policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace simox::test
{

inline std::filesystem::path sharedDir() { return std::filesystem::path(SIMOX_SHARED_DIR); }
inline std::filesystem::path projectDataDir() { return std::filesystem::path(SIMOX_PROJECT_DATA_DIR); }
inline std::filesystem::path testDataDir() { return std::filesystem::path(SIMOX_TEST_DATA_DIR); }

/// Path below ../shared, e.g. sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").
inline std::filesystem::path sharedPath(const std::string& relative) { return sharedDir() / relative; }

} // namespace simox::test

/// Skips the current test when the given path below ../shared does not exist (fails instead
/// under SIMOX_SKIP_OR_FAIL's rule). `relative` is below ../shared, or an absolute path there.
#define SIMOX_REQUIRE_SHARED(relative)                                                             \
    do                                                                                             \
    {                                                                                              \
        if (!std::filesystem::exists(::simox::test::sharedPath(relative)))                         \
            SIMOX_SKIP_OR_FAIL("missing " << ::simox::test::sharedPath(relative).string()          \
                                          << " (../shared is not present, or lacks it)");          \
    } while (false)
