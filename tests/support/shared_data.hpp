#pragma once
// Locating ../shared (robots, objects, benchmark problems) from tests. When it is absent
// (a user's fresh clone) tests that need it skip with a message naming what is missing.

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

/// Skips the current test when the given path below ../shared does not exist.
#define SIMOX_REQUIRE_SHARED(relative)                                                             \
    do                                                                                             \
    {                                                                                              \
        if (!std::filesystem::exists(::simox::test::sharedPath(relative)))                         \
            GTEST_SKIP() << "missing " << ::simox::test::sharedPath(relative).string()             \
                         << " (the shared data folder ../shared is not present)";                 \
    } while (false)
