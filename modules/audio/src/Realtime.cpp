#include "minnaert/audio/Realtime.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace mn::audio {

namespace {
constinit thread_local bool tInCallback = false;
}

bool inRealtimeCallback() noexcept { return tInCallback; }

RealtimeScope::RealtimeScope() noexcept : previous_(tInCallback) { tInCallback = true; }
RealtimeScope::~RealtimeScope() { tInCallback = previous_; }

const char* threadPriorityName(ThreadPriority p) {
    switch (p) {
        case ThreadPriority::Normal:
            return "normal";
        case ThreadPriority::Raised:
            return "raised";
        case ThreadPriority::Realtime:
            return "realtime";
    }
    return "?";
}

bool threadPriorityFromName(const std::string& name, ThreadPriority& out) {
    for (ThreadPriority p : {ThreadPriority::Normal, ThreadPriority::Raised, ThreadPriority::Realtime})
        if (name == threadPriorityName(p)) {
            out = p;
            return true;
        }
    return false;
}

std::string PriorityResult::text() const {
    std::string s;
    if (!applied)
        s = "priority not applied";
    else if (granted == ThreadPriority::Realtime)
        s = "SCHED_FIFO " + std::to_string(fifoPriority);
    else if (nice != 0)
        s = "nice " + std::to_string(nice);
    else
        s = "normal priority";
    if (!refused.empty()) s += " (" + refused + ")";
    return s;
}

long currentThreadId() noexcept {
#if defined(__linux__)
    return long(syscall(SYS_gettid));
#else
    return 0;
#endif
}

PriorityResult applyThreadPriority(long tid, ThreadPriority wanted, int fifoPriority) {
    PriorityResult r;
    r.asked = wanted;
#if defined(__linux__)
    const pid_t t = pid_t(tid);  // 0: the calling thread (sched_setscheduler and setpriority take a tid)
    r.applied = true;
    auto reason = [](int err) {
        std::string why = std::strerror(err);
        if (err == EPERM)
            why +=
                "; allow it with CAP_SYS_NICE or an rtprio/nice limit (ulimit -r, /etc/security/limits.conf)";
        return why;
    };
    auto readNice = [&] {
        errno = 0;
        const int n = getpriority(PRIO_PROCESS, id_t(t));
        return errno == 0 ? n : 0;
    };
    if (wanted == ThreadPriority::Realtime) {
        int prio =
            std::clamp(fifoPriority, sched_get_priority_min(SCHED_FIFO), sched_get_priority_max(SCHED_FIFO));
        sched_param sp{};
        sp.sched_priority = prio;
        int rc = sched_setscheduler(t, SCHED_FIFO | SCHED_RESET_ON_FORK, &sp);
        int err = rc == 0 ? 0 : errno;
        if (rc != 0 && err == EPERM) {
            // An unprivileged user may have an rtprio limit below the asked priority.
            rlimit lim{};
            if (getrlimit(RLIMIT_RTPRIO, &lim) == 0 && lim.rlim_cur > 0 && rlim_t(prio) > lim.rlim_cur) {
                prio = int(lim.rlim_cur);
                sp.sched_priority = prio;
                rc = sched_setscheduler(t, SCHED_FIFO | SCHED_RESET_ON_FORK, &sp);
                err = rc == 0 ? 0 : errno;
            }
        }
        if (rc == 0) {
            r.granted = ThreadPriority::Realtime;
            r.fifoPriority = prio;
            return r;
        }
        r.refused = "SCHED_FIFO " + std::to_string(prio) + " refused: " + reason(err);
    }
    if (wanted != ThreadPriority::Normal) {
        // nice -10, or the lowest RLIMIT_NICE allows (its value v allows nice 20 - v).
        int target = -10;
        if (setpriority(PRIO_PROCESS, id_t(t), target) != 0) {
            const int err = errno;
            rlimit lim{};
            bool ok = false;
            if (getrlimit(RLIMIT_NICE, &lim) == 0 && lim.rlim_cur > 0 && lim.rlim_cur != RLIM_INFINITY) {
                target = std::max(-10, 20 - int(lim.rlim_cur));
                ok = target < readNice() && setpriority(PRIO_PROCESS, id_t(t), target) == 0;
            }
            if (!ok) {
                if (!r.refused.empty()) r.refused += "; ";
                r.refused += "nice -10 refused: " + reason(err);
            }
        }
        r.nice = readNice();
        r.granted = r.nice < 0 ? ThreadPriority::Raised : ThreadPriority::Normal;
        return r;
    }
    r.nice = readNice();
    return r;
#else
    (void)tid, (void)fifoPriority;
    r.refused = wanted == ThreadPriority::Normal ? "" : "thread priorities are only set on Linux";
    return r;
#endif
}

PriorityResult probeThreadPriority(ThreadPriority wanted, int fifoPriority) {
    PriorityResult r;
    std::thread probe([&] { r = applyThreadPriority(0, wanted, fifoPriority); });
    probe.join();
    return r;
}

}  // namespace mn::audio
