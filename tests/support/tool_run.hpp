#pragma once
// Running a command-line program as a user does, for the tests of `simox` commands.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace simox::test
{

/// What a program printed and how it ended.
struct ToolRun
{
    int status; ///< the exit status; -1 when it died from a signal
    std::string out;
    std::string err;
};

inline std::string readWholeFile(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Runs `commandLine` through the shell, its output captured in files inside `scratchDir`.
inline ToolRun runCommand(const std::string& commandLine, const std::filesystem::path& scratchDir)
{
    const std::filesystem::path out = scratchDir / "out.txt", err = scratchDir / "err.txt";
    const int raw = std::system((commandLine + " > " + out.string() + " 2> " + err.string()).c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readWholeFile(out), readWholeFile(err)};
}

} // namespace simox::test
