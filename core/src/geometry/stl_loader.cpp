#include "read_file.hpp"
#include "text_scanner.hpp"

#include <simox/geometry/mesh_post_processing.hpp>
#include <simox/geometry/obj_loader.hpp>
#include <simox/geometry/stl_loader.hpp>

#include <simox/core/exception.hpp>

#include <cmath>
#include <cstring>

namespace simox::geometry
{
namespace
{

constexpr std::size_t kBinaryHeaderSize = 80;
constexpr std::size_t kBinaryPreambleSize = 84; // header + uint32 triangle count
constexpr std::size_t kBinaryTriangleSize = 50; // normal, 3 vertices, uint16 attribute

std::uint32_t readUint32LittleEndian(const char* bytes)
{
    const auto* b = reinterpret_cast<const unsigned char*>(bytes);
    return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
           (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float readFloatLittleEndian(const char* bytes)
{
    const std::uint32_t bits = readUint32LittleEndian(bytes);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

/// True when the file starts with "solid" and its head is text: binary STLs whose header begins
/// with "solid" have control bytes in their triangle records.
bool looksLikeAsciiStl(const MeshFileHeader& header)
{
    if (!header.startsWith("solid"))
        return false;
    for (char c : header.head)
    {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r' && byte != '\f' &&
            byte != '\v')
            return false;
    }
    return true;
}

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& message)
{
    if (line > 0)
        throw simox::Exception(path.string(), line, message);
    throw simox::Exception(path.string() + ": " + message);
}

void readBinary(const std::filesystem::path& path, const std::string& data, TriMesh& mesh)
{
    if (data.size() < kBinaryPreambleSize)
        fail(path, 0,
             "binary STL is truncated: expected at least 84 bytes, got " +
                 std::to_string(data.size()));
    const std::uint32_t count = readUint32LittleEndian(data.data() + kBinaryHeaderSize);
    const std::uint64_t expected =
        kBinaryPreambleSize + static_cast<std::uint64_t>(count) * kBinaryTriangleSize;
    if (expected != data.size())
        fail(path, 0,
             "binary STL header declares " + std::to_string(count) + " triangles (" +
                 std::to_string(expected) + " bytes) but the file has " +
                 std::to_string(data.size()) + " bytes");
    mesh.vertices.reserve(3u * count);
    mesh.triangles.reserve(count);
    for (std::uint32_t t = 0; t < count; ++t)
    {
        const char* record = data.data() + kBinaryPreambleSize + std::size_t(t) * kBinaryTriangleSize;
        const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
        for (int k = 0; k < 3; ++k)
        {
            const char* v = record + 12 + 12 * k; // skip the stored normal: recomputed
            const Eigen::Vector3f p(readFloatLittleEndian(v), readFloatLittleEndian(v + 4),
                                    readFloatLittleEndian(v + 8));
            if (!p.allFinite())
                fail(path, 0, "binary STL triangle " + std::to_string(t) + " has a non-finite vertex");
            mesh.vertices.push_back(p);
        }
        mesh.triangles.push_back({first, first + 1, first + 2});
    }
}

void readAscii(const std::filesystem::path& path, const std::string& data, TriMesh& mesh)
{
    detail::TextScanner scanner(data);
    enum class State
    {
        BeforeSolid,
        InSolid,
        InFacet,
        InLoop,
        AfterLoop
    } state = State::BeforeSolid;
    std::vector<std::uint32_t> loop;
    bool sawSolid = false;
    const auto expect = [&](const char* what) {
        fail(path, scanner.lineNumber(), std::string("ASCII STL: expected ") + what);
    };
    while (scanner.nextLine())
    {
        const std::string_view keyword = scanner.token();
        if (keyword.empty())
            continue;
        switch (state)
        {
        case State::BeforeSolid:
            if (!detail::equalsKeyword(keyword, "solid"))
                expect("'solid'");
            sawSolid = true;
            scanner.rest();
            state = State::InSolid;
            break;
        case State::InSolid:
            if (detail::equalsKeyword(keyword, "endsolid"))
            {
                scanner.rest();
                state = State::BeforeSolid;
            }
            else if (detail::equalsKeyword(keyword, "facet"))
                state = State::InFacet; // the stored normal is ignored: recomputed
            else
                expect("'facet' or 'endsolid'");
            break;
        case State::InFacet:
            if (!detail::equalsKeyword(keyword, "outer") ||
                !detail::equalsKeyword(scanner.token(), "loop"))
                expect("'outer loop'");
            loop.clear();
            state = State::InLoop;
            break;
        case State::InLoop:
            if (detail::equalsKeyword(keyword, "vertex"))
            {
                Eigen::Vector3d p;
                for (int k = 0; k < 3; ++k)
                    if (!detail::parseNumber(scanner.token(), p[k]))
                        expect("three numbers after 'vertex'");
                if (!p.allFinite())
                    fail(path, scanner.lineNumber(), "ASCII STL: non-finite vertex");
                loop.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
                mesh.vertices.push_back(p.cast<float>());
            }
            else if (detail::equalsKeyword(keyword, "endloop"))
            {
                if (loop.size() < 3)
                    fail(path, scanner.lineNumber(),
                         "ASCII STL: a facet needs 3 vertices, got " + std::to_string(loop.size()));
                for (std::size_t k = 1; k + 1 < loop.size(); ++k) // polygons as fans
                    mesh.triangles.push_back({loop[0], loop[k], loop[k + 1]});
                state = State::AfterLoop;
            }
            else
                expect("'vertex' or 'endloop'");
            break;
        case State::AfterLoop:
            if (!detail::equalsKeyword(keyword, "endfacet"))
                expect("'endfacet'");
            state = State::InSolid;
            break;
        }
    }
    if (!sawSolid)
        fail(path, 0, "ASCII STL: no 'solid' found");
    if (state != State::BeforeSolid && state != State::InSolid)
        fail(path, scanner.lineNumber(), "ASCII STL is truncated inside a facet");
}

} // namespace

std::vector<std::string> StlLoader::formats() const
{
    return {"STL (binary)", "STL (ASCII)"};
}

bool StlLoader::isBinaryStl(const MeshFileHeader& header)
{
    if (header.fileSize < kBinaryPreambleSize || header.head.size() < kBinaryPreambleSize)
        return false;
    const std::uint32_t count = readUint32LittleEndian(header.head.data() + kBinaryHeaderSize);
    return header.fileSize ==
           kBinaryPreambleSize + static_cast<std::uint64_t>(count) * kBinaryTriangleSize;
}

bool StlLoader::doCanRead(const MeshFileHeader& header) const
{
    if (isBinaryStl(header) || looksLikeAsciiStl(header))
        return true;
    // A damaged binary STL has no signature; take it by its name so the error says what is wrong
    // rather than "unknown format" -- unless the content is another format (an OBJ named .stl):
    // the format comes from the content, the name is only a hint.
    const std::string ext = header.lowerExtension();
    return (ext == ".stl" || ext == ".stlb") && !header.startsWith("solid") &&
           !header.startsWith("#") && !ObjLoader().canRead(header);
}

MeshLoadResult StlLoader::doLoad(const std::filesystem::path& path, const MeshLoadOptions& options) const
{
    const MeshFileHeader header = MeshFileHeader::read(path);
    if (header.fileSize == 0)
        fail(path, 0, "STL file is empty");
    const std::string data = detail::readWholeFile(path);
    MeshLoadResult result;
    result.loader = name();
    result.unitScale = kUnitScale;
    if (isBinaryStl(header) || !looksLikeAsciiStl(header))
    {
        result.format = "stl-binary";
        readBinary(path, data, result.mesh);
    }
    else
    {
        result.format = "stl-ascii";
        readAscii(path, data, result.mesh);
    }
    finishLoadedMesh(result.mesh, kUnitScale, options, path.string());
    return result;
}

} // namespace simox::geometry
