#pragma once

#include <boost/config.hpp>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <simox/core/version.hpp>
#include <type_traits>

namespace simox::plugin
{

/// Version of the plugin contract: the layout of PluginDescriptor, the calling convention of its
/// factory, and the layout of the plugin interfaces the factories return. The registry refuses a
/// plugin whose descriptor carries a different value. Bump it whenever one of those changes.
/// 2: the interfaces derive from plugin::Parameterized (declared parameters).
/// 3: planners work on a SpaceInformation and a ProblemDefinition (goals, termination, stats).
/// 4: Planner remembers the path its re-check helper passed.
/// 5: MeshLoader's load and canRead are guarded non-virtual calls of doLoad and doCanRead.
constexpr std::uint32_t kPluginAbiVersion = 5;

/// The name of the one symbol a plugin library exports (read with boost::dll).
constexpr const char* kDescriptorSymbol = "simox_plugin_descriptor";

/// Creates an object of the plugin's interface type, returned as `Interface*` converted to void*.
/// On failure it returns nullptr and writes a NUL-terminated message of at most `errorSize`
/// bytes (including the NUL) to `error`. It never throws: exceptions must not cross the
/// library boundary, because the two sides may not share a C++ runtime's unwinding tables.
using PluginFactory = void* (*)(char* error, std::size_t errorSize) noexcept;

/// Destroys an object made by the factory of the same descriptor (inside the plugin, so the
/// plugin's own allocator and destructor run).
using PluginDestroy = void (*)(void* object) noexcept;

/// What a plugin declares about itself. Plain data with C layout: the registry reads
/// `abiVersion` first, before trusting any other field, so keep it first forever.
struct PluginDescriptor
{
    std::uint32_t abiVersion;
    /// The core version the plugin was compiled against; the registry refuses another major.
    int coreVersionMajor;
    int coreVersionMinor;
    int coreVersionPatch;
    /// The kind of interface the factory returns ("collision", "planner", ...), equal to
    /// `Interface::kPluginKind`.
    const char* kind;
    /// The name configs select the plugin by ("pqp", "fcl", "rrt"); unique within its kind.
    const char* name;
    /// One line for `simox plugins`.
    const char* description;
    PluginFactory create;
    PluginDestroy destroy;
};

namespace detail
{

inline void copyMessage(const char* message, char* error, std::size_t errorSize) noexcept
{
    if (error == nullptr || errorSize == 0)
        return;
    std::size_t length = std::strlen(message);
    if (length >= errorSize)
        length = errorSize - 1;
    std::memcpy(error, message, length);
    error[length] = '\0';
}

/// The factory every descriptor uses: constructs Impl and converts any exception to a message.
template <class Interface, class Impl>
void* createGuarded(char* error, std::size_t errorSize) noexcept
{
    try
    {
        Interface* object = new Impl();
        return static_cast<void*>(object);
    }
    catch (const std::exception& e)
    {
        copyMessage(e.what(), error, errorSize);
    }
    catch (...)
    {
        copyMessage("unknown exception (not derived from std::exception)", error, errorSize);
    }
    return nullptr;
}

constexpr bool sameText(const char* a, const char* b) noexcept
{
    while (*a != '\0' && *a == *b)
    {
        ++a;
        ++b;
    }
    return *a == *b;
}

template <class Interface> void destroyGuarded(void* object) noexcept
{
    // A throwing destructor would call std::terminate here rather than unwind into the host.
    delete static_cast<Interface*>(object);
}

} // namespace detail

/// The descriptor for `Impl`, a default-constructible implementation of `Interface`.
/// Used by SIMOX_PLUGIN for shared-library plugins and directly for built-in implementations
/// (PluginRegistry::addBuiltin).
template <class Interface, class Impl>
constexpr PluginDescriptor makeDescriptor(const char* name, const char* description) noexcept
{
    static_assert(std::is_base_of_v<Interface, Impl>,
                  "the implementation must derive from the interface");
    static_assert(std::has_virtual_destructor_v<Interface>,
                  "a plugin interface needs a virtual destructor");
    return PluginDescriptor{kPluginAbiVersion,
                            SIMOX_VERSION_MAJOR,
                            SIMOX_VERSION_MINOR,
                            SIMOX_VERSION_PATCH,
                            Interface::kPluginKind,
                            name,
                            description,
                            &detail::createGuarded<Interface, Impl>,
                            &detail::destroyGuarded<Interface>};
}

} // namespace simox::plugin

// simox_add_plugin(NAME n KIND k ...) defines these, so a SIMOX_PLUGIN that disagrees with the
// build files fails to compile instead of loading under an unexpected name.
#if defined(SIMOX_PLUGIN_EXPECTED_NAME) && defined(SIMOX_PLUGIN_EXPECTED_KIND)
#define SIMOX_PLUGIN_CHECK_BUILD_NAME(KIND_INTERFACE, NAME)                                        \
    static_assert(::simox::plugin::detail::sameText(NAME, SIMOX_PLUGIN_EXPECTED_NAME),             \
                  "SIMOX_PLUGIN name differs from simox_add_plugin(NAME ...)");                    \
    static_assert(::simox::plugin::detail::sameText(KIND_INTERFACE::kPluginKind,                   \
                                                    SIMOX_PLUGIN_EXPECTED_KIND),                   \
                  "the interface's kPluginKind differs from simox_add_plugin(KIND ...)")
#else
#define SIMOX_PLUGIN_CHECK_BUILD_NAME(KIND_INTERFACE, NAME) static_assert(true, "")
#endif

/// Declares the plugin of this shared library: exactly one per library, in one source file.
///
///     SIMOX_PLUGIN(simox::planning::Planner, MyRrt, "my-rrt", "RRT-Connect with goal bias");
///
/// It exports the C symbol `simox_plugin_descriptor`, the only symbol the library needs to
/// make visible (everything else stays hidden).
#define SIMOX_PLUGIN(KIND_INTERFACE, IMPL_CLASS, NAME, DESCRIPTION)                                \
    SIMOX_PLUGIN_CHECK_BUILD_NAME(KIND_INTERFACE, NAME);                                           \
    extern "C" BOOST_SYMBOL_EXPORT const ::simox::plugin::PluginDescriptor                         \
        simox_plugin_descriptor;                                                                   \
    const ::simox::plugin::PluginDescriptor simox_plugin_descriptor =                              \
        ::simox::plugin::makeDescriptor<KIND_INTERFACE, IMPL_CLASS>(NAME, DESCRIPTION)
