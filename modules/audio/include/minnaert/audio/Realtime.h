#pragma once
// The audio thread's real-time side.
//
// RealtimeScope marks the callback's extent on its thread, so that tests (a
// counting global operator new, an interposed pthread_mutex_lock) can prove
// that the callback never allocates or locks.
//
// Thread priority: the policy every live output applies to its audio thread
// (AudioConfig::threadPriority), once, outside the callback:
//   realtime: SCHED_FIFO at AudioConfig::realtimePriority (capped by
//             RLIMIT_RTPRIO for an unprivileged user); if refused, raised;
//   raised:   nice -10 (or the lowest RLIMIT_NICE allows); if refused, normal;
//   normal:   the thread is left as it is.
// The result says what was granted and, when something was refused, why and
// how to allow it (docs/AUDIO.md "Under load"). Not used: rtkit over D-Bus
// (a daemon and a bus for one syscall), and SDL's own hints (SDL sets its
// thread's priority silently and reports nothing when refused).
#include <string>

namespace mn::audio {

// True on a thread currently inside AudioStream::render().
bool inRealtimeCallback() noexcept;

class RealtimeScope {
public:
    RealtimeScope() noexcept;
    ~RealtimeScope();
    RealtimeScope(const RealtimeScope&) = delete;
    RealtimeScope& operator=(const RealtimeScope&) = delete;

private:
    bool previous_;
};

enum class ThreadPriority { Normal, Raised, Realtime };

const char* threadPriorityName(ThreadPriority p);  // "normal", "raised", "realtime"
bool threadPriorityFromName(const std::string& name, ThreadPriority& out);

struct PriorityResult {
    ThreadPriority asked = ThreadPriority::Normal;
    ThreadPriority granted = ThreadPriority::Normal;
    int fifoPriority = 0;  // SCHED_FIFO priority when granted realtime
    int nice = 0;          // the thread's nice value otherwise
    bool applied = false;  // false: no thread to apply it to (yet)
    std::string refused;   // empty, or what was refused and why ("SCHED_FIFO 70: Operation not permitted")
    // "SCHED_FIFO 70", "nice -10 (SCHED_FIFO refused: ...)", "normal priority (...)".
    std::string text() const;
    bool realtime() const { return granted == ThreadPriority::Realtime; }
};

// Applies the policy to thread `tid` (a Linux thread id; 0: the calling thread).
// Never throws. Elsewhere than Linux: nothing is done and the result says so.
PriorityResult applyThreadPriority(long tid, ThreadPriority wanted, int fifoPriority);

// What the policy would give here, tried on a short-lived thread of its own
// (for --check and the worker-count policy); the calling thread is unchanged.
PriorityResult probeThreadPriority(ThreadPriority wanted, int fifoPriority);

// The calling thread's id (Linux gettid; 0 elsewhere). A syscall: call it once.
long currentThreadId() noexcept;

}  // namespace mn::audio
