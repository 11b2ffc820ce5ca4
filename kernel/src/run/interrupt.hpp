#pragma once
// SIGINT / SIGTERM during a run: the handler only sets a flag; the time loop looks at it
// between steps, finishes the current one, writes its outputs and a checkpoint, and stops
// with exit status 4. A second signal while the first is being handled ends the process the
// default way (a user pressing Ctrl-C twice means it).
namespace vfsim {

/// Installs the handlers for its lifetime and restores the previous ones after.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    /// The signal that arrived (SIGINT or SIGTERM), 0 if none.
    static int signal_received();
};

/// "SIGINT", "SIGTERM" or "signal N".
const char* signal_name(int sig);

}  // namespace vfsim
