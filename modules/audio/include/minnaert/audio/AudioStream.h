#pragma once
// The hand-off between the simulation and the audio callback, and the
// callback itself.
//
// Threads:
//   simulation thread -- push(VoiceEvent) --> SpscRing<VoiceEvent> --> audio thread
//   main/sim thread   -- setListener()    --> SpscRing<Listener>   --> audio thread
//   audio thread      -- render()         --> Mixer --> device buffer (+ WavRecorder ring)
//   any thread        -- stats(), latency(): relaxed atomics
// The simulation never waits: a full ring drops the event and counts it.
// Events popped late (their sample already rendered) play at once and keep their
// spacing (SimClock::beginBatch); they are counted in stats().mixer.late.
// render() follows the real-time rules: no locks, no allocation, no I/O, a
// bounded amount of work per event (tests prove the first two).
// With a Trace set, render() names its thread's lane "audio" (kAudioTraceLane)
// and records a zone "audio.callback" around each call, with "audio.events"
// (listener, ring -> SimClock -> pending queue) and "audio.mix" (the Mixer)
// inside it; recording a zone is a few stores into a preallocated lane.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>

#include "minnaert/audio/AudioConfig.h"
#include "minnaert/audio/LatencyHistogram.h"
#include "minnaert/audio/Mixer.h"
#include "minnaert/audio/SimClock.h"
#include "minnaert/audio/VoiceEvent.h"
#include "minnaert/engine/Ring.h"

namespace mn {
class Trace;
}

namespace mn::audio {

class WavRecorder;

// The trace lane of whichever thread consumes a stream (callback, offline renderer).
inline constexpr const char* kAudioTraceLane = "audio";

struct StreamStats {
    std::uint64_t callbacks = 0;
    std::uint64_t frames = 0;
    std::uint64_t eventsPushed = 0;
    std::uint64_t eventsDropped = 0;   // ring full at push
    std::uint64_t underruns = 0;       // a callback started more than 1.5 buffer periods after the previous one
    std::uint64_t overruns = 0;        // a callback took longer than its buffer period
    std::uint64_t reanchors = 0;       // sim-time mapping re-established (sim fell behind / jumped)
    std::uint64_t clockCorrections = 0; // anchoring jitter removed (SimClock)
    std::uint64_t lateShifts = 0;      // callbacks whose late events moved the mapping (SimClock::beginBatch)
    std::uint64_t recorderDropped = 0; // frames the recorder could not take
    double callbackLastSeconds = 0, callbackMeanSeconds = 0, callbackMaxSeconds = 0;
    double bufferPeriodSeconds = 0;    // of the last callback
    MixerStats mixer;
};

class AudioStream {
public:
    using Clock = std::int64_t (*)() noexcept;  // nanoseconds, monotonic
    static std::int64_t steadyNow() noexcept;

    AudioStream(const AudioConfig& config, std::shared_ptr<const WaveBank> bank);

    // Simulation thread (the single producer). Stamps pushTimeNs; false when the ring is full.
    bool push(VoiceEvent event);
    std::size_t push(std::span<const VoiceEvent> events);
    // One thread (single producer): the listener used from the next callback on.
    void setListener(const Listener& listener);

    // Audio thread: renders frames of interleaved stereo float. Real-time safe.
    void render(float* out, int frames);

    // Alternative consumer (the OpenAL output) instead of render(): pops raw events.
    std::size_t popEvents(std::span<VoiceEvent> out) { return events_.pop(out); }
    bool popListener(Listener& out);

    StreamStats stats() const;  // any thread
    // Per voice: from the event's due moment (VoiceEvent::dueTimeNs, or its push) to the wall
    // time its first sample is handed to the device (callback start + its offset in the buffer).
    const LatencyHistogram& latency() const { return latency_; }
    LatencyHistogram& latency() { return latency_; }
    // The same from the push (differs from latency() only for events due after their push).
    const LatencyHistogram& pushLatency() const { return pushLatency_; }
    // The stream's clock [ns] (steadyNow unless setClock), the one push() stamps with.
    std::int64_t now() const { return clock_(); }
    const AudioConfig& config() const { return config_; }
    const std::shared_ptr<const WaveBank>& bank() const { return bank_; }

    // Set before the output starts (not thread safe against render()).
    void setRecorder(WavRecorder* recorder) { recorder_ = recorder; }
    void setClock(Clock clock) { clock_ = clock; }
    // The consumer's trace zones go here (nullptr: none); the OpenAL output records into it too.
    void setTrace(Trace* trace) { trace_ = trace; }
    Trace* trace() const { return trace_; }
    // Audio thread / before start only.
    Mixer& mixer() { return mixer_; }
    SimClock& simClock() { return simClock_; }

private:
    AudioConfig config_;
    std::shared_ptr<const WaveBank> bank_;
    SpscRing<VoiceEvent> events_;
    SpscRing<Listener> listeners_;
    Mixer mixer_;
    SimClock simClock_;
    LatencyHistogram latency_, pushLatency_;
    WavRecorder* recorder_ = nullptr;
    Trace* trace_ = nullptr;
    Clock clock_ = &AudioStream::steadyNow;
    Listener listener_{};
    std::unique_ptr<VoiceEvent[]> scratch_;
    std::size_t scratchSize_ = 0;
    std::int64_t lastStartNs_ = 0;
    double callbackSum_ = 0;

    // Producer-side counters (sim thread).
    std::atomic<std::uint64_t> pushed_{0}, dropped_{0};
    // Audio-side mirrors, written at the end of each callback.
    std::atomic<std::uint64_t> callbacks_{0}, frames_{0}, underruns_{0}, overruns_{0}, reanchors_{0},
        corrections_{0}, lateShifts_{0};
    std::atomic<std::uint64_t> started_{0}, stolen_{0}, culled_{0}, ended_{0}, late_{0}, pendingFull_{0}, hardCuts_{0}, released_{0},
        limited_{0};
    std::atomic<std::uint32_t> active_{0}, peakActive_{0};
    std::atomic<double> cbLast_{0}, cbMean_{0}, cbMax_{0}, period_{0};
};

}  // namespace mn::audio
