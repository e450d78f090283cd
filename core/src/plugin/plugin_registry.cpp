#include <simox/core/exception.hpp>
#include <simox/core/input_file.hpp>
#include <algorithm>
#include <array>
#include <boost/dll/shared_library.hpp>
#include <boost/system/system_error.hpp>
#include <cstdint>
#include <dlfcn.h>
#include <elf.h>
#include <fstream>
#include <mutex>
#include <simox/core/version.hpp>
#include <simox/plugin/plugin_registry.hpp>

namespace simox::plugin
{

namespace
{

std::string versionString(int major, int minor, int patch)
{
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

bool hasElfHeader(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::array<char, 4> magic{};
    in.read(magic.data(), magic.size());
    return in.gcount() == 4 && magic == std::array<char, 4>{'\x7f', 'E', 'L', 'F'};
}

template <class T> bool readAt(std::ifstream& in, std::uint64_t offset, T& value)
{
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(reinterpret_cast<char*>(&value), sizeof(T));
    return static_cast<std::size_t>(in.gcount()) == sizeof(T);
}

/// Why the dynamic loader must not map `file`, or "" when its ELF headers fit in it. dlopen maps
/// a library by its program headers without checking them against the file's size, and the
/// first touch of a page beyond the end of a truncated file is a SIGBUS, not an error code.
/// Checked: the ELF header (class and byte order of this machine, a shared object), every
/// program header and every segment's file range, and the section header table.
std::string elfProblem(const std::filesystem::path& file, std::uintmax_t size)
{
    std::ifstream in(file, std::ios::binary);
    Elf64_Ehdr header{};
    if (!readAt(in, 0, header))
        return "truncated ELF file: " + std::to_string(size) + " bytes, shorter than an ELF header";
    if (header.e_ident[EI_CLASS] != ELFCLASS64)
        return "not a 64-bit ELF library (wrong ELF class)";
    const bool littleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
    if (header.e_ident[EI_DATA] != (littleEndian ? ELFDATA2LSB : ELFDATA2MSB))
        return "an ELF file of the other byte order";
    if (header.e_type != ET_DYN)
        return "an ELF file that is not a shared library (e_type " + std::to_string(header.e_type) +
               ")";
    auto within = [size](std::uint64_t offset, std::uint64_t length)
    { return offset <= size && length <= size - offset; };
    const std::string cut = "truncated ELF file (" + std::to_string(size) + " bytes): ";
    if (header.e_phnum == 0 || header.e_phentsize != sizeof(Elf64_Phdr))
        return "an ELF file without valid program headers";
    if (!within(header.e_phoff, std::uint64_t(header.e_phnum) * sizeof(Elf64_Phdr)))
        return cut + "its program headers end beyond the end of the file";
    for (std::uint16_t i = 0; i < header.e_phnum; ++i)
    {
        Elf64_Phdr segment{};
        if (!readAt(in, header.e_phoff + std::uint64_t(i) * sizeof(Elf64_Phdr), segment))
            return cut + "program header " + std::to_string(i) + " cannot be read";
        if ((segment.p_type == PT_LOAD || segment.p_type == PT_DYNAMIC) &&
            !within(segment.p_offset, segment.p_filesz))
            return cut + "segment " + std::to_string(i) + " (bytes " +
                   std::to_string(segment.p_offset) + ".." +
                   std::to_string(segment.p_offset + segment.p_filesz) +
                   ") ends beyond the end of the file";
    }
    if (header.e_shnum != 0)
    {
        if (header.e_shentsize != sizeof(Elf64_Shdr))
            return "an ELF file with a malformed section header table";
        if (!within(header.e_shoff, std::uint64_t(header.e_shnum) * sizeof(Elf64_Shdr)))
            return cut + "its section headers end beyond the end of the file";
        for (std::uint16_t i = 0; i < header.e_shnum; ++i)
        {
            Elf64_Shdr section{};
            if (!readAt(in, header.e_shoff + std::uint64_t(i) * sizeof(Elf64_Shdr), section))
                return cut + "section header " + std::to_string(i) + " cannot be read";
            if (section.sh_type != SHT_NOBITS && !within(section.sh_offset, section.sh_size))
                return cut + "section " + std::to_string(i) + " ends beyond the end of the file";
        }
    }
    return {};
}

/// Boost.DLL resets dlerror() on failure, so ask the loader again for its own words.
std::string dlopenError(const std::filesystem::path& file)
{
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle != nullptr)
    {
        dlclose(handle);
        return "the loader failed once and then succeeded";
    }
    const char* message = dlerror();
    return message != nullptr ? message : "unknown loader error";
}

} // namespace

struct PluginRegistry::Impl
{
    struct Entry
    {
        PluginInfo info;
        const PluginDescriptor* descriptor = nullptr;
        /// Null for built-in implementations.
        std::shared_ptr<boost::dll::shared_library> library;
    };

    mutable std::mutex mutex;
    std::vector<Entry> entries;
    std::vector<std::filesystem::path> filesSeen;

    const Entry* findLoaded(const std::string& kind, const std::string& name) const
    {
        for (const Entry& entry : entries)
            if (entry.info.loaded() && entry.info.kind == kind && entry.info.name == name)
                return &entry;
        return nullptr;
    }

    /// "; FILE was refused: REASON" for each refusal that may explain a missing kind/name: files
    /// that declared it, and files refused before their descriptor could be read whose file name
    /// contains the name (simox_add_plugin names them libsimox-KIND-NAME.so). Caller holds the
    /// mutex.
    std::string refusals(const std::string& kind, const std::string& name) const
    {
        std::string text;
        for (const Entry& entry : entries)
        {
            if (entry.info.loaded())
                continue;
            if (entry.info.kind == kind && entry.info.name == name)
                text += "; " + entry.info.file + " was refused: " + entry.info.reason;
            else if (entry.info.name.empty() && !name.empty() &&
                     std::filesystem::path(entry.info.file).filename().string().find(name) !=
                         std::string::npos)
                text += "; " + entry.info.file +
                        " (by its file name, maybe that plugin) was refused: " + entry.info.reason;
        }
        return text;
    }

    /// Records `entry`, or refuses it when its name is taken. Caller holds the mutex.
    PluginInfo add(Entry entry)
    {
        if (entry.info.loaded())
        {
            if (const Entry* first = findLoaded(entry.info.kind, entry.info.name))
            {
                entry.info.status = PluginStatus::Refused;
                entry.info.reason =
                    "duplicate name: a " + entry.info.kind + " plugin named '" + entry.info.name +
                    "' was already registered from " +
                    (first->info.builtIn() ? "the built-in implementations" : first->info.file) +
                    "; the first one found is used";
                entry.library.reset();
                entry.descriptor = nullptr;
            }
        }
        entries.push_back(std::move(entry));
        return entries.back().info;
    }
};

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

void PluginRegistry::addBuiltin(const PluginDescriptor& descriptor)
{
    if (descriptor.abiVersion != kPluginAbiVersion || descriptor.kind == nullptr ||
        descriptor.name == nullptr || descriptor.create == nullptr || descriptor.destroy == nullptr)
        throw simox::Exception(
            "PluginRegistry::addBuiltin: expected a complete descriptor of ABI version " +
            std::to_string(kPluginAbiVersion) + ", got ABI version " +
            std::to_string(descriptor.abiVersion));
    Impl::Entry entry;
    entry.info.name = descriptor.name;
    entry.info.kind = descriptor.kind;
    entry.info.description = descriptor.description != nullptr ? descriptor.description : "";
    entry.info.coreVersion = versionString(descriptor.coreVersionMajor, descriptor.coreVersionMinor,
                                           descriptor.coreVersionPatch);
    entry.descriptor = &descriptor;
    std::lock_guard lock(impl_->mutex);
    impl_->add(std::move(entry));
}

PluginInfo PluginRegistry::loadLibrary(const std::filesystem::path& file)
{
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
    if (error)
        canonical = std::filesystem::absolute(file);

    std::lock_guard lock(impl_->mutex);
    for (const Impl::Entry& entry : impl_->entries)
        if (entry.info.file == canonical.string())
            return entry.info;

    Impl::Entry entry;
    entry.info.file = canonical.string();
    auto refuse = [&](std::string reason)
    {
        entry.info.status = PluginStatus::Refused;
        entry.info.reason = std::move(reason);
        entry.library.reset();
        entry.descriptor = nullptr;
        return impl_->add(std::move(entry));
    };

    if (std::string why = whyNotARegularFile(canonical); !why.empty())
        return refuse(std::move(why));
    if (!hasElfHeader(canonical))
        return refuse("not a loadable library: the file is not a shared library (no ELF header)");
    // Checked before dlopen, which would map a cut-short file and die of SIGBUS reading it.
    const std::uintmax_t size = std::filesystem::file_size(canonical, error);
    if (error)
        return refuse("not a loadable library: its size cannot be read (" + error.message() + ")");
    if (std::string problem = elfProblem(canonical, size); !problem.empty())
        return refuse("not a loadable library: " + problem);
    try
    {
        entry.library = std::make_shared<boost::dll::shared_library>(
            canonical.string(),
            boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    }
    catch (const boost::system::system_error&)
    {
        return refuse("not a loadable library: " + dlopenError(canonical));
    }
    if (!entry.library->has(kDescriptorSymbol))
        return refuse(std::string("missing descriptor: the library exports no symbol '") +
                      kDescriptorSymbol +
                      "' (not a Simox plugin, or SIMOX_PLUGIN(...) was not used)");

    const auto& descriptor = entry.library->get<const PluginDescriptor>(kDescriptorSymbol);
    // Only abiVersion may be read before it is checked: the rest of the layout depends on it.
    if (descriptor.abiVersion != kPluginAbiVersion)
        return refuse("ABI mismatch: the plugin has plugin ABI version " +
                      std::to_string(descriptor.abiVersion) + ", this Simox expects " +
                      std::to_string(kPluginAbiVersion) +
                      "; rebuild the plugin against this Simox");
    entry.info.coreVersion = versionString(descriptor.coreVersionMajor, descriptor.coreVersionMinor,
                                           descriptor.coreVersionPatch);
    if (descriptor.coreVersionMajor != SIMOX_VERSION_MAJOR)
        return refuse("ABI mismatch: the plugin was built against Simox core " +
                      entry.info.coreVersion + ", this is " + SIMOX_VERSION_STRING +
                      "; major versions must match");
    if (descriptor.kind == nullptr || descriptor.name == nullptr || descriptor.create == nullptr ||
        descriptor.destroy == nullptr || descriptor.name[0] == '\0' || descriptor.kind[0] == '\0')
        return refuse("incomplete descriptor: kind, name, create and destroy must all be set");
    entry.info.name = descriptor.name;
    entry.info.kind = descriptor.kind;
    entry.info.description = descriptor.description != nullptr ? descriptor.description : "";
    entry.descriptor = &descriptor;
    return impl_->add(std::move(entry));
}

void PluginRegistry::loadDirectory(const std::filesystem::path& directory)
{
    std::error_code error;
    if (!std::filesystem::is_directory(directory, error))
        return;
    std::vector<std::filesystem::path> files;
    const std::string suffix = boost::dll::shared_library::suffix().string();
    for (const auto& item : std::filesystem::directory_iterator(directory, error))
        if (item.path().extension() == suffix)
            files.push_back(item.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
        loadLibrary(file);
}

std::vector<PluginInfo> PluginRegistry::plugins() const
{
    std::lock_guard lock(impl_->mutex);
    std::vector<PluginInfo> infos;
    for (const Impl::Entry& entry : impl_->entries)
        infos.push_back(entry.info);
    return infos;
}

std::vector<std::string> PluginRegistry::names(const std::string& kind) const
{
    std::lock_guard lock(impl_->mutex);
    std::vector<std::string> result;
    for (const Impl::Entry& entry : impl_->entries)
        if (entry.info.loaded() && entry.info.kind == kind)
            result.push_back(entry.info.name);
    return result;
}

bool PluginRegistry::contains(const std::string& kind, const std::string& name) const
{
    std::lock_guard lock(impl_->mutex);
    return impl_->findLoaded(kind, name) != nullptr;
}

std::string PluginRegistry::refusalsFor(const std::string& kind, const std::string& name) const
{
    std::lock_guard lock(impl_->mutex);
    return impl_->refusals(kind, name);
}

PluginRegistry::Instance PluginRegistry::createInstance(const std::string& kind,
                                                        const std::string& name)
{
    std::unique_lock lock(impl_->mutex);
    const Impl::Entry* found = impl_->findLoaded(kind, name);
    if (found == nullptr)
    {
        std::string message =
            "no " + kind + " plugin named '" + name + "'" + impl_->refusals(kind, name);
        std::string available;
        for (const Impl::Entry& entry : impl_->entries)
            if (entry.info.loaded() && entry.info.kind == kind)
                available += (available.empty() ? "" : ", ") + entry.info.name;
        message += "; available: " + (available.empty() ? std::string("(none)") : available);
        throw simox::Exception(message);
    }
    const PluginDescriptor* descriptor = found->descriptor;
    std::shared_ptr<boost::dll::shared_library> library = found->library;
    const std::string where = found->info.builtIn() ? "built-in" : found->info.file;
    // The factory may take long (a backend connecting to hardware): do not block the registry.
    lock.unlock();

    std::array<char, 1024> error{};
    void* object = descriptor->create(error.data(), error.size());
    if (object == nullptr)
    {
        const std::string reason = std::string("factory failed: ") +
                                   (error[0] != '\0' ? error.data() : "it returned no object");
        lock.lock();
        for (Impl::Entry& entry : impl_->entries)
            if (entry.descriptor == descriptor && entry.info.loaded())
            {
                entry.info.status = PluginStatus::Refused;
                entry.info.reason = reason;
            }
        throw simox::Exception(where + ": " + kind + " plugin '" + name +
                                                  "' refused: " + reason);
    }
    PluginDestroy destroy = descriptor->destroy;
    // The library is captured by the deleter: it stays loaded while the object lives.
    return Instance{object, [destroy, library](void* instance) { destroy(instance); }};
}

} // namespace simox::plugin
