#pragma once
// Checks at the entry of the kinematics functions, in the manner of pinocchio's
// PINOCCHIO_CHECK_ARGUMENT_SIZE: a wrong size is refused with "expected N, got M".

#include <simox/core/exception.hpp>

#include <cstddef>
#include <string>

namespace simox::model::detail
{

[[noreturn]] inline void throwWrongSize(const char* function, const char* argument,
                                        long long expected, long long got)
{
    throw Exception(std::string(function) + ": " + argument + " has the wrong size: expected " +
                    std::to_string(expected) + ", got " + std::to_string(got));
}

/// Throws simox::Exception naming the function and the argument when got != expected.
template <class Got, class Expected>
inline void checkArgumentSize(const char* function, const char* argument, Got got,
                              Expected expected)
{
    if (static_cast<long long>(got) != static_cast<long long>(expected))
        throwWrongSize(function, argument, static_cast<long long>(expected),
                       static_cast<long long>(got));
}

} // namespace simox::model::detail
