#include "minnaert/engine/Trace.h"

#include <fstream>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>

namespace mn {

struct Trace::Lane {
    std::unique_ptr<Event[]> events;
    std::atomic<std::size_t> count{0};  // written by the owner thread only
    std::atomic<std::uint64_t> dropped{0};
    std::string threadName;                       // setThreadName (owner thread)
    std::atomic<const char*> staticName{nullptr};  // setThreadNameStatic; wins over threadName
    std::uint64_t threadId = 0;
};

namespace {
std::atomic<std::uint64_t> gNextTraceId{1};

// The calling thread's lane in the trace it used last. A thread that records
// into several traces (two engines) re-resolves through the small table below.
struct ThreadLaneCache {
    static constexpr int kSlots = 8;
    std::uint64_t traceId[kSlots] = {};
    void* lane[kSlots] = {};
    int next = 0;
};
thread_local ThreadLaneCache tCache;
}  // namespace

Trace::Trace() : Trace(Config{}) {}

Trace::Trace(const Config& config)
    : config_(config), id_(gNextTraceId.fetch_add(1)), start_(std::chrono::steady_clock::now()) {
    enabled_.store(config.enabled);
    lanes_ = std::make_unique<Lane[]>(config_.maxThreads);
    for (std::size_t i = 0; i < config_.maxThreads; ++i)
        lanes_[i].events = std::make_unique<Event[]>(config_.eventsPerThread);
}

Trace::~Trace() = default;

std::uint64_t Trace::nowNs() const {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now() - start_)
                                          .count());
}

Trace::Lane* Trace::laneForThisThread() {
    for (int i = 0; i < ThreadLaneCache::kSlots; ++i)
        if (tCache.traceId[i] == id_) return static_cast<Lane*>(tCache.lane[i]);
    const std::size_t index = laneCount_.fetch_add(1, std::memory_order_relaxed);
    if (index >= config_.maxThreads) {
        laneCount_.store(config_.maxThreads, std::memory_order_relaxed);
        return nullptr;
    }
    Lane* lane = &lanes_[index];
    lane->threadId = std::hash<std::thread::id>{}(std::this_thread::get_id()) & 0xffffff;
    const int slot = tCache.next;
    tCache.next = (tCache.next + 1) % ThreadLaneCache::kSlots;
    tCache.traceId[slot] = id_;
    tCache.lane[slot] = lane;
    return lane;
}

void Trace::zone(const char* name, std::uint64_t beginNs, std::uint64_t endNs) {
    Lane* lane = laneForThisThread();
    if (!lane) {
        droppedNoLane_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    const std::size_t n = lane->count.load(std::memory_order_relaxed);
    if (n >= config_.eventsPerThread) {
        lane->dropped.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    lane->events[n] = Event{name, beginNs, endNs, 0, 0};
    lane->count.store(n + 1, std::memory_order_release);
}

void Trace::frameMarker(std::uint64_t frame) {
    if (!enabled()) return;
    Lane* lane = laneForThisThread();
    if (!lane) {
        droppedNoLane_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    const std::size_t n = lane->count.load(std::memory_order_relaxed);
    if (n >= config_.eventsPerThread) {
        lane->dropped.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    const std::uint64_t t = nowNs();
    lane->events[n] = Event{"frame", t, t, 1, static_cast<std::uint32_t>(frame)};
    lane->count.store(n + 1, std::memory_order_release);
}

void Trace::setThreadName(const std::string& name) {
    if (Lane* lane = laneForThisThread()) {
        lane->threadName = name;
        lane->staticName.store(nullptr, std::memory_order_relaxed);
    }
}

void Trace::setThreadNameStatic(const char* name) {
    if (Lane* lane = laneForThisThread()) lane->staticName.store(name, std::memory_order_relaxed);
}

std::uint64_t Trace::droppedEvents() const {
    std::uint64_t d = droppedNoLane_.load();
    for (std::size_t i = 0; i < laneCount(); ++i) d += lanes_[i].dropped.load();
    return d;
}

std::size_t Trace::recordedEvents() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < laneCount(); ++i) n += lanes_[i].count.load();
    return n;
}

std::size_t Trace::laneCount() const {
    const std::size_t n = laneCount_.load();
    return n < config_.maxThreads ? n : config_.maxThreads;
}

void Trace::clear() {
    for (std::size_t i = 0; i < laneCount(); ++i) {
        lanes_[i].count.store(0);
        lanes_[i].dropped.store(0);
    }
    droppedNoLane_.store(0);
}

void Trace::writeChromeJson(std::ostream& out) const {
    // Chrome Trace Event format: https://docs.google.com/document/d/1CvAClvFfyA5R-PhYUmn5OOQtYMH4h6I0nSsKchNAySU
    // Written by hand (not through nlohmann::json) to stream large traces.
    out << "{\"displayTimeUnit\":\"ms\",\"otherData\":{\"droppedEvents\":" << droppedEvents()
        << "},\"traceEvents\":[\n";
    bool first = true;
    auto sep = [&] {
        if (!first) out << ",\n";
        first = false;
    };
    out.setf(std::ios::fixed);
    out.precision(3);
    for (std::size_t l = 0; l < laneCount(); ++l) {
        const Lane& lane = lanes_[l];
        const char* fixed = lane.staticName.load(std::memory_order_relaxed);
        const std::string name = fixed                     ? std::string(fixed)
                                 : !lane.threadName.empty() ? lane.threadName
                                                            : "thread " + std::to_string(l);
        sep();
        out << "{\"ph\":\"M\",\"name\":\"thread_name\",\"pid\":1,\"tid\":" << l
            << ",\"args\":{\"name\":" << nlohmann::json(name).dump() << "}}";
        const std::size_t n = lane.count.load(std::memory_order_acquire);
        for (std::size_t i = 0; i < n; ++i) {
            const Event& e = lane.events[i];
            sep();
            const double ts = double(e.beginNs) * 1e-3;  // microseconds
            if (e.kind == 1) {
                out << "{\"ph\":\"i\",\"s\":\"g\",\"name\":\"frame " << e.arg
                    << "\",\"pid\":1,\"tid\":" << l << ",\"ts\":" << ts << "}";
            } else {
                out << "{\"ph\":\"X\",\"name\":" << nlohmann::json(e.name ? e.name : "?").dump()
                    << ",\"pid\":1,\"tid\":" << l << ",\"ts\":" << ts
                    << ",\"dur\":" << double(e.endNs - e.beginNs) * 1e-3 << "}";
            }
        }
    }
    out << "\n]}\n";
}

bool Trace::writeChromeJson(const std::string& path, std::string* error) const {
    std::ofstream f(path);
    if (!f) {
        if (error) *error = "cannot open trace file '" + path + "' for writing";
        return false;
    }
    writeChromeJson(f);
    f.flush();
    if (!f) {
        if (error) *error = "error while writing trace file '" + path + "'";
        return false;
    }
    return true;
}

}  // namespace mn
