// The bubble-to-voice mapping (BubbleVoices.h): which events give a voice, a
// release, or nothing, and which waveform a pop takes; the frame system
// audio.voices (VoiceModule.h) that pushes them into the audio stream's ring.
#include <doctest/doctest.h>

#if MN_AUDIO_HAS_BUBBLE_VOICES
#include <vector>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/BubbleVoices.h"
#include "minnaert/audio/VoiceModule.h"
#include "minnaert/audio/WaveBank.h"
#include "minnaert/bubbles/BubblesModule.h"
#include "minnaert/engine/Engine.h"

using namespace mn;
using namespace mn::audio;
using bubbles::BubbleEvent;
using bubbles::BubbleEventKind;

namespace {
BubbleEvent audible(BubbleEventKind kind, float radius) {
    BubbleEvent e;
    e.time = 0.25;
    e.kind = kind;
    e.bubbleId = 11;
    e.radius = radius;
    e.position = {0.1f, 0.2f, 0.3f};
    e.frequency = 3.26f / radius;  // Minnaert's f0 r ~ 3.26 m/s in water at 1 atm
    e.decayRate = 40;
    e.glide = 0.1f;
    e.amplitude = 0.2f;
    e.flags = bubbles::kAudible;
    return e;
}
}  // namespace

TEST_CASE("bubble voices: a created bubble rings its Minnaert tone; an inaudible one is silent") {
    const BubbleVoiceMapping m{.popTables = 2};
    VoiceEvent v;
    const BubbleEvent e = audible(BubbleEventKind::Created, 0.001f);
    REQUIRE(bubbleVoice(e, m, v));
    CHECK(v.waveform == kToneWaveform);
    CHECK(v.frequency == doctest::Approx(3260));
    CHECK(v.damping == 40);
    CHECK(v.glide == doctest::Approx(0.1));
    CHECK(v.bubbleId == 11);
    CHECK(v.time == 0.25);
    CHECK(v.position.z == 0.3f);
    CHECK_FALSE(bubbleRelease(e, v));  // a birth ends nothing
    BubbleEvent quiet = e;
    quiet.flags = 0;
    CHECK_FALSE(bubbleVoice(quiet, m, v));
    BubbleEvent silent = e;
    silent.amplitude = 0;
    CHECK_FALSE(bubbleVoice(silent, m, v));
}

TEST_CASE("bubble voices: a pop takes the nearer pop model (3 or 5 mm) and releases its ring") {
    const BubbleVoiceMapping m{.popTables = 2};
    VoiceEvent v;
    BubbleEvent small = audible(BubbleEventKind::Popped, 0.003f);
    small.flags |= bubbles::kAtSurface;
    REQUIRE(bubbleVoice(small, m, v));
    CHECK(v.waveform == 1);
    CHECK(v.frequency == 0);  // the table's own pitch
    CHECK(v.damping == 0);
    REQUIRE(bubbleRelease(small, v));
    CHECK(v.flags == kVoiceRelease);
    CHECK(v.bubbleId == 11);
    BubbleEvent large = audible(BubbleEventKind::Popped, 0.0045f);
    REQUIRE(bubbleVoice(large, m, v));
    CHECK(v.waveform == 2);
    // Only one pop table: every pop takes it; none: a pop rings the tone.
    REQUIRE(bubbleVoice(large, BubbleVoiceMapping{.popTables = 1}, v));
    CHECK(v.waveform == 1);
    REQUIRE(bubbleVoice(large, BubbleVoiceMapping{.popTables = 0}, v));
    CHECK(v.waveform == kToneWaveform);
    CHECK(v.frequency > 0);
}

TEST_CASE("bubble voices: merges release the absorbed bubble; a hand-over to the sub-grid model releases nothing") {
    VoiceEvent v;
    BubbleEvent merge = audible(BubbleEventKind::Merged, 0.002f);
    merge.otherId = 12;
    REQUIRE(bubbleRelease(merge, v));
    CHECK(v.bubbleId == 12);
    BubbleEvent handed = audible(BubbleEventKind::Popped, 0.002f);
    handed.flags = bubbles::kHandedOver;
    CHECK_FALSE(bubbleRelease(handed, v));
    BubbleEvent vanished = handed;
    vanished.flags = 0;  // vanished under water without a hand-over: its air escaped
    CHECK(bubbleRelease(vanished, v));
}

TEST_CASE("audio.voices: the engine's frame system pushes a bubble's voice, then its release, into the stream") {
    SerialJobSystem jobs;
    Engine engine(jobs);
    const float dx = 0.01f;
    bubbles::BubblesConfig c;
    bubbles::applySpacing(c, dx);
    auto& bubbleModule = engine.emplaceModule<bubbles::BubblesModule>(c);
    AudioConfig ac;
    AudioStream stream(ac, WaveBank::makeDefault(ac));
    auto& voices = engine.emplaceModule<VoiceModule>(stream);
    engine.build();
    CHECK(engine.frameGraph().hasEdge("bubbles.emit", "audio.voices"));
    // A pool on a lattice of spacing dx with a ball of air (radius 2 cm) inside it.
    Table& t = engine.world().table("particles");
    std::vector<Vec3f> x;
    std::vector<std::uint8_t> phase;
    const Vec3f centre{0.1f, 0.1f, 0.1f};
    for (int k = 0; k < 20; ++k)
        for (int j = 0; j < 25; ++j)
            for (int i = 0; i < 20; ++i) {
                const Vec3f q{(i + 0.5f) * dx, (j + 0.5f) * dx, (k + 0.5f) * dx};
                x.push_back(q);
                phase.push_back(lengthSquared(q - centre) <= 0.02f * 0.02f ? 1 : 0);
            }
    t.add(x.size());
    auto pos = t.column<Vec3f>("position");
    auto ph = t.column<std::uint8_t>("phase");
    for (std::size_t i = 0; i < x.size(); ++i) pos[i] = x[i];
    engine.frame(1.0 / 60);  // all liquid; then the air appears (not the scene's initial air: it rings)
    for (std::size_t i = 0; i < x.size(); ++i) ph[i] = phase[i];
    engine.frame(1.0 / 60);
    const auto& events = bubbleModule.pipeline().frameEvents();
    REQUIRE(events.size() == 1);
    REQUIRE(events[0].kind == bubbles::BubbleEventKind::Created);
    REQUIRE((events[0].flags & bubbles::kAudible) != 0);
    std::vector<VoiceEvent> got(8);
    got.resize(stream.popEvents(got));
    REQUIRE(got.size() == 1);
    CHECK(got[0].bubbleId == events[0].bubbleId);
    CHECK(got[0].frequency == doctest::Approx(events[0].frequency));
    CHECK(got[0].time == doctest::Approx(events[0].time));
    CHECK(voices.voicesRequested() == 1);
    REQUIRE(voices.lastVoiceSpans().size() == 1);
    // The air escapes: the bubble pops, and its ring is released first.
    for (std::size_t k = 0; k < t.size();)
        if (ph[k] == 1) t.removeRow(k);
        else ++k;
    engine.frame(1.0 / 60);
    REQUIRE(bubbleModule.pipeline().frameEvents().size() == 1);
    got.assign(8, VoiceEvent{});
    got.resize(stream.popEvents(got));
    REQUIRE(!got.empty());
    CHECK(got[0].flags == kVoiceRelease);
    CHECK(got[0].bubbleId == bubbleModule.pipeline().frameEvents()[0].bubbleId);
    // Muted: the release still goes out, no new voice.
    voices.setMuted(true);
    voices.push(std::span<const bubbles::BubbleEvent>(events.data(), 0));
    CHECK(voices.lastVoiceSpans().empty());
}
#endif
