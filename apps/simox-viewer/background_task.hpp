#pragma once
// One piece of work off the GUI thread, as the viewer's planning, grasp-planning and
// reachability panels run theirs: start() runs it on a new thread and, when it returns, posts
// `done` to the receiver's (GUI) thread; the panel's `done` calls join() and shows the outcome.
// A cancel flag the work polls; stop() sets it and waits (a panel's destructor, a new model).

#include <QObject>

#include <atomic>
#include <functional>
#include <thread>

namespace simox::viewer
{

class BackgroundTask
{
  public:
    BackgroundTask() = default;
    BackgroundTask(const BackgroundTask&) = delete;
    BackgroundTask& operator=(const BackgroundTask&) = delete;
    /// stop().
    ~BackgroundTask();

    /// True from start() until join() (also while `done` is still queued).
    bool running() const { return thread_.joinable(); }
    /// Clears the cancel flag and runs `work` on a new thread; when it returns, `done` is called
    /// on `receiver`'s thread (queued; dropped when the receiver is gone). Throws
    /// std::logic_error when a task is already running.
    void start(QObject* receiver, std::function<void()> work, std::function<void()> done);
    /// The flag `work` polls; true once requestCancel() or stop() was called.
    const std::atomic<bool>* cancelFlag() const { return &cancel_; }
    void requestCancel() { cancel_ = true; }
    bool cancelRequested() const { return cancel_.load(); }
    /// Waits for the work to return; false (at once) when none was running. Clears the flag.
    bool join();
    /// requestCancel() and join().
    void stop();

  private:
    std::thread thread_;
    std::atomic<bool> cancel_{false};
};

} // namespace simox::viewer
