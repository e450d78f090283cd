#include <simox/io/model_reader.hpp>

#include "model_readers.hpp"
#include "xml_reading.hpp"

#include <simox/core/exception.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace simox::io
{
namespace fs = std::filesystem;

ModelReader::~ModelReader() = default;

const char* toString(ModelFormat format)
{
    switch (format)
    {
    case ModelFormat::SimoxXml:
        return "simox";
    case ModelFormat::Urdf:
        return "urdf";
    case ModelFormat::Mjcf:
        return "mjcf";
    }
    return "?";
}

ModelFormat detectModelFormat(const xml::Document& document)
{
    for (const auto& e : document.documentNode().children())
    {
        if (e->name() == "mujoco")
            return ModelFormat::Mjcf;
        if (e->name() == "robot" && !e->attribute("rootnode") && e->firstChild("link"))
            return ModelFormat::Urdf;
        if (e->is("robot") || e->is("model"))
            return ModelFormat::SimoxXml;
    }
    return ModelFormat::SimoxXml;
}

const ModelReader& modelReader(ModelFormat format)
{
    switch (format)
    {
    case ModelFormat::Urdf:
        return detail::urdfReader();
    case ModelFormat::Mjcf:
        return detail::mjcfReader();
    case ModelFormat::SimoxXml:
        break;
    }
    return detail::simoxXmlReader();
}

ModelFormat detectModelFileFormat(const fs::path& file, const LoadOptions& options)
{
    const std::optional<fs::path> resolved = findDataFile(file.string(), options.dataPaths);
    if (!resolved)
        throw simox::Exception(file.string(), 0, "cannot open robot file: " + dataFileNotFoundReason(file.string()));
    return detectModelFormat(xml::Document::parseFile(resolved->string()));
}

namespace detail
{

namespace
{
bool isFile(const fs::path& p)
{
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}
} // namespace

std::optional<fs::path> resolveModelFile(const std::string& uri, const fs::path& baseDir, const LoadOptions& options,
                                         std::string* searched)
{
    std::vector<fs::path> candidates;
    if (uri.rfind("package://", 0) == 0)
    {
        const std::string rest = uri.substr(10);
        const std::size_t slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
        for (const auto& [package, dir] : options.packages)
            if (package == name)
                candidates.push_back(dir / inside);
        for (const fs::path& p : options.packageSearchPaths)
        {
            candidates.push_back(p / name / inside);
            if (p.filename() == name)
                candidates.push_back(p / inside);
        }
        for (const fs::path& p : options.dataPaths)
            candidates.push_back(p / name / inside);
        // A package's files usually sit beside the description: the nearest folder above named
        // like the package, else the nearest folder above below which the rest exists.
        if (!baseDir.empty())
        {
            const fs::path base = fs::absolute(baseDir).lexically_normal();
            for (fs::path a = base; !a.empty(); a = a.parent_path())
            {
                if (a.filename() == name)
                    candidates.push_back(a / inside);
                if (a == a.parent_path())
                    break;
            }
            for (fs::path a = base; !a.empty(); a = a.parent_path())
            {
                candidates.push_back(a / inside);
                if (a == a.parent_path())
                    break;
            }
        }
    }
    else
    {
        const std::string path = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
        const fs::path p(path);
        if (p.is_absolute())
            candidates.push_back(p);
        else
        {
            candidates.push_back(baseDir / p);
            for (const fs::path& d : options.dataPaths)
                candidates.push_back(d / p);
        }
    }
    for (const fs::path& c : candidates)
        if (isFile(c))
            return c.lexically_normal();
    if (searched)
    {
        searched->clear();
        const std::size_t shown = std::min<std::size_t>(candidates.size(), 4);
        for (std::size_t i = 0; i < shown; ++i)
            *searched += (i ? ", " : "") + candidates[i].lexically_normal().string();
        if (candidates.size() > shown)
            *searched += " and " + std::to_string(candidates.size() - shown) + " more";
        if (uri.rfind("package://", 0) == 0)
            *searched += " (map the package with --package NAME=DIR, LoadOptions::packages or ROS_PACKAGE_PATH)";
    }
    return std::nullopt;
}

LoadOptions withWarningSink(const LoadOptions& options)
{
    LoadOptions o = options;
    if (!o.warnings)
        o.warnings = simox::stderrWarningSink();
    return o;
}

std::vector<double> parseNumbers(const simox::xml::Element& e, const simox::xml::Attribute& a, std::size_t count)
{
    std::vector<double> values;
    const std::string& s = a.value;
    const char* p = s.c_str();
    const char* end = p + s.size();
    bool bad = false;
    while (true)
    {
        while (p < end && std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        if (p >= end)
            break;
        char* next = nullptr;
        const double v = std::strtod(p, &next);
        if (next == p || (next < end && !std::isspace(static_cast<unsigned char>(*next))) || !std::isfinite(v))
        {
            bad = true;
            break;
        }
        values.push_back(v);
        p = next;
    }
    if (bad || values.size() != count)
        fail(e, a, "<" + e.name() + "> attribute '" + a.name + "': expected " + std::to_string(count) +
                       " finite numbers, got \"" + s + "\"");
    return values;
}

Eigen::Vector3d parseVector3(const simox::xml::Element& e, const simox::xml::Attribute& a)
{
    const std::vector<double> v = parseNumbers(e, a, 3);
    return {v[0], v[1], v[2]};
}

} // namespace detail
} // namespace simox::io
