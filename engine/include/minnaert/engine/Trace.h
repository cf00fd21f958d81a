#pragma once
// Thread traces: scoped zones recorded into per-thread fixed buffers.
//
// Design: each thread that records claims one of a fixed number of lanes the
// first time it records into a given Trace (an atomic counter, no lock). A lane
// is a preallocated array of events written only by its owner thread, so
// recording is a few stores and one relaxed atomic. A full lane drops events and
// counts them; nothing ever allocates or blocks while recording. Output is Chrome
// Trace Event JSON ("X" complete events, "i" frame markers, "M" thread names),
// which the Perfetto UI and chrome://tracing open. A lane's name is the one set
// last (setThreadName copies it, setThreadNameStatic keeps a pointer), else
// "thread <lane index>" at write time, so claiming a lane never allocates and a
// real-time thread (the audio callback) can record and name its lane.
//
// Rejected: one global mutex-protected vector (serialises workers), TLS buffers
// owned by the thread (two engines in one process would share them).
//
// Thread safety: zone()/instant() from any thread; write*() only when no thread
// records (after the step).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace mn {

class Trace {
public:
    struct Config {
        std::size_t eventsPerThread = 1 << 16;  // per lane, preallocated
        std::size_t maxThreads = 64;            // lanes
        bool enabled = true;                    // runtime switch (MN_TRACE compiles it out)
    };
    struct Event {
        const char* name;       // static string (job/system name)
        std::uint64_t beginNs;  // since trace start
        std::uint64_t endNs;    // == beginNs for an instant event
        std::uint32_t kind;     // 0 zone, 1 frame marker
        std::uint32_t arg;      // frame number for markers
    };

    Trace();
    explicit Trace(const Config& config);
    ~Trace();
    Trace(const Trace&) = delete;
    Trace& operator=(const Trace&) = delete;

    bool enabled() const { return enabled_.load(std::memory_order_relaxed); }
    void setEnabled(bool on) { enabled_.store(on, std::memory_order_relaxed); }

    std::uint64_t nowNs() const;
    // Records a finished zone for the calling thread.
    void zone(const char* name, std::uint64_t beginNs, std::uint64_t endNs);
    // A frame marker (instant event) on the calling thread's lane.
    void frameMarker(std::uint64_t frame);
    // Names the calling thread's lane (copied; call once per thread, not hot).
    void setThreadName(const std::string& name);
    // Names the calling thread's lane without copying or allocating: name must
    // outlive the trace (a string literal). Real-time safe; cheap enough to call
    // on every callback.
    void setThreadNameStatic(const char* name);

    std::uint64_t droppedEvents() const;
    std::size_t recordedEvents() const;
    std::size_t laneCount() const;
    // Clears every lane (not while threads record).
    void clear();

    void writeChromeJson(std::ostream& out) const;
    // Writes to a file; returns false (and sets *error) when it cannot.
    bool writeChromeJson(const std::string& path, std::string* error = nullptr) const;

private:
    struct Lane;
    Lane* laneForThisThread();

    Config config_;
    std::atomic<bool> enabled_{true};
    std::uint64_t id_;
    std::chrono::steady_clock::time_point start_;
    std::unique_ptr<Lane[]> lanes_;
    std::atomic<std::size_t> laneCount_{0};
    std::atomic<std::uint64_t> droppedNoLane_{0};
};

// RAII trace zone. With MN_TRACE_ENABLED=0 it compiles to nothing.
class TraceZone {
public:
#if MN_TRACE_ENABLED
    TraceZone(Trace* trace, const char* name)
        : trace_(trace && trace->enabled() ? trace : nullptr), name_(name),
          begin_(trace_ ? trace_->nowNs() : 0) {}
    ~TraceZone() {
        if (trace_) trace_->zone(name_, begin_, trace_->nowNs());
    }
#else
    TraceZone(Trace*, const char*) {}
#endif
    TraceZone(const TraceZone&) = delete;
    TraceZone& operator=(const TraceZone&) = delete;

private:
#if MN_TRACE_ENABLED
    Trace* trace_;
    const char* name_;
    std::uint64_t begin_;
#endif
};

#define MN_CONCAT_INNER(a, b) a##b
#define MN_CONCAT(a, b) MN_CONCAT_INNER(a, b)
// MN_TRACE_ZONE(tracePtr, "name"): a zone until the end of the scope.
#define MN_TRACE_ZONE(trace, name) ::mn::TraceZone MN_CONCAT(mnZone_, __LINE__)(trace, name)

}  // namespace mn
