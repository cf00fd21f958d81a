#pragma once
// Bubble voices as an engine module: one Phase::Frame system,
//   audio.voices  reads bubbles.events; writes audio.stream
// which maps the frame's bubble events (the bubbles module's, with their acoustics) to
// voices (BubbleVoices.h: a frame's releases first, then its voices) and pushes them into
// an AudioStream's ring: the one hand-off from the simulation to the audio thread.
// Register it after the bubbles module (it reads the world resource "bubbles.pipeline");
// without that resource it adds no system.
//   auto& voices = engine.emplaceModule<mn::audio::VoiceModule>(stream);
// Live output (a device pulls the stream): setLiveClock makes each frame's events due
// from the moment the frame hands them over, at their spacing in simulation time, in the
// stream's time base (LiveClock.h). Offline, the events keep their simulation times (the
// stream's SimClock anchored at 0).
// Built when the bubbles module is (MN_AUDIO_HAS_BUBBLE_VOICES).
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/BubbleVoices.h"
#include "minnaert/audio/LiveClock.h"
#include "minnaert/engine/Module.h"

namespace mn::audio {

class VoiceModule final : public Module {
public:
    explicit VoiceModule(AudioStream& stream);
    const char* name() const override { return "audio.voices"; }
    void registerWith(Registry& registry) override;

    // Live: the clock that makes each frame's events due (null: offline timing). Producer thread.
    void setLiveClock(LiveClock* clock) { live_ = clock; }
    // Muted: releases still go out (voices already sounding stop), new voices do not.
    void setMuted(bool muted) { muted_ = muted; }

    // The system's work, callable without an engine: this frame's events into the stream.
    void push(std::span<const bubbles::BubbleEvent> frameEvents);

    // When each voice of the last push sounds: from its event time until its ring has
    // decayed 60 dB (ln 1000 / damping) or its one-shot table ends [s, simulation time].
    struct VoiceSpan {
        double start = 0, end = 0;
    };
    const std::vector<VoiceSpan>& lastVoiceSpans() const { return spans_; }
    std::uint64_t voicesRequested() const { return requested_; }  // accepted by the ring

private:
    AudioStream& stream_;
    BubbleVoiceMapping mapping_;
    LiveClock* live_ = nullptr;
    bool muted_ = false;
    std::vector<VoiceEvent> events_, releases_;
    std::vector<VoiceSpan> spans_;
    std::uint64_t requested_ = 0;
};

}  // namespace mn::audio
