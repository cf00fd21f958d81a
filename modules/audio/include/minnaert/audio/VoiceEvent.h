#pragma once
// What the simulation tells the audio side: start one voice (a bubble's ring or
// a pop) at a simulation time, at a place. Trivially copyable so it travels
// through mn::SpscRing<VoiceEvent>; the audio module knows nothing about
// bubbles, the bubbles/acoustics side converts its events into these.
//
// Voice shape (van den Doel 2005, ACM TAP 2(1)):
//   p(t) = amplitude * w(phi(t)) * exp(-damping t),
//   dphi/dt = 2 pi frequency (1 + glide * damping * t)
// with w the waveform's table (a sine cycle for the bubble tone).
#include <cstdint>
#include <type_traits>

#include "minnaert/engine/Math.h"

namespace mn::audio {

// Waveform index: 0 is the bubble tone (one resonance cycle, looped); 1..n are
// one-shot pop tables in the WaveBank's order.
inline constexpr std::uint8_t kToneWaveform = 0;

// VoiceEvent::flags.
enum VoiceFlags : std::uint8_t {
    // Not a new voice: at `time`, every voice of `bubbleId` fades out (over
    // stealFadeTime): the bubble burst or was absorbed, so its ring stops.
    kVoiceRelease = 1,
};

struct VoiceEvent {
    double time = 0;             // [s] simulation time of the voice's first sample
    float frequency = 0;         // [Hz] tone: resonance f0; pop: playback pitch (0 = the table's own)
    float damping = 0;           // [1/s] amplitude decay rate d (0 = none)
    float glide = 0;             // [-] van den Doel's xi (about 0.1 for a rising bubble)
    float amplitude = 0;         // [-] peak amplitude at 1 m (before distance and pan)
    Vec3f position{};            // [m] world position of the source
    std::uint32_t bubbleId = 0;  // the bubble the voice belongs to (0: none; a release ends its voices)
    std::uint8_t waveform = kToneWaveform;
    std::uint8_t flags = 0;      // VoiceFlags
    std::uint8_t pad[2]{};
    std::int64_t pushTimeNs = 0;  // steady clock at push (AudioStream::push sets it); latency measurement
    // Steady clock [ns] at which the producer means the event to happen, when that is not its
    // push: a producer that hands over a frame of events at once spreads them over the frame
    // (LiveClock). 0: at its push. The stream places the event `latency` after this moment and
    // measures its latency from it.
    std::int64_t dueTimeNs = 0;
};
static_assert(std::is_trivially_copyable_v<VoiceEvent>);

// The listener (camera) in world coordinates: ears along right = forward x up.
struct Listener {
    Vec3f position{0, 0, 0};
    Vec3f forward{0, 0, -1};
    Vec3f up{0, 1, 0};
};
static_assert(std::is_trivially_copyable_v<Listener>);

}  // namespace mn::audio
