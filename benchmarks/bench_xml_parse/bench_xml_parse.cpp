// XML parse time: simox::xml::Document::parse on a synthetic robot-style document (2000 nodes,
// about 680 KB) and on shared files (ArmarIII.xml, a 1.1 MB grasp set), median and minimum of
// N parses of the text in memory. Targets (docs/benchmarks.md): robot files well under 5 ms.
// Usage: bench_xml_parse [--runs N] [--json] [FILE ...]

#include "bench_timing.hpp"

#include <simox/core/exception.hpp>
#include <simox/xml/xml_document.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{

struct Row
{
    std::string name;
    std::size_t bytes = 0;
    std::size_t elements = 0;
    double medianMs = 0.0;
    double minMs = 0.0;
};

std::size_t countElements(const simox::xml::Element& e)
{
    std::size_t n = 1;
    for (const auto& child : e.children())
        n += countElements(*child);
    return n;
}

Row measure(const std::string& name, const std::string& text, int runs)
{
    Row row{name, text.size()};
    std::vector<double> times;
    for (int r = 0; r < runs; ++r)
    {
        const auto start = simox::bench::Clock::now();
        const simox::xml::Document doc = simox::xml::Document::parse(text, name);
        times.push_back(simox::bench::nsSince(start) / 1e6);
        row.elements = countElements(doc.root());
    }
    row.medianMs = simox::bench::median(times);
    row.minMs = *std::min_element(times.begin(), times.end());
    return row;
}

/// The document tests/unit_xml once timed: 2000 robot nodes with comments, transforms, files.
std::string syntheticRobot()
{
    std::string text = "<?xml version='1.0'?>\n<Robot Type='Big' RootNode='n0'>\n";
    for (int i = 0; i < 2000; ++i)
    {
        const std::string n = std::to_string(i);
        text += "  <!-- node " + n + " -->\n  <RobotNode name='n" + n +
                "'>\n    <Transform>\n      <Translation x='1.5' y='-2' z='3e2' "
                "units='mm'/>\n      <rollpitchyaw roll='0' pitch='0' yaw='90' "
                "units='degree'/>\n    </Transform>\n    <Visualization>\n      "
                "<File type='Inventor'>fullmodel/part" +
                n + ".iv</File>\n    </Visualization>\n    <Child name='n" + std::to_string(i + 1) +
                "'/>\n  </RobotNode>\n";
    }
    return text + "</Robot>\n";
}

} // namespace

int main(int argc, char** argv)
{
    int runs = 21;
    bool json = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else
            files.emplace_back(argv[i]);
    }
    if (files.empty())
        for (const char* relative : {"/data/simox/robots/ArmarIII/ArmarIII.xml",
                                     "/data/simox/objects/ArmarIII/WaterBottle_RightHand_1000.xml"})
            if (std::filesystem::exists(std::string(SIMOX_SHARED_DIR) + relative))
                files.push_back(std::string(SIMOX_SHARED_DIR) + relative);

    std::vector<Row> rows;
    try
    {
        rows.push_back(measure("synthetic robot (2000 nodes)", syntheticRobot(), runs));
        for (const std::string& file : files)
        {
            std::ifstream in(file, std::ios::binary);
            if (!in)
                throw simox::Exception(file + ": cannot open the file");
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            rows.push_back(measure(std::filesystem::path(file).filename().string(), text, runs));
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "bench_xml_parse: %s\n", e.what());
        return 2;
    }
    if (json)
    {
        std::printf("[\n");
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const Row& r = rows[i];
            std::printf("  {\"input\": \"%s\", \"bytes\": %zu, \"elements\": %zu, \"runs\": %d, \"parse_ms_median\": %.3f, "
                        "\"parse_ms_min\": %.3f}%s\n",
                        r.name.c_str(), r.bytes, r.elements, runs, r.medianMs, r.minMs, i + 1 < rows.size() ? "," : "");
        }
        std::printf("]\n");
    }
    std::printf("%-36s %10s %9s %10s %10s %9s\n", "input", "bytes", "elements", "median ms", "min ms", "MB/s");
    for (const Row& r : rows)
        std::printf("%-36s %10zu %9zu %10.3f %10.3f %9.1f\n", r.name.c_str(), r.bytes, r.elements, r.medianMs, r.minMs,
                    r.medianMs > 0 ? double(r.bytes) / 1e6 / (r.medianMs / 1e3) : 0.0);
    return 0;
}
