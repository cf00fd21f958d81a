#pragma once
// The voice pool and mixer: renders N frames of interleaved stereo from
// scheduled voice events for a listener. Single-threaded and deterministic, so
// tests and offline rendering use it directly; AudioStream wraps it for the
// audio callback.
//
// Design (miniaudio's per-voice pipeline; Box2D's hot/cold split):
//  - voices are a structure of arrays, dense in [0, active): swap-remove on end;
//  - per voice the pipeline is fixed: wave-table read with a 32-bit fixed-point
//    position (integer + fraction; a loop's cycle is exactly 2^32, so the pitch
//    never drifts and the phase wraps by itself), interpolated as the config says
//    (nearest, linear or cubic: one contiguous 4/8/16-byte record per table
//    sample, so a lane reads one record) -> damping
//    envelope exp(-d t) -> raised-cosine attack / steal fade -> pan + distance
//    gain, mixed with += into planar left/right buses (interleaved once per
//    block, after all voices). The time loop runs in 8-sample lanes
//    (position, envelope and glide per lane) that the compiler vectorises;
//  - pitch glide (van den Doel 2005): the phase increment grows linearly,
//    dphi/dt = 2 pi f0 (1 + xi d t), integrated exactly in the fixed-point
//    position (never sin(2 pi f0 (1 + xi d t) t), which doubles the glide);
//  - the pool has config.voices sounding voices plus fade slots: a new event
//    takes a free voice, or steals the quietest (if quieter than the newcomer)
//    which then fades out over stealFadeTime in a fade slot;
//  - events wait in a fixed-capacity min-heap until their start sample and
//    start sample-exactly inside a block; a release event (kVoiceRelease) fades
//    out the voices of its bubble from the start of its block (a scan of the
//    sounding voices: bounded work per event).
// Rejected: a complex-rotation oscillator per voice (faster, but no wave table
// for pops), and splitting blocks at every event start (slower at 4k voices).
//
// Thread safety: none; one thread owns a Mixer. render() and schedule() never
// allocate, lock or do I/O.
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "minnaert/audio/AudioConfig.h"
#include "minnaert/audio/Limiter.h"
#include "minnaert/audio/VoiceEvent.h"
#include "minnaert/audio/WaveBank.h"

namespace mn::audio {

struct MixerStats {
    std::uint64_t started = 0;      // voices started
    std::uint64_t stolen = 0;       // voices faded out early to make room
    std::uint64_t culled = 0;       // events not started: inaudible, above Nyquist, bad waveform, pool full of louder voices
    std::uint64_t ended = 0;        // voices that decayed, finished or faded out
    std::uint64_t late = 0;         // events whose start sample had passed (started at the block start)
    std::uint64_t pendingFull = 0;  // events dropped because the pending queue was full
    std::uint64_t hardCuts = 0;     // fading voices cut short (every fade slot busy)
    std::uint64_t released = 0;     // voices faded out by a release event (their bubble ended)
    std::uint64_t limitedFrames = 0;  // output frames the limiter changed (Limiter::limitedFrames)
    std::uint32_t active = 0;       // voices sounding now, fading ones included
    std::uint32_t peakActive = 0;
};

// A voice that started during the last render(): for latency measurement.
struct VoiceStart {
    std::int64_t pushTimeNs = 0;
    std::int64_t sample = 0;  // absolute output sample of its first sample
    std::int64_t dueTimeNs = 0;  // VoiceEvent::dueTimeNs
};

class Mixer {
public:
    static constexpr int kBlock = 256;  // frames rendered per inner block
    static constexpr int kLanes = 8;

    Mixer(const AudioConfig& config, std::shared_ptr<const WaveBank> bank);

    // Queue an event to start at absolute output sample startSample. Returns
    // false (and counts pendingFull) when the pending queue is full.
    bool schedule(const VoiceEvent& event, std::int64_t startSample);

    // Renders frames of interleaved stereo (overwrites out[0, 2 frames)), from
    // position() on, then advances position().
    void render(float* out, int frames, const Listener& listener);

    std::int64_t position() const { return position_; }
    const MixerStats& stats() const { return stats_; }
    int activeVoices() const { return count_; }
    int sustainingVoices() const { return sustaining_; }
    int capacity() const { return capacity_; }
    std::size_t pending() const { return pendingSize_; }
    std::span<const VoiceStart> startsInLastRender() const { return {starts_.data(), startCount_}; }
    const Limiter& limiter() const { return limiter_; }
    // Loudest voice level at the listener (amplitude x envelope x gain), for tests.
    float voiceLevel(int i) const;

private:
    struct Pending {
        std::int64_t start;
        std::uint64_t seq;
        VoiceEvent event;
    };
    void startDue(std::int64_t blockEnd, const Listener& listener);
    void startVoice(const VoiceEvent& e, int frameOffset, const Listener& listener);
    template <Interpolation I>
    void renderVoice(int v, int frames, float* busL, float* busR, bool ramp);
    template <Interpolation I>
    void renderVoices(int frames, bool moved, int before);
    void retire();
    void moveVoice(int from, int to);
    void beginRelease(int v);
    float level(int v) const;

    AudioConfig config_;
    std::shared_ptr<const WaveBank> bank_;
    Limiter limiter_;
    int capacity_ = 0, count_ = 0, sustaining_ = 0;
    std::int64_t position_ = 0;
    MixerStats stats_;

    // Gate table: [0, attack] raised-cosine rise (value 1 at attack), then
    // [attack + 1, attack + 1 + fade] raised-cosine fall to 0.
    std::vector<float> gate_;
    int attackEnd_ = 0, releaseEnd_ = 0, fadeLength_ = 1;

    // Voices, structure of arrays (hot first).
    std::vector<std::uint32_t> pos_, inc_;   // fixed-point table position / per-sample step (integer + fraction)
    std::vector<std::uint32_t> incGlide_;    // per-sample change of inc_ (pitch glide, >= 0)
    std::vector<float> env_, decay_;         // envelope exp(-d t) and its per-sample factor exp(-d / sr)
    std::vector<float> gainL_, gainR_;       // amplitude x distance x pan
    std::vector<float> nextL_, nextR_;       // gains after a listener move (ramped over one block)
    std::vector<std::uint32_t> shift_, limit_;  // fraction bits; index clamp (one-shot end: guard zeros)
    std::vector<float> fracScale_;              // 2^-shift
    std::vector<const float*> table_;        // into records_ of its waveform
    // Per waveform, one record per table sample i in [0, length]: none -> y[i];
    // linear -> (y[i], y[i+1] - y[i]); cubic -> Catmull-Rom coefficients (c0..c3).
    std::vector<std::vector<float>> records_;
    std::vector<std::int32_t> gateIdx_, gateStop_, offset_;
    std::vector<std::uint8_t> releasing_, oneShotEnd_;
    std::vector<std::uint32_t> tableLength_;
    std::vector<float> amp_;
    std::vector<Vec3f> where_;
    std::vector<std::uint32_t> bubble_;      // the voice's bubble (release events)

    std::vector<Pending> heap_;
    std::size_t pendingSize_ = 0;
    std::uint64_t seq_ = 0;
    std::vector<std::pair<float, int>> stealHeap_;  // (level, voice) of sounding voices, min-heap
    bool stealHeapValid_ = false;
    std::vector<VoiceStart> starts_;
    std::size_t startCount_ = 0;
    std::vector<float> mono_, busL_, busR_, bus_;
    Listener listener_{};
    bool listenerSet_ = false;
};

}  // namespace mn::audio
