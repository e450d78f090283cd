#pragma once

#include <simox/core/export.hpp>

#include <memory>
#include <string>

namespace simox::visualization
{

/// An X display for GL contexts in processes that may have none (CI, ssh, `simox render`).
///
/// acquire() keeps $DISPLAY when an X server answers there; otherwise it starts `Xvfb` on a free
/// display number and points $DISPLAY at it for as long as any handle lives. The server is shared
/// by all handles of the process, because $DISPLAY is process-wide state; the last handle stops it
/// and restores the previous $DISPLAY. Backends that can render without X (EGL) need none of this.
class SIMOX_CORE_EXPORT HeadlessDisplay
{
  public:
    /// Throws simox::Exception saying why no display can be had (no $DISPLAY and no Xvfb
    /// installed, or Xvfb failed to start within `timeoutSeconds`).
    static std::shared_ptr<HeadlessDisplay> acquire(double timeoutSeconds = 30.0);

    ~HeadlessDisplay();
    HeadlessDisplay(const HeadlessDisplay&) = delete;
    HeadlessDisplay& operator=(const HeadlessDisplay&) = delete;

    /// The display name in use (":99").
    const std::string& name() const { return name_; }
    /// True when this process started the X server (Xvfb).
    bool ownsServer() const { return serverPid_ > 0; }

    /// True when an X server accepts connections at `display` (":N" checks the local socket).
    static bool isReachable(const std::string& display);

  private:
    HeadlessDisplay() = default;
    std::string name_;
    std::string previousDisplay_;
    bool hadPreviousDisplay_ = false;
    int serverPid_ = 0; ///< the shell supervising Xvfb
    int lifeline_ = -1; ///< closing it stops Xvfb
};

} // namespace simox::visualization
