#include <simox/core/input_file.hpp>
#include <simox/geometry/mesh_loader.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace simox::geometry
{

MeshLoader::~MeshLoader() = default;

MeshFileHeader MeshFileHeader::read(const std::filesystem::path& path)
{
    if (const std::string why = whyNotARegularFile(path); !why.empty())
        throw simox::Exception(path.string() + ": " + why);
    std::error_code error;
    MeshFileHeader header;
    header.path = path;
    header.fileSize = std::filesystem::file_size(path, error);
    if (error)
        throw simox::Exception(path.string() + ": cannot read the file size (" +
                                                  error.message() + ")");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw simox::Exception(path.string() + ": cannot open the file");
    header.head.resize(static_cast<std::size_t>(
        std::min<std::uintmax_t>(kHeadSize, header.fileSize)));
    in.read(header.head.data(), static_cast<std::streamsize>(header.head.size()));
    header.head.resize(static_cast<std::size_t>(in.gcount()));
    return header;
}

bool MeshFileHeader::startsWith(const std::string& prefix) const
{
    std::size_t start = 0;
    // Skip a UTF-8 byte order mark and leading whitespace.
    if (head.compare(0, 3, "\xEF\xBB\xBF") == 0)
        start = 3;
    while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start])))
        ++start;
    return head.compare(start, prefix.size(), prefix) == 0;
}

std::string MeshFileHeader::lowerExtension() const
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace simox::geometry
