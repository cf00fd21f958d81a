#include "Interrupt.h"

#include <atomic>
#include <csignal>

namespace mn::app {
namespace {

std::atomic<int> gSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void onSignal(int sig) {
    if (gSignal.exchange(sig) != 0) {
        // Second signal: give up on a clean stop.
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
}

}  // namespace

void installInterruptHandlers() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGHUP, &sa, nullptr);  // the terminal went away: finish the outputs as for Ctrl-C
    // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported as an output error.
    signal(SIGXFSZ, SIG_IGN);
}

bool interruptRequested() { return gSignal.load(std::memory_order_relaxed) != 0; }
int interruptSignal() { return gSignal.load(std::memory_order_relaxed); }
void clearInterrupt() { gSignal.store(0); }

}  // namespace mn::app
