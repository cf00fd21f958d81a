#pragma once
// Acoustic parameters for bubble events: the one place where an event's radius
// and depth go through mn::acoustics::BubbleAcoustics (Minnaert eq. 2.8 at the
// local pressure, damping, glide, amplitude, culling), scaled by the event's
// excitation.
#include <span>

#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/bubbles/BubbleEvent.h"
#include "minnaert/bubbles/Excitation.h"

namespace mn::bubbles {

// Fills frequency, decayRate, glide, amplitude and the kAudible flag of each
// event. With an excitation, the amplitude is A(R) times the event's factor
// (Excitation.h) and a factor 0 leaves it silent. Radii <= 0 or without a
// resonance (surface tension beats the gas) get zeros and are not audible;
// nothing throws.
void fillAcoustics(const acoustics::BubbleAcoustics& acoustics, std::span<BubbleEvent> events,
                   Excitation* excitation = nullptr);

}  // namespace mn::bubbles
