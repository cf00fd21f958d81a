#include "minnaert/engine/Trace.h"

#include <cstdio>
#include <fstream>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>

namespace mn {

struct Trace::Lane {
    // A single-producer single-consumer ring: the owner thread writes at head,
    // drain() (one other thread, between frames) reads from tail. Both only grow.
    std::unique_ptr<Event[]> events;
    std::atomic<std::size_t> head{0};  // events recorded (owner thread)
    std::atomic<std::size_t> tail{0};  // events drained (drain())
    std::atomic<std::uint64_t> dropped{0};
    std::string threadName;                       // setThreadName (owner thread)
    std::atomic<const char*> staticName{nullptr};  // setThreadNameStatic; wins over threadName
    std::atomic<bool> owner{false};               // claimed by the thread that made the trace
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

void writeEvent(std::ostream& out, std::size_t lane, const Trace::Event& e) {
    const double ts = double(e.beginNs) * 1e-3;  // microseconds
    if (e.kind == 1) {
        out << "{\"ph\":\"i\",\"s\":\"g\",\"name\":\"frame " << e.arg << "\",\"pid\":1,\"tid\":" << lane
            << ",\"ts\":" << ts << "}";
    } else {
        out << "{\"ph\":\"X\",\"name\":" << nlohmann::json(e.name ? e.name : "?").dump()
            << ",\"pid\":1,\"tid\":" << lane << ",\"ts\":" << ts
            << ",\"dur\":" << double(e.endNs - e.beginNs) * 1e-3 << "}";
    }
}

void writeName(std::ostream& out, std::size_t lane, const std::string& name) {
    out << "{\"ph\":\"M\",\"name\":\"thread_name\",\"pid\":1,\"tid\":" << lane
        << ",\"args\":{\"name\":" << nlohmann::json(name).dump() << "}}";
}
}  // namespace

Trace::Trace() : Trace(Config{}) {}

Trace::Trace(const Config& config)
    : config_(config), id_(gNextTraceId.fetch_add(1)), start_(std::chrono::steady_clock::now()),
      ownerThread_(std::this_thread::get_id()) {
    if (config_.eventsPerThread == 0) config_.eventsPerThread = 1;
    enabled_.store(config.enabled);
    lanes_ = std::make_unique<Lane[]>(config_.maxThreads);
    for (std::size_t i = 0; i < config_.maxThreads; ++i)
        lanes_[i].events = std::unique_ptr<Event[]>(new Event[config_.eventsPerThread]);  // not zeroed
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
    lane->owner.store(std::this_thread::get_id() == ownerThread_, std::memory_order_relaxed);
    const int slot = tCache.next;
    tCache.next = (tCache.next + 1) % ThreadLaneCache::kSlots;
    tCache.traceId[slot] = id_;
    tCache.lane[slot] = lane;
    return lane;
}

void Trace::record(const Event& e) {
    Lane* lane = laneForThisThread();
    if (!lane) {
        droppedNoLane_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    const std::size_t n = lane->head.load(std::memory_order_relaxed);
    if (n - lane->tail.load(std::memory_order_acquire) >= config_.eventsPerThread) {
        lane->dropped.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    lane->events[n % config_.eventsPerThread] = e;
    lane->head.store(n + 1, std::memory_order_release);
}

void Trace::zone(const char* name, std::uint64_t beginNs, std::uint64_t endNs) {
    record(Event{name, beginNs, endNs, 0, 0});
}

void Trace::frameMarker(std::uint64_t frame) {
    if (!enabled()) return;
    const std::uint64_t t = nowNs();
    record(Event{"frame", t, t, 1, static_cast<std::uint32_t>(frame)});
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
    for (std::size_t i = 0; i < laneCount(); ++i) n += lanes_[i].head.load();
    return n;
}

std::size_t Trace::laneCount() const {
    const std::size_t n = laneCount_.load();
    return n < config_.maxThreads ? n : config_.maxThreads;
}

void Trace::clear() {
    for (std::size_t i = 0; i < laneCount(); ++i) {
        lanes_[i].head.store(0);
        lanes_[i].tail.store(0);
        lanes_[i].dropped.store(0);
    }
    droppedNoLane_.store(0);
}

std::string Trace::laneName(std::size_t lane) const {
    if (lane >= laneCount()) return {};
    const Lane& l = lanes_[lane];
    if (const char* fixed = l.staticName.load(std::memory_order_relaxed)) return fixed;
    if (!l.threadName.empty()) return l.threadName;
    if (l.owner.load(std::memory_order_relaxed)) return "main";
    // Unnamed lanes of other threads: "worker 1", "worker 2", ... in the order they
    // first recorded (the job system's threads; the main thread is TBB's slot 0).
    std::size_t k = 0;
    for (std::size_t i = 0; i <= lane; ++i) {
        const Lane& o = lanes_[i];
        if (!o.staticName.load(std::memory_order_relaxed) && o.threadName.empty() &&
            !o.owner.load(std::memory_order_relaxed))
            ++k;
    }
    return "worker " + std::to_string(k);
}

std::uint64_t Trace::drain(const std::function<void(std::size_t lane, const Event&)>& sink) {
    std::uint64_t n = 0;
    for (std::size_t l = 0; l < laneCount(); ++l) {
        Lane& lane = lanes_[l];
        const std::size_t head = lane.head.load(std::memory_order_acquire);
        std::size_t tail = lane.tail.load(std::memory_order_relaxed);
        for (; tail != head; ++tail, ++n) sink(l, lane.events[tail % config_.eventsPerThread]);
        lane.tail.store(tail, std::memory_order_release);
    }
    return n;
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
        sep();
        writeName(out, l, laneName(l));
        const std::size_t head = lane.head.load(std::memory_order_acquire);
        for (std::size_t i = lane.tail.load(std::memory_order_relaxed); i != head; ++i) {
            sep();
            writeEvent(out, l, lane.events[i % config_.eventsPerThread]);
        }
    }
    out << "\n]}\n";
}

bool Trace::writeChromeJson(const std::string& path, std::string* error) const {
    // Whole or not at all: a temporary file renamed over path.
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) {
            if (error) *error = "cannot open trace file '" + tmp + "' for writing";
            return false;
        }
        writeChromeJson(f);
        f.close();
        if (!f) {
            std::remove(tmp.c_str());
            if (error) *error = "error while writing trace file '" + path + "' (disk full?)";
            return false;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        if (error) *error = "cannot rename '" + tmp + "' to '" + path + "'";
        return false;
    }
    return true;
}

// ---------------------------------------------------------------- TraceFile

TraceFile::TraceFile(Trace& trace, std::string path)
    : trace_(trace), path_(std::move(path)), tmp_(path_ + ".tmp"),
      out_(tmp_, std::ios::binary | std::ios::trunc) {
    if (!out_) {
        error_ = "cannot open trace file '" + tmp_ + "' for writing";
        return;
    }
    out_.setf(std::ios::fixed);
    out_.precision(3);
    out_ << "{\"traceEvents\":[\n";
}

TraceFile::~TraceFile() {
    if (!finished_) {
        out_.close();
        std::remove(tmp_.c_str());
    }
}

bool TraceFile::drain() {
    if (!error_.empty() || finished_) {
        trace_.drain([](std::size_t, const Trace::Event&) {});  // keep the lanes from filling
        return error_.empty();
    }
    written_ += trace_.drain([this](std::size_t lane, const Trace::Event& e) {
        if (!first_) out_ << ",\n";
        first_ = false;
        writeEvent(out_, lane, e);
    });
    out_.flush();
    if (!out_) {
        error_ = "error while writing trace file '" + tmp_ + "' (disk full?)";
        out_.close();
        std::remove(tmp_.c_str());
        return false;
    }
    return true;
}

bool TraceFile::finish(std::string* error) {
    if (finished_) return error_.empty();
    drain();
    if (error_.empty()) {
        for (std::size_t l = 0; l < trace_.laneCount(); ++l) {
            if (!first_) out_ << ",\n";
            first_ = false;
            writeName(out_, l, trace_.laneName(l));
        }
        out_ << "\n],\"displayTimeUnit\":\"ms\",\"otherData\":{\"recordedEvents\":" << trace_.recordedEvents()
             << ",\"droppedEvents\":" << trace_.droppedEvents() << "}}\n";
        out_.close();
        if (!out_) error_ = "error while writing trace file '" + tmp_ + "' (disk full?)";
        else if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
            error_ = "cannot rename '" + tmp_ + "' to '" + path_ + "'";
    }
    finished_ = true;
    if (!error_.empty()) {
        out_.close();
        std::remove(tmp_.c_str());
        if (error) *error = error_;
        return false;
    }
    return true;
}

}  // namespace mn
