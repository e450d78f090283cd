#include <simox/collision/allowed_collision_matrix.hpp>
#include <simox/core/atomic_file.hpp>
#include <simox/core/exception.hpp>

#include <fstream>
#include <sstream>

namespace simox::collision
{

namespace
{

constexpr const char* kHeader = "# simox allowed collisions 1";

struct ReasonWord
{
    AllowedReason reason;
    const char* word;
};

constexpr ReasonWord kReasonWords[] = {
    {AllowedReason::Checked, "checked"},
    {AllowedReason::SameBody, "same-body"},
    {AllowedReason::Adjacent, "adjacent"},
    {AllowedReason::IgnoredByFile, "ignored-by-file"},
    {AllowedReason::NeverCollide, "never"},
    {AllowedReason::AlwaysCollide, "always"},
    {AllowedReason::FixedTogether, "fixed-together"},
    {AllowedReason::User, "user"},
};

std::vector<std::string> splitTabs(const std::string& line)
{
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t tab = line.find('\t'); tab != std::string::npos; tab = line.find('\t', start))
    {
        fields.push_back(line.substr(start, tab - start));
        start = tab + 1;
    }
    fields.push_back(line.substr(start));
    return fields;
}

template <class Count> bool parseCount(const std::string& text, Count& out)
{
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return false;
    std::istringstream in(text);
    return static_cast<bool>(in >> out);
}

} // namespace

const char* reasonName(AllowedReason reason)
{
    for (const ReasonWord& entry : kReasonWords)
        if (entry.reason == reason)
            return entry.word;
    return "unknown";
}

AllowedCollisionMatrix::AllowedCollisionMatrix(std::size_t bodies)
    : size_(bodies), reasons_(bodies * bodies, static_cast<std::uint8_t>(AllowedReason::Checked))
{
    for (std::size_t i = 0; i < bodies; ++i)
        reasons_[i * bodies + i] = static_cast<std::uint8_t>(AllowedReason::SameBody);
}

void AllowedCollisionMatrix::allow(BodyIndex a, BodyIndex b, AllowedReason reason)
{
    if (a >= size_ || b >= size_)
        throw Exception("AllowedCollisionMatrix: expected body indices below " +
                        std::to_string(size_) + ", got " + std::to_string(a) + " and " +
                        std::to_string(b));
    if (reason == AllowedReason::Checked ||
        reasons_[index(a, b)] != static_cast<std::uint8_t>(AllowedReason::Checked))
        return;
    reasons_[index(a, b)] = static_cast<std::uint8_t>(reason);
    reasons_[index(b, a)] = static_cast<std::uint8_t>(reason);
}

void AllowedCollisionMatrix::check(BodyIndex a, BodyIndex b)
{
    if (a >= size_ || b >= size_ || a == b)
        throw Exception(
            "AllowedCollisionMatrix::check: expected two different body indices below " +
            std::to_string(size_) + ", got " + std::to_string(a) + " and " + std::to_string(b));
    reasons_[index(a, b)] = static_cast<std::uint8_t>(AllowedReason::Checked);
    reasons_[index(b, a)] = static_cast<std::uint8_t>(AllowedReason::Checked);
}

std::size_t AllowedCollisionMatrix::count(AllowedReason reason) const
{
    std::size_t n = 0;
    for (std::size_t a = 0; a < size_; ++a)
        for (std::size_t b = a + 1; b < size_; ++b)
            n += reasons_[a * size_ + b] == static_cast<std::uint8_t>(reason) ? 1 : 0;
    return n;
}

void saveSampledAllowedPairs(const std::string& path, const SampledAllowedPairs& pairs)
{
    std::ostringstream out;
    out << kHeader << "\n";
    out << "robot\t" << pairs.robot << "\n";
    out << "samples\t" << pairs.samples << "\tseed\t" << pairs.seed << "\n";
    for (const SampledPair& pair : pairs.pairs)
    {
        if (pair.reason != AllowedReason::NeverCollide &&
            pair.reason != AllowedReason::AlwaysCollide)
            throw Exception(
                "saveSampledAllowedPairs: expected sampled pairs (never / always), got '" +
                std::string(reasonName(pair.reason)) + "' for " + pair.first + " " + pair.second);
        if (pair.first.find_first_of("\t\n") != std::string::npos ||
            pair.second.find_first_of("\t\n") != std::string::npos)
            throw Exception(
                "saveSampledAllowedPairs: body names may not hold tabs or line breaks ('" +
                pair.first + "', '" + pair.second + "')");
        out << reasonName(pair.reason) << "\t" << pair.first << "\t" << pair.second << "\n";
    }
    writeFileAtomically(path, out.str());
}

SampledAllowedPairs loadSampledAllowedPairs(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw Exception(path, 0, "cannot open the allowed-collisions file");
    SampledAllowedPairs result;
    std::string line;
    int lineNumber = 0;
    bool sawHeader = false;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (!sawHeader)
        {
            if (line != kHeader)
                throw Exception(path, lineNumber,
                                std::string("expected the header '") + kHeader + "', got '" + line +
                                    "'");
            sawHeader = true;
            continue;
        }
        if (line.empty() || line[0] == '#')
            continue;
        const std::vector<std::string> fields = splitTabs(line);
        const std::string& word = fields[0];
        if (word == "robot" && fields.size() == 2)
            result.robot = fields[1];
        else if (word == "samples" && fields.size() == 4 && fields[2] == "seed")
        {
            if (!parseCount(fields[1], result.samples) || !parseCount(fields[3], result.seed))
                throw Exception(path, lineNumber,
                                "expected 'samples<TAB>N<TAB>seed<TAB>S' with whole numbers");
        }
        else if ((word == "never" || word == "always") && fields.size() == 3 &&
                 !fields[1].empty() && !fields[2].empty())
            result.pairs.push_back(
                {fields[1], fields[2],
                 word == "never" ? AllowedReason::NeverCollide : AllowedReason::AlwaysCollide});
        else
            throw Exception(path, lineNumber,
                            "expected 'robot<TAB>NAME', 'samples<TAB>N<TAB>seed<TAB>S' or "
                            "'never|always<TAB>BODY<TAB>BODY', got '" +
                                line + "'");
    }
    if (!sawHeader)
        throw Exception(path, 1,
                        std::string("expected the header '") + kHeader + "', got an empty file");
    return result;
}

} // namespace simox::collision
