#include <VirtualRobot/RuntimeEnvironment.h>

#include <simox/io/load_options.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>

namespace VirtualRobot
{

namespace fs = std::filesystem;

namespace
{

// The library's one piece of global mutable state (the manual's static API needs it).
struct State
{
    std::mutex mutex;
    bool initialised = false;
    std::vector<std::string> dataPaths;
    std::vector<std::pair<std::string, std::string>> keys; // key, description
    std::map<std::string, std::string> values;
    std::vector<std::pair<std::string, std::string>> packages; // name, folder
};

State& state()
{
    static State s;
    return s;
}

std::string normalised(const std::string& path)
{
    std::error_code ec;
    fs::path p = fs::absolute(fs::path(path), ec);
    if (ec)
        p = fs::path(path);
    p = p.lexically_normal();
    std::string s = p.string();
    while (s.size() > 1 && s.back() == '/')
        s.pop_back();
    return s;
}

bool addDataPathLocked(State& s, const std::string& path, bool quiet)
{
    std::error_code ec;
    if (path.empty() || !fs::is_directory(path, ec))
    {
        if (!quiet)
            std::cerr << "RuntimeEnvironment: data path <" << path
                      << "> is not a directory, ignored\n";
        return false;
    }
    const std::string p = normalised(path);
    for (const std::string& known : s.dataPaths)
        if (known == p)
            return true;
    s.dataPaths.push_back(p);
    return true;
}

void initialiseLocked(State& s)
{
    if (s.initialised)
        return;
    s.initialised = true;
    for (const char* variable : {"SIMOX_DATA_PATH", "VIRTUAL_ROBOT_DATA_PATH"})
        if (const char* value = std::getenv(variable))
            addDataPathLocked(s, value, true);
#ifdef SIMOX_PROJECT_DATA_DIR
    addDataPathLocked(s, SIMOX_PROJECT_DATA_DIR, true);
#endif
}

bool isConsideredLocked(const State& s, const std::string& key)
{
    for (const auto& k : s.keys)
        if (k.first == key)
            return true;
    return false;
}

} // namespace

bool RuntimeEnvironment::addDataPath(const std::string& path, bool quiet)
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    initialiseLocked(s);
    return addDataPathLocked(s, path, quiet);
}

std::vector<std::string> RuntimeEnvironment::getDataPaths()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    initialiseLocked(s);
    return s.dataPaths;
}

void RuntimeEnvironment::processCommandLine(int argc, char* argv[])
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    initialiseLocked(s);
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i] ? argv[i] : "";
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0)
            continue;
        std::string key = arg.substr(2);
        std::string value;
        bool hasInlineValue = false;
        if (const auto eq = key.find('='); eq != std::string::npos)
        {
            value = key.substr(eq + 1);
            key = key.substr(0, eq);
            hasInlineValue = true;
        }
        const bool isDataPath = key == "data-path";
        if (!isDataPath && !isConsideredLocked(s, key))
            continue;
        if (!hasInlineValue)
        {
            if (i + 1 >= argc || !argv[i + 1])
            {
                std::cerr << "RuntimeEnvironment: --" << key << " expects a value\n";
                continue;
            }
            value = argv[++i];
        }
        if (isDataPath)
            addDataPathLocked(s, value, false);
        else
            s.values[key] = value;
    }
}

void RuntimeEnvironment::considerKey(const std::string& key, const std::string& description)
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (!isConsideredLocked(s, key))
        s.keys.emplace_back(key, description);
}

std::vector<std::string> RuntimeEnvironment::getConsideredKeys()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    std::vector<std::string> result;
    for (const auto& k : s.keys)
        result.push_back(k.first);
    return result;
}

bool RuntimeEnvironment::hasValue(const std::string& key)
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.values.count(key) > 0;
}

std::string RuntimeEnvironment::getValue(const std::string& key, const std::string& defaultValue)
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    auto it = s.values.find(key);
    return it == s.values.end() ? defaultValue : it->second;
}

std::map<std::string, std::string> RuntimeEnvironment::getKeyValues()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.values;
}

void RuntimeEnvironment::addKeyValuePair(const std::string& key, const std::string& value)
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    s.values[key] = value;
}

bool RuntimeEnvironment::getDataFileAbsolute(std::string& fileName)
{
    // The engine's rule (simox::io::findDataFile), over this program's data paths.
    const std::vector<std::string> paths = getDataPaths();
    const std::optional<fs::path> found =
        simox::io::findDataFile(fileName, std::vector<fs::path>(paths.begin(), paths.end()));
    if (!found)
        return false;
    fileName = found->string();
    return true;
}

void RuntimeEnvironment::print()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    initialiseLocked(s);
    std::cout << " ******** VirtualRobot::RuntimeEnvironment ********\n";
    std::cout << " * Data paths:\n";
    for (const std::string& p : s.dataPaths)
        std::cout << " * " << p << '\n';
    if (!s.keys.empty())
    {
        std::cout << " * Keys:\n";
        for (const auto& [key, description] : s.keys)
        {
            std::cout << " * --" << key;
            if (!description.empty())
                std::cout << ": " << description;
            auto it = s.values.find(key);
            if (it != s.values.end())
                std::cout << " = " << it->second;
            std::cout << '\n';
        }
    }
}

void RuntimeEnvironment::cleanup()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    s.initialised = false;
    s.dataPaths.clear();
    s.keys.clear();
    s.values.clear();
    s.packages.clear();
}

bool RuntimeEnvironment::addPackagePath(const std::string& name, const std::string& folder)
{
    std::error_code ec;
    if (name.empty() || !fs::is_directory(folder, ec))
        return false;
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    s.packages.emplace_back(name, normalised(folder));
    return true;
}

std::vector<std::pair<std::string, std::string>> RuntimeEnvironment::getPackagePaths()
{
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.packages;
}

} // namespace VirtualRobot
