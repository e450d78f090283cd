#pragma once

#include <memory>
#include <simox/core/export.hpp>
#include <typeinfo>

namespace simox::plugin
{

/// Keeps the shared library that contains `addressInLibrary` mapped until the process ends,
/// whatever dlclose calls follow (RTLD_NODELETE).
///
/// For plugins whose dependencies cannot be unloaded safely: GL drivers and scene-graph
/// libraries (OpenSceneGraph, Coin3D) register exit handlers and keep static state that would
/// run after an unload and crash the process at exit. A plugin calls this once, from its own
/// code, when it first needs such a dependency. Returns false when the library is unknown.
SIMOX_CORE_EXPORT bool keepLibraryLoaded(const void* addressInLibrary);

/// A reference to the shared library that contains `addressInLibrary`, released (dlclose) when
/// the last copy goes; null when the address is in the program itself or in a library that was
/// not loaded with dlopen at run time (libsimox-core, libstdc++), which stay loaded anyway.
SIMOX_CORE_EXPORT std::shared_ptr<const void> holdLibrary(const void* addressInLibrary);

/// `object`, made by plugin code, with its library kept loaded while any copy lives: its
/// destructor (and its vtable) are in the library of its dynamic type, which may be another
/// plugin's than the one of the object that returned it. For what plugin objects hand out
/// that outlives them (a measure's object preparation in a cache).
template <class T> std::shared_ptr<T> keepLibraryWhileAlive(std::shared_ptr<T> object)
{
    if (!object)
        return object;
    const T& dynamic = *object; // typeid of a plain reference: no call evaluated inside typeid
    std::shared_ptr<const void> library = holdLibrary(&typeid(dynamic));
    if (!library)
        return object;
    struct Holder
    {
        std::shared_ptr<const void> library; // released after the object (reverse order)
        std::shared_ptr<T> object;
    };
    T* raw = object.get();
    auto holder = std::make_shared<Holder>(Holder{std::move(library), std::move(object)});
    return std::shared_ptr<T>(holder, raw);
}

} // namespace simox::plugin
