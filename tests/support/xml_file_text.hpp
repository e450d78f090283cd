#pragma once
// Helpers shared by the robot, object and scene I/O tests: counts taken from a file's own text (so the
// expected numbers are never typed in by hand) and the line a piece of text is on.

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

namespace simox::test
{

inline std::string readText(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The text with every comment removed the way Simox's parser ends them, at the first "-->".
/// The comments' line breaks stay, so line numbers are those of the file.
inline std::string withoutComments(const std::string& text)
{
    std::string out;
    std::size_t pos = 0;
    while (true)
    {
        const std::size_t open = text.find("<!--", pos);
        if (open == std::string::npos)
            break;
        out.append(text, pos, open - pos);
        const std::size_t close = text.find("-->", open + 4);
        const std::size_t end = close == std::string::npos ? text.size() : close + 3;
        out.append(static_cast<std::size_t>(
                       std::count(text.begin() + static_cast<std::ptrdiff_t>(open),
                                  text.begin() + static_cast<std::ptrdiff_t>(end), '\n')),
                   '\n');
        if (close == std::string::npos)
            return out;
        pos = end;
    }
    out.append(text, pos, std::string::npos);
    return out;
}

/// How many start tags named `tag` (any case) the text has outside comments.
inline std::size_t countTags(const std::string& text, const std::string& tag)
{
    const std::string clean = withoutComments(text);
    const std::regex start("<" + tag + "[\\s/>]", std::regex::icase);
    return static_cast<std::size_t>(std::distance(
        std::sregex_iterator(clean.begin(), clean.end(), start), std::sregex_iterator()));
}

/// The 1-based line of the first occurrence of `needle` outside comments in the file; 0 when
/// absent.
inline int lineOf(const std::filesystem::path& file, const std::string& needle)
{
    const std::string text = withoutComments(readText(file));
    const std::size_t at = text.find(needle);
    if (at == std::string::npos)
        return 0;
    return 1 + static_cast<int>(
                   std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// Runs `load`, expects a VirtualRobotException at `file`:`line` whose message contains `expected`.
inline void expectLoadError(const std::function<void()>& load, const std::filesystem::path& file,
                            int line, const std::string& expected)
{
    ASSERT_GT(line, 0) << "marker not found in " << file;
    try
    {
        load();
        ADD_FAILURE() << "no exception for " << file;
    }
    catch (const simox::Exception& e)
    {
        EXPECT_EQ(std::filesystem::path(e.file()).filename(), file.filename()) << e.what();
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
            << "expected '" << expected << "' in: " << e.what();
        const std::string prefix = e.file() + ":" + std::to_string(e.line()) + ": ";
        EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u)
            << "not FILE:LINE: ... : " << e.what();
    }
}

} // namespace simox::test
