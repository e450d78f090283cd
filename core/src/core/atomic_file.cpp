#include <simox/core/atomic_file.hpp>

#include <simox/core/exception.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <unistd.h>

namespace simox
{

void writeFileAtomically(const std::string& path, const std::string& content)
{
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw simox::Exception("cannot write '" + path + "': folder '" + folder.string() +
                                                  "' does not exist");
    std::random_device rd;
    const fs::path temp = folder / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0)
        throw simox::Exception("cannot write '" + path + "': " + std::strerror(errno));
    auto failWith = [&](const std::string& what) {
        const std::string reason = std::strerror(errno);
        ::close(fd);
        ::unlink(temp.c_str());
        throw simox::Exception("cannot write '" + path + "': " + what + ": " + reason);
    };
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0)
    {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0)
        {
            if (errno == EINTR)
                continue;
            failWith("write failed");
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0)
        failWith("fsync failed");
    if (::close(fd) != 0)
    {
        ::unlink(temp.c_str());
        throw simox::Exception("cannot write '" + path + "': close failed");
    }
    if (::rename(temp.c_str(), target.c_str()) != 0)
    {
        const std::string reason = std::strerror(errno);
        ::unlink(temp.c_str());
        throw simox::Exception("cannot write '" + path + "': rename failed: " + reason);
    }
}

} // namespace simox
