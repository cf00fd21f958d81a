#include "minnaert/audio/BubbleVoices.h"

#include "minnaert/audio/WaveBank.h"

namespace mn::audio {

BubbleVoiceMapping BubbleVoiceMapping::fromBank(const WaveBank& bank) {
    BubbleVoiceMapping m;
    m.popTables = std::uint8_t(bank.size() > 1 ? bank.size() - 1 : 0);
    return m;
}

bool bubbleRelease(const bubbles::BubbleEvent& e, VoiceEvent& out) {
    const std::uint32_t ended = bubbles::endedBubble(e);
    if (!ended) return false;
    out = VoiceEvent{};
    out.time = e.time;
    out.bubbleId = ended;
    out.flags = kVoiceRelease;
    return true;
}

bool bubbleVoice(const bubbles::BubbleEvent& e, const BubbleVoiceMapping& m, VoiceEvent& out) {
    if (!(e.flags & bubbles::kAudible) || !(e.frequency > 0) || !(e.amplitude > 0)) return false;
    out = VoiceEvent{};
    out.time = e.time;
    out.frequency = e.frequency;
    out.damping = e.decayRate;
    out.glide = e.glide;
    out.amplitude = e.amplitude;
    out.position = e.position;
    out.bubbleId = e.bubbleId;
    out.waveform = kToneWaveform;
    if (e.kind == bubbles::BubbleEventKind::Popped && m.popTables > 0) {
        // A burst: a one-shot pop table at its own pitch (the nearer of the 3 and 5 mm models).
        out.waveform = (double(e.radius) > m.largePopRadius && m.popTables > 1) ? 2 : 1;
        out.frequency = 0;
        out.damping = 0;
        out.glide = 0;
    }
    return true;
}

}  // namespace mn::audio
