// PNG reading and writing with zlib: 8-bit, non-interlaced. Enough for pictures the renderers
// make and for reading them back in tests; not a general image library.
#include <simox/core/atomic_file.hpp>
#include <simox/visualization/image.hpp>

#include <simox/core/exception.hpp>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace simox::visualization
{

namespace
{

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void putU32(std::string& out, std::uint32_t v)
{
    out.push_back(static_cast<char>(v >> 24));
    out.push_back(static_cast<char>(v >> 16));
    out.push_back(static_cast<char>(v >> 8));
    out.push_back(static_cast<char>(v));
}

std::uint32_t getU32(const unsigned char* p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

void putChunk(std::string& out, const char type[4], const std::string& data)
{
    putU32(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.append(type, 4);
    out += data;
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), static_cast<uInt>(out.size() - start));
    putU32(out, static_cast<std::uint32_t>(crc));
}

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
    throw simox::Exception(path + ": " + what);
}

int paeth(int a, int b, int c)
{
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
}

} // namespace

void writePng(const std::string& path, const Image& image)
{
    if (image.empty() || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        fail(path, "cannot write an empty or inconsistent image (" + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + ", " + std::to_string(image.rgba.size()) + " bytes)");
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    std::string raw;
    raw.reserve((row + 1) * image.height);
    for (int y = 0; y < image.height; ++y)
    {
        raw.push_back('\0'); // filter: none
        raw.append(reinterpret_cast<const char*>(image.rgba.data() + y * row), row);
    }
    uLongf packedSize = compressBound(static_cast<uLong>(raw.size()));
    std::string packed(packedSize, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(raw.data()),
                  static_cast<uLong>(raw.size()), 6) != Z_OK)
        fail(path, "zlib could not compress the image");
    packed.resize(packedSize);

    std::string file(kSignature.begin(), kSignature.end());
    std::string header;
    putU32(header, static_cast<std::uint32_t>(image.width));
    putU32(header, static_cast<std::uint32_t>(image.height));
    header += std::string{'\x08', '\x06', '\0', '\0', '\0'}; // 8 bit, RGBA, deflate, adaptive, progressive off
    putChunk(file, "IHDR", header);
    putChunk(file, "IDAT", packed);
    putChunk(file, "IEND", "");
    writeFileAtomically(path, file);
}

Image readPng(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, "cannot open the file");
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
    if (file.size() < 8 || !std::equal(kSignature.begin(), kSignature.end(), bytes))
        fail(path, "not a PNG file (bad signature)");

    int width = 0, height = 0, channels = 0;
    std::string packed;
    bool ended = false;
    for (std::size_t pos = 8; pos < file.size() && !ended;)
    {
        if (pos + 12 > file.size())
            fail(path, "truncated chunk at byte " + std::to_string(pos));
        const std::uint32_t length = getU32(bytes + pos);
        if (length > file.size() - pos - 12)
            fail(path, "chunk at byte " + std::to_string(pos) + " runs past the end of the file");
        const std::string type(file, pos + 4, 4);
        const unsigned char* data = bytes + pos + 8;
        if (type == "IHDR")
        {
            if (length != 13)
                fail(path, "IHDR has length " + std::to_string(length) + ", expected 13");
            width = static_cast<int>(getU32(data));
            height = static_cast<int>(getU32(data + 4));
            const int depth = data[8], colorType = data[9], interlace = data[12];
            if (depth != 8)
                fail(path, "bit depth " + std::to_string(depth) + " is not supported (expected 8)");
            if (interlace != 0)
                fail(path, "interlaced PNGs are not supported");
            switch (colorType)
            {
            case 0: channels = 1; break;
            case 2: channels = 3; break;
            case 4: channels = 2; break;
            case 6: channels = 4; break;
            default: fail(path, "colour type " + std::to_string(colorType) + " is not supported (palette?)");
            }
            if (width <= 0 || height <= 0 || width > 1 << 15 || height > 1 << 15)
                fail(path, "implausible size " + std::to_string(width) + "x" + std::to_string(height));
        }
        else if (type == "IDAT")
            packed.append(reinterpret_cast<const char*>(data), length);
        else if (type == "IEND")
            ended = true;
        pos += 12 + length;
    }
    if (channels == 0)
        fail(path, "no IHDR chunk");
    if (packed.empty())
        fail(path, "no image data (IDAT)");

    const std::size_t stride = static_cast<std::size_t>(width) * channels;
    std::string raw((stride + 1) * height, '\0');
    uLongf rawSize = static_cast<uLongf>(raw.size());
    if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &rawSize, reinterpret_cast<const Bytef*>(packed.data()),
                   static_cast<uLong>(packed.size())) != Z_OK ||
        rawSize != raw.size())
        fail(path, "corrupt image data (zlib)");

    std::vector<std::uint8_t> current(stride), previous(stride, 0);
    Image image(width, height);
    for (int y = 0; y < height; ++y)
    {
        const auto* line = reinterpret_cast<const std::uint8_t*>(raw.data()) + y * (stride + 1);
        const int filter = line[0];
        for (std::size_t i = 0; i < stride; ++i)
        {
            const int a = i >= static_cast<std::size_t>(channels) ? current[i - channels] : 0;
            const int b = previous[i];
            const int c = i >= static_cast<std::size_t>(channels) ? previous[i - channels] : 0;
            int predictor = 0;
            switch (filter)
            {
            case 0: predictor = 0; break;
            case 1: predictor = a; break;
            case 2: predictor = b; break;
            case 3: predictor = (a + b) / 2; break;
            case 4: predictor = paeth(a, b, c); break;
            default: fail(path, "unknown filter " + std::to_string(filter) + " in row " + std::to_string(y));
            }
            current[i] = static_cast<std::uint8_t>(line[1 + i] + predictor);
        }
        for (int x = 0; x < width; ++x)
        {
            const std::uint8_t* s = current.data() + static_cast<std::size_t>(x) * channels;
            std::uint8_t* d = image.pixel(x, y);
            if (channels <= 2)
                d[0] = d[1] = d[2] = s[0];
            else
                d[0] = s[0], d[1] = s[1], d[2] = s[2];
            d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
        }
        std::swap(current, previous);
    }
    return image;
}

} // namespace simox::visualization
