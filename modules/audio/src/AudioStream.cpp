#include "minnaert/audio/AudioStream.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "minnaert/audio/Realtime.h"
#include "minnaert/audio/WavRecorder.h"
#include "minnaert/engine/Trace.h"

namespace mn::audio {

std::int64_t AudioStream::steadyNow() noexcept {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

AudioStream::AudioStream(const AudioConfig& config, std::shared_ptr<const WaveBank> bank)
    : config_(config),
      bank_(std::move(bank)),
      events_(std::size_t(config.eventCapacity)),
      listeners_(16),
      mixer_(config, bank_),
      simClock_(config.sampleRate, config.latency, config.maxLead, config.bufferFrames) {
    scratchSize_ = std::min<std::size_t>(std::size_t(config.pendingCapacity), 4096);
    scratch_ = std::make_unique<VoiceEvent[]>(scratchSize_);
}

bool AudioStream::push(VoiceEvent event) { return push(std::span<const VoiceEvent>(&event, 1)) == 1; }

std::size_t AudioStream::push(std::span<const VoiceEvent> events) {
    const std::int64_t now = clock_();
    std::size_t done = 0;
    VoiceEvent stamped[64];
    while (done < events.size()) {
        const std::size_t n = std::min<std::size_t>(64, events.size() - done);
        for (std::size_t i = 0; i < n; ++i) {
            stamped[i] = events[done + i];
            stamped[i].pushTimeNs = now;
        }
        const std::size_t put = events_.push(std::span<const VoiceEvent>(stamped, n));
        done += put;
        if (put < n) break;
    }
    pushed_.fetch_add(done, std::memory_order_relaxed);
    dropped_.fetch_add(events.size() - done, std::memory_order_relaxed);
    return done;
}

void AudioStream::setListener(const Listener& listener) {
    // Full (16 updates without a callback: the audio side is stalled): this update is
    // dropped; the audio side takes the newest one in the ring when it runs again.
    (void)listeners_.push(listener);
}

bool AudioStream::popListener(Listener& out) {
    bool any = false;
    Listener l;
    while (listeners_.pop(l)) {
        out = l;
        any = true;
    }
    return any;
}

void AudioStream::render(float* out, int frames) {
    RealtimeScope realtime;
    Trace* trace = trace_ && trace_->enabled() ? trace_ : nullptr;
    if (trace) trace->setThreadNameStatic(kAudioTraceLane);
    MN_TRACE_ZONE(trace, "audio.callback");
    const std::int64_t t0 = clock_();
    const double sr = config_.sampleRate;
    const double period = frames / sr;
    if (lastStartNs_ != 0 && double(t0 - lastStartNs_) * 1e-9 > 1.5 * period)
        underruns_.fetch_add(1, std::memory_order_relaxed);
    lastStartNs_ = t0;

    const std::int64_t blockStart = mixer_.position();
    {
        MN_TRACE_ZONE(trace, "audio.events");
        popListener(listener_);
        // Events: place each at its sample after the fixed latency; leave the rest in
        // the ring when the pending queue is nearly full (never block, never drop here).
        const std::size_t room = std::min(scratchSize_, std::size_t(config_.pendingCapacity) - mixer_.pending());
        const std::size_t n = events_.pop(std::span<VoiceEvent>(scratch_.get(), room));
        const double latencyNs = config_.latency * 1e9;
        // Late ones (mapped before this block) play at once, keeping their spacing.
        double earliest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) earliest = std::min(earliest, scratch_[i].time);
        if (n > 0) simClock_.beginBatch(earliest, blockStart);
        for (std::size_t i = 0; i < n; ++i) {
            const VoiceEvent& e = scratch_[i];
            // Where due (or push) + latency falls on this block's clock (for the jitter correction).
            const std::int64_t due = e.dueTimeNs != 0 ? e.dueTimeNs : e.pushTimeNs;
            const double ideal = due != 0 ? double(blockStart) + (double(due - t0) + latencyNs) * sr * 1e-9
                                          : std::nan("");
            mixer_.schedule(e, simClock_.place(e.time, blockStart, ideal));
        }
        simClock_.endBlock(blockStart);
    }
    {
        MN_TRACE_ZONE(trace, "audio.mix");
        mixer_.render(out, frames, listener_);
    }

    // Latency: due (or push) -> the wall time of the voice's first sample in this buffer.
    for (const VoiceStart& s : mixer_.startsInLastRender()) {
        if (s.pushTimeNs == 0) continue;
        const double inBuffer = double(s.sample - blockStart) / sr;
        const std::int64_t due = s.dueTimeNs != 0 ? s.dueTimeNs : s.pushTimeNs;
        latency_.record(double(t0 - due) * 1e-9 + inBuffer);
        pushLatency_.record(double(t0 - s.pushTimeNs) * 1e-9 + inBuffer);
    }
    if (recorder_) recorder_->write(out, frames);

    const double took = double(clock_() - t0) * 1e-9;
    const MixerStats& m = mixer_.stats();
    const auto calls = callbacks_.load(std::memory_order_relaxed) + 1;
    callbackSum_ += took;
    callbacks_.store(calls, std::memory_order_relaxed);
    frames_.fetch_add(std::uint64_t(frames), std::memory_order_relaxed);
    if (took > period) overruns_.fetch_add(1, std::memory_order_relaxed);
    reanchors_.store(simClock_.reanchors(), std::memory_order_relaxed);
    corrections_.store(simClock_.corrections(), std::memory_order_relaxed);
    lateShifts_.store(simClock_.lateShifts(), std::memory_order_relaxed);
    started_.store(m.started, std::memory_order_relaxed);
    stolen_.store(m.stolen, std::memory_order_relaxed);
    culled_.store(m.culled, std::memory_order_relaxed);
    ended_.store(m.ended, std::memory_order_relaxed);
    late_.store(m.late + simClock_.late(), std::memory_order_relaxed);
    pendingFull_.store(m.pendingFull, std::memory_order_relaxed);
    hardCuts_.store(m.hardCuts, std::memory_order_relaxed);
    released_.store(m.released, std::memory_order_relaxed);
    limited_.store(m.limitedFrames, std::memory_order_relaxed);
    active_.store(m.active, std::memory_order_relaxed);
    peakActive_.store(m.peakActive, std::memory_order_relaxed);
    cbLast_.store(took, std::memory_order_relaxed);
    cbMean_.store(callbackSum_ / double(calls), std::memory_order_relaxed);
    if (took > cbMax_.load(std::memory_order_relaxed)) cbMax_.store(took, std::memory_order_relaxed);
    period_.store(period, std::memory_order_relaxed);
}

StreamStats AudioStream::stats() const {
    StreamStats s;
    const auto r = std::memory_order_relaxed;
    s.callbacks = callbacks_.load(r);
    s.frames = frames_.load(r);
    s.eventsPushed = pushed_.load(r);
    s.eventsDropped = dropped_.load(r);
    s.underruns = underruns_.load(r);
    s.overruns = overruns_.load(r);
    s.reanchors = reanchors_.load(r);
    s.clockCorrections = corrections_.load(r);
    s.lateShifts = lateShifts_.load(r);
    s.recorderDropped = recorder_ ? recorder_->framesDropped() : 0;
    s.callbackLastSeconds = cbLast_.load(r);
    s.callbackMeanSeconds = cbMean_.load(r);
    s.callbackMaxSeconds = cbMax_.load(r);
    s.bufferPeriodSeconds = period_.load(r);
    s.mixer.started = started_.load(r);
    s.mixer.stolen = stolen_.load(r);
    s.mixer.culled = culled_.load(r);
    s.mixer.ended = ended_.load(r);
    s.mixer.late = late_.load(r);
    s.mixer.pendingFull = pendingFull_.load(r);
    s.mixer.hardCuts = hardCuts_.load(r);
    s.mixer.released = released_.load(r);
    s.mixer.limitedFrames = limited_.load(r);
    s.mixer.active = active_.load(r);
    s.mixer.peakActive = peakActive_.load(r);
    return s;
}

}  // namespace mn::audio
