// Mixer: pitch, decay, glide, clicks, pool, limiter, panning (rendered offline into buffers).
#include <doctest/doctest.h>

#include <numbers>
#include <random>

#include "AudioTestUtil.h"
#include "minnaert/audio/Limiter.h"
#include "minnaert/audio/Mixer.h"
#include "minnaert/audio/WavFileOutput.h"

using namespace mn;
using namespace mn::audio;
using namespace mn::audio::test;

namespace {
std::vector<float> renderOne(const VoiceEvent& e, double seconds, AudioConfig c = testConfig()) {
    return renderOffline(c, std::make_shared<WaveBank>(), std::span<const VoiceEvent>(&e, 1), seconds);
}
}  // namespace

TEST_CASE("audio.mixer: pitch within 0.5 % from 100 Hz to 16 kHz, every interpolation") {
    for (Interpolation mode : {Interpolation::None, Interpolation::Linear, Interpolation::Cubic}) {
        AudioConfig c = testConfig();
        c.interpolation = mode;
        for (float f : {100.0f, 220.0f, 1000.0f, 3300.0f, 8000.0f, 12000.0f, 16000.0f}) {
            const auto out = renderOne(tone(0.0, f, 0.0f, 0.3f), 0.5, c);
            const auto left = channel(out, 0);
            const double measured = zeroCrossingFrequency(left, c.sampleRate, 480, left.size());
            CAPTURE(interpolationName(mode));
            CAPTURE(f);
            CAPTURE(measured);
            CHECK(std::abs(measured - f) / f < 0.005);
        }
    }
}

namespace {
// Relative RMS error [dB] of a voice reading an L-sample sine cycle against the exact sine.
double sineErrorDb(Interpolation mode, int L, float f) {
    AudioConfig c = testConfig();
    c.interpolation = mode;
    c.limiter.enabled = false;
    c.limiter.dcBlock = 0;  // the interpolation alone
    auto bank = std::make_shared<WaveBank>();
    VoiceEvent e = tone(0.0, f, 0.0f, 0.5f);
    e.waveform = bank->add(WaveTable::sineCycle(L));
    const auto out = renderOffline(c, bank, std::span<const VoiceEvent>(&e, 1), 0.25);
    const double g = 0.5 * std::cos(std::numbers::pi / 4);  // amplitude x equal-power pan straight ahead
    double ee = 0, xx = 0;
    // renderOffline starts the event on sample 0; the raised-cosine attack is skipped.
    for (std::size_t n = 2 * std::size_t(c.attackTime * float(c.sampleRate)); 2 * n < out.size(); ++n) {
        const double x = g * std::sin(2 * std::numbers::pi * f * double(n) / c.sampleRate);
        ee += (out[2 * n] - x) * (out[2 * n] - x);
        xx += x * x;
    }
    return 10 * std::log10(ee / xx);
}
}  // namespace

TEST_CASE("audio.mixer: interpolation error against the exact sine follows the analytic orders") {
    // Table step h = 2 pi / L on a unit sine. RMS error relative to the signal, for a
    // uniformly distributed read position:
    //  nearest sample: phase off by U(-h/2, h/2) -> h / sqrt(12);
    //  linear:         y'' f (1 - f) h^2 / 2     -> h^2 / (2 sqrt(30));
    //  cubic (Catmull-Rom, Keys 1981): O(h^3), so each halving of h gains about 18 dB.
    const double pi = std::numbers::pi;
    // Short tables, so that every error stands well above the floor set by the rounding of
    // the fixed-point phase increment (about -110 dB over 0.25 s).
    for (int L : {16, 32, 64}) {
        const double h = 2 * pi / L;
        const double none = sineErrorDb(Interpolation::None, L, 2011.7f);
        const double linear = sineErrorDb(Interpolation::Linear, L, 2011.7f);
        const double cubic = sineErrorDb(Interpolation::Cubic, L, 2011.7f);
        CAPTURE(L);
        CAPTURE(none);
        CAPTURE(linear);
        CAPTURE(cubic);
        CHECK(std::abs(none - 20 * std::log10(h / std::sqrt(12.0))) < 1.5);
        CHECK(std::abs(linear - 20 * std::log10(h * h / (2 * std::sqrt(30.0)))) < 1.5);
        CHECK(cubic < linear - 12);
    }
    const double c16 = sineErrorDb(Interpolation::Cubic, 16, 2011.7f), c32 = sineErrorDb(Interpolation::Cubic, 32, 2011.7f);
    CAPTURE(c16);
    CAPTURE(c32);
    CHECK(c16 - c32 > 15);  // third order: 20 log10(8) = 18 dB per halving of h
    CHECK(c16 - c32 < 21);
}

TEST_CASE("audio.mixer: the phase never drifts (fixed-point position) over 10 s at 16 kHz") {
    const AudioConfig c = testConfig();
    const auto out = renderOne(tone(0.0, 15997.0f, 0.0f, 0.3f), 10.0);
    const auto left = channel(out, 0);
    // Pitch in the last 0.5 s equals the first 0.5 s's.
    const double early = zeroCrossingFrequency(left, c.sampleRate, 480, 24000);
    const double late = zeroCrossingFrequency(left, c.sampleRate, left.size() - 24000, left.size());
    CHECK(std::abs(late - 15997.0) / 15997.0 < 1e-4);
    CHECK(std::abs(late - early) / early < 1e-4);
}

TEST_CASE("audio.mixer: decay rate within 5 % of the requested damping") {
    const AudioConfig c = testConfig();
    for (float d : {5.0f, 40.0f, 300.0f, 1500.0f}) {
        const float f = 2000.0f;
        const auto out = renderOne(tone(0.0, f, d, 0.4f), std::min(1.0, 8.0 / d));
        const auto left = channel(out, 0);
        // For x_n = A r^n sin(w n): x_n^2 - x_(n-1) x_(n+1) = A^2 r^(2n) sin^2 w exactly, so half
        // the slope of its log against time is -d. Least squares after the attack.
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (std::size_t i = 2 * std::size_t(c.sampleRate) / 1000; i + 1 < left.size(); ++i) {
            const double e = double(left[i]) * left[i] - double(left[i - 1]) * left[i + 1];
            if (e < 1e-9) break;
            const double t = double(i) / c.sampleRate, y = 0.5 * std::log(e);
            sx += t; sy += y; sxx += t * t; sxy += t * y;
            ++n;
        }
        REQUIRE(n > 10);
        const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        CAPTURE(d);
        CAPTURE(-slope);
        CHECK(std::abs(-slope - d) / d < 0.05);
    }
}

TEST_CASE("audio.mixer: pitch glide follows dphi/dt = 2 pi f0 (1 + xi d t), not the doubled literal form") {
    const AudioConfig c = testConfig();
    VoiceEvent e = tone(0.0, 1000.0f, 10.0f, 0.4f);
    e.glide = 0.5f;
    const auto out = renderOne(e, 1.0);
    const auto left = channel(out, 0);
    for (double t : {0.2, 0.5, 0.8}) {
        const auto mid = std::size_t(t * c.sampleRate);
        const double measured = zeroCrossingFrequency(left, c.sampleRate, mid - 2400, mid + 2400);
        const double expected = 1000.0 * (1.0 + 0.5 * 10.0 * t);  // integrated phase: instantaneous f
        CAPTURE(t);
        CHECK(std::abs(measured - expected) / expected < 0.005);
    }
}

TEST_CASE("audio.mixer: no click at the attack") {
    AudioConfig c = testConfig();
    const float a = 0.4f, f = 2000.0f;
    const double w = 2.0 * 3.14159265358979 * f / c.sampleRate;
    const double steady = a * w * w;  // largest second difference of the steady sine
    const auto out = renderOne(tone(0.01, f, 0.0f, a), 0.05, c);
    const auto left = channel(out, 0);
    const double g = std::cos(3.14159265358979 / 4);  // centre pan
    const double onset = maxSecondDifference(left, 400, 480 + 2 * 48);
    CHECK(onset < 2.0 * steady * g);
    // The bound can fail: without the raised-cosine attack the same start jumps by a w.
    c.attackTime = 0.0f;
    const auto hard = channel(renderOne(tone(0.01, f, 0.0f, a), 0.05, c), 0);
    CHECK(maxSecondDifference(hard, 400, 480 + 2 * 48) > 2.0 * steady * g);
}

TEST_CASE("audio.mixer: the event starts on its exact sample") {
    const AudioConfig c = testConfig();
    const double t = 0.123457;  // not on a block boundary
    const auto left = channel(renderOne(tone(t, 1000.0f, 0.0f, 0.4f), 0.2), 0);
    const auto s = std::size_t(std::llround(t * c.sampleRate));
    for (std::size_t i = 0; i <= s; ++i) REQUIRE(left[i] == 0.0f);  // phase 0, gate 0 at the start sample
    CHECK(left[s + 1] != 0.0f);
}

TEST_CASE("audio.mixer: a stolen voice fades out without a click") {
    AudioConfig c = testConfig();
    c.voices = 1;
    const float a = 0.3f;
    std::vector<VoiceEvent> ev{tone(0.0, 1000.0f, 1.0f, a), tone(0.1, 1500.0f, 0.0f, a)};
    auto bank = std::make_shared<WaveBank>();
    Mixer mixer(c, bank);
    for (const auto& e : ev) mixer.schedule(e, std::llround(e.time * c.sampleRate));
    std::vector<float> out(2 * 48000 / 5);
    mixer.render(out.data(), 48000 / 5, Listener{});
    CHECK(mixer.stats().stolen == 1);
    CHECK(mixer.stats().started == 2);
    CHECK(mixer.sustainingVoices() == 1);
    const auto left = channel(out, 0);
    const double pi = 3.14159265358979;
    const double w1 = 2 * pi * 1000 / c.sampleRate, w2 = 2 * pi * 1500 / c.sampleRate;
    const double bound = 2.0 * 0.7072 * a * (w1 * w1 + w2 * w2);
    CHECK(maxSecondDifference(left, 4800 - 10, 4800 + 300) < bound);
    // Without the fade (and attack) the same steal would exceed it: a jump of about a w.
    CHECK(0.7072 * a * w1 > bound);
}

TEST_CASE("audio.mixer: pool full steals the quietest, counts stolen, culled and hard cuts") {
    AudioConfig c = testConfig();
    c.voices = 4;
    auto bank = std::make_shared<WaveBank>();
    Mixer mixer(c, bank);
    REQUIRE(mixer.capacity() == 12);  // 4 voices + 8 fade slots
    std::vector<float> out(2 * 2400);
    // 4 quiet voices sound (past their attack), then 26 louder events arrive at once, each
    // louder than the one before.
    for (int i = 0; i < 4; ++i) mixer.schedule(tone(0.0, 400.0f + 10 * i, 0.0f, 0.005f), 0);
    mixer.render(out.data(), 2400, Listener{});
    for (int i = 0; i < 26; ++i) mixer.schedule(tone(0.0, 500.0f + 10 * i, 0.0f, 0.01f * (i + 1)), mixer.position());
    mixer.render(out.data(), 64, Listener{});
    const MixerStats& s = mixer.stats();
    CHECK(s.started == 30);
    CHECK(s.stolen == 26);  // each newcomer steals the quietest sounding voice
    CHECK(s.hardCuts == 18);  // 30 voices through 12 slots in one block
    CHECK(mixer.sustainingVoices() == 4);
    // The 4 original voices are still fading (2 ms fade, 64 frames rendered); the stolen
    // newcomers were still at gate 0 in their attack and ended at once.
    CHECK(mixer.activeVoices() == 8);
    // A quieter newcomer than every sounding voice is culled, not started.
    mixer.schedule(tone(0.0, 440.0f, 0.0f, 0.001f), mixer.position());
    mixer.render(out.data(), 64, Listener{});
    CHECK(mixer.stats().culled == 1);
    CHECK(mixer.stats().started == 30);
    // After the fade the fading voices end and only the 4 loudest remain.
    std::vector<float> more(2 * 4800);
    mixer.render(more.data(), 4800, Listener{});
    CHECK(mixer.activeVoices() == 4);
    // The survivors are the 4 loudest (amplitudes 0.23 .. 0.26, centre pan 0.7071).
    for (int v = 0; v < 4; ++v) CHECK(mixer.voiceLevel(v) > 0.7071f * 0.225f);
}

TEST_CASE("audio.mixer: pending queue full drops and counts") {
    AudioConfig c = testConfig();
    c.pendingCapacity = 8;
    Mixer mixer(c, std::make_shared<WaveBank>());
    int accepted = 0;
    for (int i = 0; i < 20; ++i) accepted += mixer.schedule(tone(1.0, 500, 10, 0.1f), 48000) ? 1 : 0;
    CHECK(accepted == 8);
    CHECK(mixer.stats().pendingFull == 12);
}

TEST_CASE("audio.mixer: hundreds of voices never clip") {
    AudioConfig c = testConfig();
    c.voices = 800;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> freq(100.0f, 8000.0f), when(0.0f, 0.05f);
    std::vector<VoiceEvent> ev;
    for (int i = 0; i < 600; ++i) ev.push_back(tone(when(rng), freq(rng), 5.0f, 1.0f, {0, 0, -0.5f}));
    const auto out = renderOffline(c, std::make_shared<WaveBank>(), ev, 0.5);
    float peak = 0;
    bool finite = true;
    for (float x : out) {
        peak = std::max(peak, std::abs(x));
        finite = finite && std::isfinite(x);
    }
    CHECK(finite);
    CHECK(peak <= c.limiter.ceiling);
    CHECK(peak < 1.0f);
    CHECK(peak > 0.5f * c.limiter.ceiling);  // it is loud, just not clipped
}

TEST_CASE("audio.limiter: transparent below the threshold, bounded above") {
    LimiterConfig lc;
    lc.dcBlock = 0;
    Limiter lim(lc, 48000);
    std::vector<float> s(2 * 1000);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.4f * std::sin(0.05f * float(i));
    auto copy = s;
    lim.process(s.data(), 1000);
    for (std::size_t i = 0; i < s.size(); ++i) REQUIRE(s[i] == doctest::Approx(copy[i]).epsilon(1e-6));
    for (float x : {0.6f, 1.0f, 5.0f, 1e6f, -1e6f}) CHECK(std::abs(lim.softClip(x)) <= lc.ceiling);
    CHECK(lim.softClip(0.9f) < 0.9f);  // the knee bends
    CHECK(lim.softClip(0.9f) > lc.threshold);
    CHECK(lim.softClip(std::nanf("")) == 0.0f);
}

TEST_CASE("audio.limiter: the DC blocker removes an offset and passes a 100 Hz tone") {
    LimiterConfig lc;  // dcBlock 5 Hz
    Limiter lim(lc, 48000);
    const int n = 48000;
    std::vector<float> s(2 * n);
    for (int i = 0; i < n; ++i)
        s[2 * i] = s[2 * i + 1] = 0.1f + 0.3f * float(std::sin(2 * std::numbers::pi * 100.0 * i / 48000));
    lim.process(s.data(), n);
    // the last 0.5 s: mean ~0 (the offset decays as exp(-2 pi 5 t)), the tone's amplitude kept
    double mean = 0, peak = 0;
    for (int i = n / 2; i < n; ++i) {
        mean += s[2 * i];
        peak = std::max(peak, double(std::abs(s[2 * i])));
    }
    mean /= n / 2;
    CHECK(std::abs(mean) < 1e-4);
    // |H(100 Hz)| = 1 / sqrt(1 + (5 / 100)^2) for a first-order high-pass
    CHECK(peak == doctest::Approx(0.3 / std::sqrt(1 + 0.05 * 0.05)).epsilon(2e-3));
}

TEST_CASE("audio.mixer: loud low rings leave no DC offset on the bus") {
    // A tone starting at phase 0 has a mean of about A / omega0: 30 rings of a 100 Hz bubble.
    for (float dc : {0.0f, 5.0f}) {
        AudioConfig c = testConfig();
        c.limiter.dcBlock = dc;
        std::vector<VoiceEvent> ev;
        for (int k = 0; k < 30; ++k) ev.push_back(tone(0.1 * k, 100.0f, 8.0f, 0.3f));
        const auto out = renderOffline(c, std::make_shared<WaveBank>(), ev, 4.0);
        double mean = 0;
        for (std::size_t i = 0; i < out.size(); i += 2) mean += out[i];
        mean /= double(out.size() / 2);
        CAPTURE(dc);
        if (dc > 0) CHECK(std::abs(mean) < 1e-4);
        else CHECK(std::abs(mean) > 1e-3);  // the offset the blocker is there for
    }
}

TEST_CASE("audio.limiter: counts the frames it changed, none below the threshold") {
    LimiterConfig lc;
    Limiter lim(lc, 48000);
    std::vector<float> s(2 * 1000);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.4f * std::sin(0.05f * float(i));
    lim.process(s.data(), 1000);
    CHECK(lim.limitedFrames() == 0);
    // Into the knee only (0.7 > threshold 0.5, below the ceiling: the gain stays 1).
    std::vector<float> knee(2 * 100, 0.0f);
    for (int i = 0; i < 10; ++i) knee[std::size_t(2 * i)] = 0.7f;
    lim.process(knee.data(), 100);
    CHECK(lim.gain() == 1.0f);
    CHECK(lim.limitedFrames() == 10);
    // Disabled: only hard-clipped (or non-finite) frames count.
    lc.enabled = false;
    Limiter off(lc, 48000);
    std::vector<float> hard = {0.9f, -0.9f, 1.5f, 0.0f, 0.2f, -3.0f, std::nanf(""), 0.0f, 0.99f, 0.99f};
    off.process(hard.data(), 5);
    CHECK(off.limitedFrames() == 3);
}

TEST_CASE("audio.mixer: a source on the left is louder on the left; inverse-distance gain") {
    const AudioConfig c = testConfig();
    auto render = [&](Vec3f p) { return renderOne(tone(0.0, 700.0f, 0.0f, 0.2f, p), 0.2); };
    const auto leftSource = render({-3, 0, -3});
    const auto rightSource = render({3, 0, -3});
    const double lL = rms(channel(leftSource, 0), 0, 9600), lR = rms(channel(leftSource, 1), 0, 9600);
    const double rL = rms(channel(rightSource, 0), 0, 9600), rR = rms(channel(rightSource, 1), 0, 9600);
    CHECK(lL > 2.0 * lR);
    CHECK(rR > 2.0 * rL);
    CHECK(lL == doctest::Approx(rR).epsilon(1e-4));  // mirror symmetry
    // Constant power: L^2 + R^2 = (ref / r)^2 a^2 / 2 (sine RMS); r = 3 sqrt 2.
    const double g = 1.0 / (3.0 * std::sqrt(2.0));
    CHECK(std::sqrt(lL * lL + lR * lR) == doctest::Approx(0.2 * g / std::sqrt(2.0)).epsilon(0.01));
    const auto near = render({0, 0, -2}), far = render({0, 0, -4});
    CHECK(rms(channel(near, 0), 0, 9600) / rms(channel(far, 0), 0, 9600) == doctest::Approx(2.0).epsilon(0.01));
}

TEST_CASE("audio.mixer: listener moves ramp the gains without a step") {
    AudioConfig c = testConfig();
    Mixer mixer(c, std::make_shared<WaveBank>());
    mixer.schedule(tone(0.0, 300.0f, 0.0f, 0.3f, {-2, 0, 0}), 0);
    std::vector<float> a(2 * 256), b(2 * 256);
    Listener l;
    mixer.render(a.data(), 256, l);
    l.forward = {0, 0, 1};  // turn around: the source moves from the left ear to the right
    mixer.render(b.data(), 256, l);
    std::vector<float> joined(a);
    joined.insert(joined.end(), b.begin(), b.end());
    const auto left = channel(joined, 0);
    const double w = 2 * 3.14159265 * 300 / 48000;
    CHECK(maxSecondDifference(left, 200, 400) < 2.0 * 0.15 * w * w + 0.3 / 256.0 * w * 4);
    CHECK(rms(channel(b, 1), 192, 256) > 5.0 * rms(channel(b, 0), 192, 256));
}

TEST_CASE("audio.mixer: bad events are culled, never crash") {
    AudioConfig c = testConfig();
    Mixer mixer(c, std::make_shared<WaveBank>());
    VoiceEvent bad = tone(0, 30000.0f, 0, 0.5f);  // above Nyquist
    mixer.schedule(bad, 0);
    bad = tone(0, 440.0f, 0, 0.5f);
    bad.waveform = 200;  // no such table
    mixer.schedule(bad, 0);
    mixer.schedule(tone(0, std::nanf(""), 0, 0.5f), 0);
    mixer.schedule(tone(0, 440.0f, -5.0f, 0.5f), 0);  // negative damping
    mixer.schedule(tone(0, 440.0f, 0, 1e-9f), 0);     // inaudible
    std::vector<float> out(512);
    mixer.render(out.data(), 256, Listener{});
    CHECK(mixer.stats().culled == 5);
    CHECK(mixer.stats().started == 0);
    for (float x : out) CHECK(x == 0.0f);
}

TEST_CASE("audio.offline rendering is deterministic") {
    AudioConfig c = testConfig();
    c.voices = 32;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<VoiceEvent> ev;
    for (int i = 0; i < 300; ++i)
        ev.push_back(tone(u(rng) * 0.5, 200 + 5000 * u(rng), 20 + 200 * u(rng), u(rng), {u(rng) - 0.5f, 0, -1}));
    auto bank = WaveBank::makeDefault(c);
    const auto a = renderOffline(c, bank, ev, 0.6);
    const auto b = renderOffline(c, bank, ev, 0.6);
    CHECK(a == b);
}
