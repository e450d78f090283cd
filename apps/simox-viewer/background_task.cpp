#include "background_task.hpp"

#include <QMetaObject>

#include <stdexcept>
#include <utility>

namespace simox::viewer
{

BackgroundTask::~BackgroundTask()
{
    stop();
}

void BackgroundTask::start(QObject* receiver, std::function<void()> work, std::function<void()> done)
{
    if (running())
        throw std::logic_error("BackgroundTask::start: a task is already running");
    cancel_ = false;
    thread_ = std::thread(
        [receiver, work = std::move(work), done = std::move(done)]
        {
            work();
            QMetaObject::invokeMethod(receiver, done, Qt::QueuedConnection);
        });
}

bool BackgroundTask::join()
{
    if (!thread_.joinable())
        return false;
    thread_.join();
    cancel_ = false;
    return true;
}

void BackgroundTask::stop()
{
    if (!thread_.joinable())
        return;
    cancel_ = true;
    join();
}

} // namespace simox::viewer
