#pragma once
// What the fuzz harnesses share. Each harness defines LLVMFuzzerTestOneInput, the entry point
// libFuzzer calls (build/fuzz, clang) and the replay driver calls for every corpus and
// regression file (every other build, gcc). docs/fuzzing.md describes both.
//
// A harness fails (abort, which libFuzzer and CTest both report) when the code under test
//  - crashes or trips a sanitizer (the build's business, not the harness's);
//  - lets anything but simox::Exception escape (the tool promises that every refusal of bad
//    input is one, with a message that names the input);
//  - throws a simox::Exception with an empty message, or one that begins neither with the name
//    of the input the harness gave it nor with a file that input names.

#include <simox/core/diagnostics.hpp>
#include <simox/core/exception.hpp>
#include <simox/geometry/mesh_loader.hpp>
#include <simox/geometry/mesh_operations.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace simox::fuzz
{

[[noreturn]] inline void violated(const char* harness, const std::string& what)
{
    std::fprintf(stderr, "%s: invariant violated: %s\n", harness, what.c_str());
    std::fflush(stderr);
    std::abort();
}

inline std::string asString(const std::uint8_t* data, std::size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// A sink that drops warnings (the harness checks errors; printing warnings slows the fuzzer).
inline WarningSink quietWarnings()
{
    return [](const Warning&) {};
}

/// The message of a refusal must name where the problem is: the input (`source`, a file name or
/// "<string>"), or a file the input names (an included robot, an object file, a mesh), which
/// exists: "FILE:..." or "FILE: ...".
inline void checkRefusal(const char* harness, const simox::Exception& error, const std::string& source)
{
    const std::string what = error.what();
    if (what.empty())
        violated(harness, "a simox::Exception with an empty message");
    if (what.rfind(source, 0) == 0)
        return;
    const std::string file = what.substr(0, what.find(':'));
    std::error_code ignored;
    if (file.empty() || !std::filesystem::exists(file, ignored))
        violated(harness, "the message names neither the input '" + source + "' nor a file it names: " + what);
}

/// Runs `body`; a simox::Exception is a refusal (checked with checkRefusal against `source`),
/// anything else that escapes is a violation.
template <typename Body>
void runGuarded(const char* harness, const std::string& source, Body&& body)
{
    try
    {
        body();
    }
    catch (const simox::Exception& error)
    {
        checkRefusal(harness, error, source);
    }
    catch (const std::exception& error)
    {
        violated(harness, std::string("an exception other than simox::Exception escaped: ") + error.what());
    }
    catch (...)
    {
        violated(harness, "a non-std exception escaped");
    }
}

/// The body of a mesh-loader harness: `canRead` and `load` of `file`, guarded; a mesh the loader
/// returns must pass TriMesh validation.
inline void checkMeshLoader(const char* harness, const simox::geometry::MeshLoader& loader,
                            const std::filesystem::path& file)
{
    runGuarded(harness, file.string(), [&] {
        const simox::geometry::MeshFileHeader header = simox::geometry::MeshFileHeader::read(file);
        loader.canRead(header);
        const simox::geometry::MeshLoadResult result = loader.load(file);
        try
        {
            simox::geometry::validate(result.mesh, file.string());
        }
        catch (const simox::Exception& error)
        {
            violated(harness, std::string("the loaded mesh fails validation: ") + error.what());
        }
    });
}

/// A private folder for harnesses whose code under test reads files (the mesh loaders take a
/// path): created once per process, removed at exit.
class ScratchDir
{
  public:
    static const std::filesystem::path& get()
    {
        static ScratchDir dir;
        return dir.path_;
    }

    /// Writes `bytes` to `name` in the folder and returns its path.
    static std::filesystem::path write(const std::string& name, const std::string& bytes)
    {
        const std::filesystem::path file = get() / name;
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out)
            violated("fuzz", "cannot write the scratch file " + file.string());
        return file;
    }

  private:
    ScratchDir()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "simox_fuzz_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
            violated("fuzz", "cannot create a scratch folder below " + pattern);
        path_ = pattern;
    }
    ~ScratchDir()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }

    std::filesystem::path path_;
};

} // namespace simox::fuzz
