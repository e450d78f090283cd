#pragma once
// Running `simox render` from the picture tests: without a display, skipped where no offscreen
// GL context can be had, and comparing the pictures it writes.

#include "temp_dir.hpp"
#include "tool_run.hpp"

#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#include <string>

#ifdef SIMOX_TOOL

namespace simox::test
{

inline ToolRun runRenderTool(const TempDir& dir, const std::string& arguments)
{
    return runCommand("env -u DISPLAY " + std::string(SIMOX_TOOL) + " " + arguments, dir.path);
}

/// Pixels whose colour differs between two pictures of one size.
inline std::size_t differingPixels(const visualization::Image& a, const visualization::Image& b)
{
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4)
        count += (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ? 1 : 0;
    return count;
}

} // namespace simox::test

/// Skips the test when there is no offscreen GL here (as a missing context says).
#define SKIP_WITHOUT_GL(run)                                                                                 \
    if ((run).status != 0 && (run).err.find("no offscreen OpenGL context") != std::string::npos)            \
    GTEST_SKIP() << (run).err

#endif
