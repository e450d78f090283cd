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

} // namespace simox::plugin
