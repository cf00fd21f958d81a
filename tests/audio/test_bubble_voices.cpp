// The bubble-to-voice mapping (BubbleVoices.h): which events give a voice, a
// release, or nothing, and which waveform a pop takes.
#include <doctest/doctest.h>

#if MN_AUDIO_HAS_BUBBLE_VOICES
#include "minnaert/audio/BubbleVoices.h"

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
#endif
