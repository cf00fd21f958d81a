#pragma once
// A bubble event with its acoustic parameters: trivially copyable, so it goes
// through mn::SpscRing<BubbleEvent> to another thread. The bubbles module does
// not know the audio module; the host converts (e.g. to mn::audio::VoiceEvent:
// frequency, damping = decayRate, glide, amplitude, position, time, bubbleId;
// waveform: the tone for created/merged/split, a pop table for popped).
#include <cstdint>
#include <type_traits>

#include "minnaert/engine/Math.h"

namespace mn::bubbles {

enum class BubbleEventKind : std::uint8_t {
    Created = 0,  // a new bubble (resolved: a new trapped component; sub-grid: spawned)
    Merged = 1,   // bubbleId absorbed otherId (otherId ends here, no pop follows for it)
    Split = 2,    // bubbleId broke off otherId (the new fragment's birth)
    Popped = 3,   // bubbleId ended: reached the surface (kAtSurface) or vanished
};

enum BubbleEventFlags : std::uint8_t {
    kSubgrid = 1,    // a sub-grid (unresolved) bubble
    kAtSurface = 2,  // popped at the free surface (otherwise it vanished under water)
    kAudible = 4,    // acoustics says someone hears it (inside 20 Hz-20 kHz, loud enough)
    kInitial = 8,    // Created: there from the first frame (the scene's initial air), not born
    kHandedOver = 16,  // Popped (vanished): the resolved model handed it to the sub-grid one; it lives on
};

struct BubbleEvent {
    double time = 0;              // simulation time [s]: when it happened, inside the frame that saw it
    std::uint32_t bubbleId = 0;   // persistent bubble id (sub-grid ids have the top bit set)
    std::uint32_t otherId = 0;    // Merged: the absorbed bubble; Split: the parent; else 0
    BubbleEventKind kind = BubbleEventKind::Created;
    std::uint8_t flags = 0;       // BubbleEventFlags
    std::uint16_t pad = 0;
    float radius = 0;             // [m] (the configured radius rule)
    float otherRadius = 0;        // [m] Merged: the absorbed bubble's last radius; Split: the parent's
    float depth = 0;              // centre below the free surface [m]
    Vec3f position{};             // [m]
    // Acoustics (filled by fillAcoustics; see minnaert/acoustics/BubbleAcoustics.h):
    float frequency = 0;          // Minnaert f0 at the local pressure [Hz]
    float decayRate = 0;          // amplitude decay d [1/s]
    float glide = 0;              // van den Doel's xi [-]: dphi/dt = 2 pi f0 (1 + xi d t)
    float amplitude = 0;          // relative amplitude [-]
};
static_assert(std::is_trivially_copyable_v<BubbleEvent>);

const char* kindName(BubbleEventKind kind);

// The bubble whose ring this event ends (0: none): a bubble that burst at the
// surface stops breathing, so does a resolved one that vanished without being
// handed over (its void opened and the air escaped: it burst where a wave
// reached it), and one absorbed by a merge. One handed over to the sub-grid
// model lives on, and a sub-grid bubble at the end of its lifetime dissolves:
// their rings decay on.
inline std::uint32_t endedBubble(const BubbleEvent& e) {
    if (e.kind == BubbleEventKind::Merged) return e.otherId;
    if (e.kind != BubbleEventKind::Popped) return 0;
    if (e.flags & kAtSurface) return e.bubbleId;
    return (e.flags & (kSubgrid | kHandedOver)) ? 0 : e.bubbleId;
}

}  // namespace mn::bubbles
