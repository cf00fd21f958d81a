#pragma once
// The bubble-to-voice mapping: a bubbles::BubbleEvent (with its acoustics,
// bubbles::fillAcoustics) becomes at most two VoiceEvents, a release of the
// bubble it ends and its own voice. Built when the bubbles module is.
//   created / merged / split, audible: the bubble tone (waveform 0) at the
//     event's Minnaert frequency, decay and glide (van den Doel 2005);
//   popped, audible: a one-shot pop table at its own pitch; the modelled pops
//     are of 3 and 5 mm bubbles, so radius > largePopRadius takes the second;
//   any event that ends a bubble (bubbles::endedBubble): first a release of
//     that bubble's voices (kVoiceRelease), so its ring stops.
// A producer pushes a frame's releases before its voices (a pop that ends a
// bubble and starts its own pop voice at the same time must stop the ring
// first). Pure functions: no allocation, callable on any thread.
#include <cstdint>

#include "minnaert/audio/VoiceEvent.h"
#include "minnaert/bubbles/BubbleEvent.h"

namespace mn::audio {

class WaveBank;

struct BubbleVoiceMapping {
    std::uint8_t popTables = 0;     // one-shot pop tables after the tone (WaveBank::size() - 1)
    double largePopRadius = 0.004;  // [m] between the 3 and 5 mm pop models
    static BubbleVoiceMapping fromBank(const WaveBank& bank);
};

// The release this event asks for (returns false when it ends no bubble).
bool bubbleRelease(const bubbles::BubbleEvent& e, VoiceEvent& out);
// The voice this event asks for (returns false when it is not audible, or has no
// frequency or amplitude).
bool bubbleVoice(const bubbles::BubbleEvent& e, const BubbleVoiceMapping& m, VoiceEvent& out);

}  // namespace mn::audio
