#include "run/interrupt.hpp"

#include <signal.h>

#include <csignal>

namespace vfsim {

namespace {

// Only a volatile sig_atomic_t may be written by a handler and read elsewhere (C++ [support.signal]).
volatile std::sig_atomic_t received = 0;

struct sigaction old_int, old_term;

extern "C" void on_signal(int sig) {
    if (received != 0) {
        // Second signal: the user insists. SIG_DFL and raise are async-signal-safe.
        std::signal(sig, SIG_DFL);
        std::raise(sig);
        return;
    }
    received = sig;
}

}  // namespace

InterruptGuard::InterruptGuard() {
    received = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // a signal must not make a write() or read() of the run fail
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
}

int InterruptGuard::signal_received() { return received; }

const char* signal_name(int sig) {
    switch (sig) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "a signal";
    }
}

}  // namespace vfsim
