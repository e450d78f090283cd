#include <simox/visualization/headless_display.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using simox::visualization::HeadlessDisplay;

namespace
{

bool haveXvfb() { return std::system("command -v Xvfb >/dev/null 2>&1") == 0; }

bool becomesUnreachable(const std::string& display, std::chrono::seconds within)
{
    const auto deadline = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < deadline)
    {
        if (!HeadlessDisplay::isReachable(display))
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

/// Runs the test body with $DISPLAY pointing nowhere, and restores it.
struct NoDisplay
{
    std::string saved;
    bool had = false;
    NoDisplay()
    {
        if (const char* d = std::getenv("DISPLAY"))
        {
            saved = d;
            had = true;
        }
        ::unsetenv("DISPLAY");
    }
    ~NoDisplay()
    {
        if (had)
            ::setenv("DISPLAY", saved.c_str(), 1);
        else
            ::unsetenv("DISPLAY");
    }
};

} // namespace

TEST(HeadlessDisplay, UnusedDisplayNumbersAreNotReachable)
{
    EXPECT_FALSE(HeadlessDisplay::isReachable(""));
    EXPECT_FALSE(HeadlessDisplay::isReachable(":4711"));
}

TEST(HeadlessDisplay, StartsXvfbSharesItAndStopsItWithTheLastHandle)
{
    if (!haveXvfb())
    {
        GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    }
    NoDisplay noDisplay;
    std::string name;
    {
        const auto first = HeadlessDisplay::acquire();
        ASSERT_TRUE(first->ownsServer());
        name = first->name();
        ASSERT_EQ(name[0], ':');
        EXPECT_TRUE(HeadlessDisplay::isReachable(name));
        ASSERT_NE(std::getenv("DISPLAY"), nullptr);
        EXPECT_EQ(std::string(std::getenv("DISPLAY")), name);
        const auto second = HeadlessDisplay::acquire();
        EXPECT_EQ(second.get(), first.get()) << "one server per process";
    }
    EXPECT_EQ(std::getenv("DISPLAY"), nullptr) << "the previous (unset) DISPLAY is restored";
    EXPECT_TRUE(becomesUnreachable(name, std::chrono::seconds(5)));
}

TEST(HeadlessDisplay, XvfbDiesWithAKilledProcess)
{
    if (!haveXvfb())
    {
        GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    }
    int report[2];
    ASSERT_EQ(::pipe(report), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        ::close(report[0]);
        ::unsetenv("DISPLAY");
        try
        {
            const auto display = HeadlessDisplay::acquire();
            const std::string line = display->name() + "\n";
            if (::write(report[1], line.data(), line.size()) < 0)
                ::_exit(2);
        }
        catch (...)
        {
            ::_exit(3);
        }
        ::raise(SIGKILL); // no destructor runs
        ::_exit(4);
    }
    ::close(report[1]);
    std::string name;
    char c;
    while (::read(report[0], &c, 1) == 1 && c != '\n')
        name += c;
    ::close(report[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exit status " << WEXITSTATUS(status);
    ASSERT_FALSE(name.empty());
    EXPECT_TRUE(becomesUnreachable(name, std::chrono::seconds(5))) << name << " outlived its process";
}
