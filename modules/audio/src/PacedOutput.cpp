#include "minnaert/audio/PacedOutput.h"

#include <chrono>
#include <cstdio>
#include <ctime>

#if defined(__linux__)
#include <pthread.h>
#endif

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/Realtime.h"

namespace mn::audio {

namespace {
// Absolute sleep on CLOCK_MONOTONIC, the clock of std::chrono::steady_clock (AudioStream::steadyNow).
void sleepUntilNs(std::int64_t t) {
    timespec ts{};
    ts.tv_sec = time_t(t / 1'000'000'000);
    ts.tv_nsec = long(t % 1'000'000'000);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
}
}  // namespace

PacedOutput::PacedOutput(AudioStream& stream)
    : stream_(stream), frames_(stream.config().bufferFrames), buffer_(2 * std::size_t(frames_)) {}

PacedOutput::~PacedOutput() { stop(); }

void PacedOutput::start() {
    if (running_.exchange(true)) return;
    ready_ = false;
    thread_ = std::thread([this] { run(); });
    while (!ready_.load(std::memory_order_acquire))
        std::this_thread::sleep_for(std::chrono::microseconds(200));
}

void PacedOutput::stop() {
    if (running_.exchange(false) && thread_.joinable()) thread_.join();
}

void PacedOutput::run() {
#if defined(__linux__)
    pthread_setname_np(pthread_self(), "audio");
#endif
    const AudioConfig& c = stream_.config();
    priority_ = applyThreadPriority(0, c.threadPriority, c.realtimePriority);  // a new thread at each start()
    ready_.store(true, std::memory_order_release);
    const std::int64_t period = std::llround(1e9 * frames_ / double(c.sampleRate));
    std::int64_t next = AudioStream::steadyNow();
    std::uint64_t n = 0;
    while (running_.load(std::memory_order_acquire)) {
        const std::int64_t woke = AudioStream::steadyNow();
        const double late = double(woke - next) * 1e-9;
        stream_.render(buffer_.data(), frames_);
        const std::int64_t end = AudioStream::steadyNow();
        ++n;
        buffers_.store(n, std::memory_order_relaxed);
        wakeSum_.store(wakeSum_.load(std::memory_order_relaxed) + late, std::memory_order_relaxed);
        if (late > wakeMax_.load(std::memory_order_relaxed)) wakeMax_.store(late, std::memory_order_relaxed);
        wake_.record(late);
        if (late > 1e-3) wakesOver1ms_.fetch_add(1, std::memory_order_relaxed);
        if (end > next + period) {
            // xrun: this buffer missed its start; the device restarts from now.
            xruns_.fetch_add(1, std::memory_order_relaxed);
            next = end;
        } else {
            next += period;
        }
        sleepUntilNs(next);
    }
}

PacedStats PacedOutput::stats() const {
    PacedStats s;
    const auto r = std::memory_order_relaxed;
    s.buffers = buffers_.load(r);
    s.xruns = xruns_.load(r);
    s.wakeMaxSeconds = wakeMax_.load(r);
    s.wakeMeanSeconds = s.buffers ? wakeSum_.load(r) / double(s.buffers) : 0.0;
    s.wakesOver1ms = wakesOver1ms_.load(r);
    s.wakeP99Seconds = wake_.quantile(0.99);
    s.wakeP999Seconds = wake_.quantile(0.999);
    s.periodSeconds = frames_ / double(stream_.config().sampleRate);
    return s;
}

std::string PacedOutput::description() const {
    char period[32];
    std::snprintf(period, sizeof period, "%.1f", 1e3 * frames_ / double(stream_.config().sampleRate));
    return "paced device (steady clock, " + std::to_string(frames_) + " frames = " + period +
           " ms per buffer, one queued, audio thread " + priority_.text() + ")";
}

}  // namespace mn::audio
