#include <simox/core/diagnostics.hpp>

#include <iostream>

namespace simox
{

std::string Warning::toString() const
{
    std::string out;
    if (!file.empty())
        out = file + ":" + std::to_string(line) + ": ";
    return out + "warning: " + message;
}

WarningSink stderrWarningSink()
{
    return [](const Warning& w) { std::cerr << w.toString() << '\n'; };
}

WarningSink collectingWarningSink(std::vector<Warning>& out)
{
    return [&out](const Warning& w) { out.push_back(w); };
}

} // namespace simox
