// The replay driver: feeds files to a harness's LLVMFuzzerTestOneInput, one call per file, in
// any build (gcc included), so that `make test` replays the fuzz corpus and every regression
// input without libFuzzer. A harness that finds a violation aborts, which fails the test.
//
//   fuzz_replay_NAME [--seconds S] [--max-bytes N] [--ext .a,.b] [--contains TEXT] [--list]
//                    [--regressions DIR]... [SEED_PATH]...
//
// Regression folders are replayed in full, whatever the time. Seed paths (files or folders,
// walked recursively, symbolic links followed) are filtered: a file is a seed when its
// extension is one of --ext (case-insensitive; any when not given), its first 4 KiB contain
// one of the --contains texts (the option may repeat; any file when none is given) and it has
// at most --max-bytes bytes. Seeds are replayed in sorted
// order until --seconds have passed (0 = no limit); the driver then says how many it reached.
// --list prints the seeds chosen instead of running them (scripts/fuzz.sh links them into the
// libFuzzer seed corpus, so both runs choose seeds by the same rule). Missing seed paths (no
// ../shared) are reported and skipped.

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{

namespace fs = std::filesystem;

struct Options
{
    double seconds = 0;
    std::uintmax_t maxBytes = 1u << 20;
    std::vector<std::string> extensions;
    std::vector<std::string> contains;
    bool list = false;
    std::vector<fs::path> regressions;
    std::vector<fs::path> seeds;
};

[[noreturn]] void usage(const std::string& problem)
{
    std::fprintf(stderr, "fuzz replay: %s\n", problem.c_str());
    std::exit(2);
}

std::string lower(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::vector<std::string> splitCommas(const std::string& text)
{
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= text.size())
    {
        const std::size_t end = std::min(text.find(',', start), text.size());
        if (end > start)
            out.push_back(lower(text.substr(start, end - start)));
        start = end + 1;
    }
    return out;
}

Options parse(int argc, char** argv)
{
    Options options;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                usage(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--seconds")
            options.seconds = std::stod(value());
        else if (arg == "--max-bytes")
            options.maxBytes = std::stoull(value());
        else if (arg == "--ext")
            options.extensions = splitCommas(value());
        else if (arg == "--contains")
            options.contains.push_back(value());
        else if (arg == "--list")
            options.list = true;
        else if (arg == "--regressions")
            options.regressions.emplace_back(value());
        else if (!arg.empty() && arg[0] == '-')
            usage("unknown option " + arg);
        else
            options.seeds.emplace_back(arg);
    }
    return options;
}

std::string readFile(const fs::path& path, std::size_t limit = SIZE_MAX)
{
    std::ifstream in(path, std::ios::binary);
    std::string out;
    if (limit == SIZE_MAX)
        out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    else
    {
        out.resize(limit);
        in.read(out.data(), static_cast<std::streamsize>(limit));
        out.resize(static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad())
        usage("cannot read " + path.string());
    return out;
}

/// Regular files below `root` (or `root` itself), sorted; symbolic links followed.
std::vector<fs::path> filesBelow(const fs::path& root)
{
    std::vector<fs::path> out;
    if (fs::is_regular_file(root))
        out.push_back(root);
    else if (fs::is_directory(root))
        for (const auto& entry : fs::recursive_directory_iterator(root, fs::directory_options::follow_directory_symlink))
            if (entry.is_regular_file())
                out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

bool isSeed(const Options& options, const fs::path& file)
{
    if (fs::file_size(file) > options.maxBytes)
        return false;
    if (!options.extensions.empty() &&
        std::find(options.extensions.begin(), options.extensions.end(), lower(file.extension().string())) ==
            options.extensions.end())
        return false;
    if (options.contains.empty())
        return true;
    const std::string head = readFile(file, 4096);
    return std::any_of(options.contains.begin(), options.contains.end(),
                       [&](const std::string& text) { return head.find(text) != std::string::npos; });
}

void replay(const fs::path& file)
{
    const std::string bytes = readFile(file);
    // A copy the size of the input, so that a read past its end is one past an allocation
    // (what AddressSanitizer sees), as under libFuzzer.
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
}

} // namespace

int main(int argc, char** argv)
{
    const Options options = parse(argc, argv);

    std::vector<fs::path> seeds;
    for (const fs::path& root : options.seeds)
    {
        if (!fs::exists(root))
        {
            std::printf("fuzz replay: seed path %s is missing, skipped\n", root.string().c_str());
            continue;
        }
        for (const fs::path& file : filesBelow(root))
            if (isSeed(options, file))
                seeds.push_back(file);
    }
    if (options.list)
    {
        for (const fs::path& file : seeds)
            std::printf("%s\n", file.string().c_str());
        return 0;
    }

    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    std::size_t regressions = 0;
    for (const fs::path& root : options.regressions)
    {
        if (!fs::is_directory(root))
            usage("regression folder " + root.string() + " is missing");
        for (const fs::path& file : filesBelow(root))
        {
            if (file.filename() == "README.md" || file.filename().string().front() == '.')
                continue;
            std::printf("regression %s\n", file.string().c_str());
            std::fflush(stdout);
            replay(file);
            ++regressions;
        }
    }

    std::size_t replayed = 0;
    for (const fs::path& file : seeds)
    {
        if (options.seconds > 0 && elapsed() >= options.seconds)
            break;
        std::printf("seed %s\n", file.string().c_str());
        std::fflush(stdout);
        replay(file);
        ++replayed;
    }
    std::printf("fuzz replay: %zu regression inputs, %zu of %zu seed files in %.2f s%s\n", regressions, replayed,
                seeds.size(), elapsed(), replayed < seeds.size() ? " (time budget reached)" : "");
    return 0;
}
