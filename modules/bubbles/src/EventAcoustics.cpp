#include "minnaert/bubbles/EventAcoustics.h"

#include <algorithm>
#include <stdexcept>

namespace mn::bubbles {

namespace {
void fill(const acoustics::BubbleAcoustics& ac, BubbleEvent& e, float drive) {
    e.flags &= std::uint8_t(~kAudible);
    e.frequency = e.decayRate = e.glide = e.amplitude = 0;
    if (!(e.radius > 0)) return;
    try {
        const acoustics::AcousticParameters a = ac.evaluate(e.radius, e.depth);
        e.frequency = float(a.frequency);
        e.decayRate = float(a.decayRate);
        e.glide = float(a.glide);
        e.amplitude = float(a.amplitude) * drive;
        if (ac.config().maxAmplitude > 0) e.amplitude = std::min(e.amplitude, float(ac.config().maxAmplitude));
        if (a.audible && e.amplitude >= ac.config().minAmplitude) e.flags |= kAudible;
    } catch (const std::invalid_argument&) {
        // no resonance for this radius: silent
    }
}
}  // namespace

void fillAcoustics(const acoustics::BubbleAcoustics& ac, std::span<BubbleEvent> events, Excitation* excitation) {
    if (!excitation) {
        for (BubbleEvent& e : events) fill(ac, e, 1.0f);
        return;
    }
    // A frame's pops first: a bubble found again where one popped in the same frame
    // is the same air (Excitation.h); ids that pop have no other event in that frame.
    for (BubbleEvent& e : events)
        if (e.kind == BubbleEventKind::Popped) fill(ac, e, excitation->factor(e));
    for (BubbleEvent& e : events)
        if (e.kind != BubbleEventKind::Popped) fill(ac, e, excitation->factor(e));
}

}  // namespace mn::bubbles
