#include <simox/io/load_options.hpp>

#include <simox/core/input_file.hpp>
#include <system_error>

namespace simox::io
{
namespace fs = std::filesystem;

std::string dataFileNotFoundReason(const std::string& name)
{
    std::error_code ec;
    if (!name.empty() && fs::exists(name, ec))
        return whyNotARegularFile(name);
    return "no such file (also searched the data paths)";
}

std::optional<fs::path> findDataFile(const std::string& name, const std::vector<fs::path>& dataPaths)
{
    if (name.empty())
        return std::nullopt;
    std::error_code ec;
    if (fs::is_regular_file(name, ec))
    {
        fs::path p = fs::absolute(fs::path(name), ec);
        if (ec)
            p = fs::path(name);
        std::string s = p.lexically_normal().string();
        while (s.size() > 1 && s.back() == '/')
            s.pop_back();
        return fs::path(s);
    }
    // Simox joined with Boost.Filesystem v3, which appends even "/robots/x.xml" (spec 2.1).
    const std::size_t start = name.find_first_not_of('/');
    if (start == std::string::npos)
        return std::nullopt;
    const std::string relative = name.substr(start);
    for (const fs::path& dataPath : dataPaths)
    {
        const fs::path candidate = dataPath / relative;
        if (fs::is_regular_file(candidate, ec))
            return candidate.lexically_normal();
    }
    return std::nullopt;
}

} // namespace simox::io
