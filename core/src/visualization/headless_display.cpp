#include <simox/visualization/headless_display.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace simox::visualization
{

namespace
{

// One server per process: $DISPLAY is process-wide, so handles share it (see the header).
std::mutex& displayMutex()
{
    static std::mutex mutex;
    return mutex;
}

std::weak_ptr<HeadlessDisplay>& sharedDisplay()
{
    static std::weak_ptr<HeadlessDisplay> display;
    return display;
}

// The full path of `program` found on $PATH, or "" when it is not there.
std::string findOnPath(const std::string& program)
{
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
    std::size_t begin = 0;
    while (begin <= dirs.size())
    {
        const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
        const std::string candidate = (end > begin ? dirs.substr(begin, end - begin) : ".") + "/" + program;
        if (::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        begin = end + 1;
    }
    return "";
}

[[noreturn]] void fail(const std::string& why)
{
    throw simox::Exception("no X display for rendering: " + why);
}

} // namespace

bool HeadlessDisplay::isReachable(const std::string& display)
{
    if (display.empty())
        return false;
    if (display[0] != ':')
        return true; // host:N over TCP: let the GL layer find out
    const int number = std::atoi(display.c_str() + 1);
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0)
        return false;
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof(address.sun_path), "/tmp/.X11-unix/X%d", number);
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
    ::close(fd);
    return ok;
}

std::shared_ptr<HeadlessDisplay> HeadlessDisplay::acquire(double timeoutSeconds)
{
    std::lock_guard<std::mutex> lock(displayMutex());
    if (std::shared_ptr<HeadlessDisplay> existing = sharedDisplay().lock())
        return existing;

    std::shared_ptr<HeadlessDisplay> display(new HeadlessDisplay());
    if (const char* current = std::getenv("DISPLAY"))
    {
        display->previousDisplay_ = current;
        display->hadPreviousDisplay_ = true;
        if (isReachable(current))
        {
            display->name_ = current;
            sharedDisplay() = display;
            return display;
        }
    }

    const std::string xvfb = findOnPath("Xvfb");
    if (xvfb.empty())
        fail(std::string(display->hadPreviousDisplay_ ? "$DISPLAY (" + display->previousDisplay_ + ") does not answer"
                                                      : "$DISPLAY is not set") +
             " and Xvfb is not installed (install the Debian package xvfb)");

    // Xvfb writes the display number it picked to the descriptor given by -displayfd. It runs
    // under a small shell that also reads a "lifeline" pipe on its stdin: when this process ends
    // in any way (even SIGKILL) the pipe closes and the shell stops Xvfb, so no server is left
    // behind by a crashed test.
    int numberPipe[2], lifeline[2];
    if (::pipe(numberPipe) != 0 || ::pipe2(lifeline, O_CLOEXEC) != 0)
        fail(std::string("pipe: ") + std::strerror(errno));
    ::fcntl(numberPipe[0], F_SETFD, FD_CLOEXEC);
    const std::string fdText = std::to_string(numberPipe[1]);
    const std::string script = "\"$0\" -displayfd \"$1\" -screen 0 1920x1080x24 -nolisten tcp -noreset "
                               "</dev/null >/dev/null 2>&1 & x=$!; eval \"exec $1>&-\"; read _; kill $x; "
                               // An Xvfb that ignores SIGTERM (seen while it was still starting
                               // on a loaded machine) gets SIGKILL after 2 s, so nothing waits forever.
                               "(sleep 2; kill -9 $x) 2>/dev/null & k=$!; wait $x; kill $k 2>/dev/null";
    const char* argv[] = {"/bin/sh", "-c", script.c_str(), xvfb.c_str(), fdText.c_str(), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, lifeline[0], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, "/bin/sh", &actions, nullptr, const_cast<char* const*>(argv), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(numberPipe[1]);
    ::close(lifeline[0]);
    if (spawned != 0)
    {
        ::close(numberPipe[0]);
        ::close(lifeline[1]);
        fail(std::string("could not start Xvfb through /bin/sh: ") + std::strerror(spawned));
    }
    const int pipeFds[1] = {numberPipe[0]};

    std::string number;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    while (number.empty() || number.back() != '\n')
    {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        pollfd waitFor{pipeFds[0], POLLIN, 0};
        if (left.count() <= 0 || ::poll(&waitFor, 1, static_cast<int>(left.count())) <= 0)
            break;
        char buffer[16];
        const ssize_t n = ::read(pipeFds[0], buffer, sizeof(buffer));
        if (n <= 0)
            break;
        number.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(pipeFds[0]);
    if (number.empty() || number.back() != '\n')
    {
        ::close(lifeline[1]); // the shell stops Xvfb
        ::waitpid(pid, nullptr, 0);
        fail("Xvfb did not report a display within " + std::to_string(timeoutSeconds) + " s");
    }
    number.pop_back();
    display->name_ = ":" + number;
    display->serverPid_ = pid;
    display->lifeline_ = lifeline[1];
    ::setenv("DISPLAY", display->name_.c_str(), 1);
    sharedDisplay() = display;
    return display;
}

HeadlessDisplay::~HeadlessDisplay()
{
    if (serverPid_ <= 0)
        return;
    ::close(lifeline_); // the shell reads end-of-file and stops Xvfb
    ::waitpid(serverPid_, nullptr, 0);
    if (hadPreviousDisplay_)
        ::setenv("DISPLAY", previousDisplay_.c_str(), 1);
    else
        ::unsetenv("DISPLAY");
}

} // namespace simox::visualization
