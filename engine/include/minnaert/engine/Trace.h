#pragma once
// Thread traces: scoped zones recorded into per-thread fixed buffers.
//
// Design: each thread that records claims one of a fixed number of lanes the
// first time it records into a given Trace (an atomic counter, no lock). A lane
// is a preallocated ring of events written only by its owner thread, so
// recording is a few stores and two atomics. A full ring drops events and
// counts them; nothing ever allocates or blocks while recording. drain() (one
// thread, e.g. the main thread between frames) empties the rings while others
// record, so a run of any length keeps every event when a TraceFile streams
// them to disk each frame. Output is Chrome Trace Event JSON ("X" complete
// events, "i" frame markers, "M" thread names), which the Perfetto UI and
// chrome://tracing open. A lane's name is the one set last (setThreadName
// copies it, setThreadNameStatic keeps a pointer), else "main" for the thread
// that made the trace and "worker 1", "worker 2", ... for the others, at write
// time, so claiming a lane never allocates and a real-time thread (the audio
// callback) can record and name its lane.
//
// Rejected: one global mutex-protected vector (serialises workers), TLS buffers
// owned by the thread (two engines in one process would share them).
//
// Thread safety: zone()/frameMarker() from any thread; drain() and TraceFile from
// one thread at a time, also while others record; writeChromeJson() sees what is
// in the rings at the time (exact when no thread records).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <thread>
#include <memory>
#include <string>
#include <vector>

namespace mn {

class Trace {
public:
    struct Config {
        std::size_t eventsPerThread = 1 << 16;  // per lane, preallocated ring (between drains)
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
    std::size_t recordedEvents() const;  // since the start or clear(), drained or not
    std::size_t laneCount() const;
    // Clears every lane (not while threads record).
    void clear();
    // The lane's name as written: set by its thread, else "main" / "worker N".
    std::string laneName(std::size_t lane) const;
    // Hands every event recorded since the last drain to sink (lane index, event)
    // and frees its slot; returns how many. One draining thread at a time.
    std::uint64_t drain(const std::function<void(std::size_t lane, const Event&)>& sink);

    void writeChromeJson(std::ostream& out) const;
    // Writes to a file (a temporary file renamed over path, so it is whole or
    // absent); returns false (and sets *error) when it cannot.
    bool writeChromeJson(const std::string& path, std::string* error = nullptr) const;

private:
    struct Lane;
    Lane* laneForThisThread();
    void record(const Event& e);

    Config config_;
    std::atomic<bool> enabled_{true};
    std::uint64_t id_;
    std::chrono::steady_clock::time_point start_;
    std::thread::id ownerThread_;  // its unnamed lane is "main"
    std::unique_ptr<Lane[]> lanes_;
    std::atomic<std::size_t> laneCount_{0};
    std::atomic<std::uint64_t> droppedNoLane_{0};
};

// A trace streamed to a Chrome JSON file while the run goes on: drain() appends
// the events recorded since the last call (call it between frames), finish()
// adds the lane names and the counts (otherData: recordedEvents, droppedEvents)
// and renames "<path>.tmp" to path. Until then, and after any failure, only the
// temporary file exists, and it is removed on failure or destruction: the trace
// is whole or absent, never truncated.
class TraceFile {
public:
    TraceFile(Trace& trace, std::string path);
    ~TraceFile();
    TraceFile(const TraceFile&) = delete;
    TraceFile& operator=(const TraceFile&) = delete;
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    const std::string& path() const { return path_; }
    // False once a write failed (error() says why); the lanes are emptied anyway.
    bool drain();
    bool finish(std::string* error = nullptr);
    std::uint64_t written() const { return written_; }

private:
    Trace& trace_;
    std::string path_, tmp_;
    std::ofstream out_;
    std::string error_;
    bool first_ = true, finished_ = false;
    std::uint64_t written_ = 0;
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
