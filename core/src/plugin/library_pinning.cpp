#include <simox/plugin/library_pinning.hpp>

#include <dlfcn.h>

namespace simox::plugin
{

bool keepLibraryLoaded(const void* addressInLibrary)
{
    Dl_info info{};
    if (dladdr(addressInLibrary, &info) == 0 || info.dli_fname == nullptr)
        return false;
    // RTLD_NOLOAD: only an already loaded library is touched; the extra reference is never
    // released on purpose, and RTLD_NODELETE keeps the mapping even if it were.
    return dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE) != nullptr;
}

std::shared_ptr<const void> holdLibrary(const void* addressInLibrary)
{
    Dl_info info{};
    if (dladdr(addressInLibrary, &info) == 0 || info.dli_fname == nullptr)
        return nullptr;
    // The core is never unloaded before the end: nothing to hold. (A library the program was
    // linked with gets a reference it does not need, which is harmless.)
    Dl_info self{};
    if (dladdr(reinterpret_cast<const void*>(&holdLibrary), &self) != 0 &&
        self.dli_fbase == info.dli_fbase)
        return nullptr;
    void* handle = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
    if (handle == nullptr)
        return nullptr;
    return std::shared_ptr<const void>(handle, [](const void* h) { dlclose(const_cast<void*>(h)); });
}

} // namespace simox::plugin
