// The sound report's analyzer on signals built here: silence, the EBU Tech 3341
// loudness case, tone bursts after impacts and outside voice spans, pops on and
// off the frame clock, unbalanced channels, DC and clipped samples, and the
// same signal fed in different chunk sizes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "output/SoundReport.h"

using namespace mn::app;

namespace {

constexpr int kRate = 48000;
constexpr double kFrameDt = 1.0 / 30;

// Interleaved stereo of the given length [s], zeros.
std::vector<float> silence(double seconds) {
    return std::vector<float>(2 * std::size_t(std::llround(seconds * kRate)), 0.0f);
}

// A tone burst added to both channels: 3 kHz, 1 ms raised-cosine attack,
// exponential decay 30 /s, starting at t0 [s].
void addBurst(std::vector<float>& lr, double t0, double amplitude) {
    const std::size_t frames = lr.size() / 2;
    const auto first = std::size_t(std::ceil(t0 * kRate));
    for (std::size_t n = first; n < frames; ++n) {
        const double t = double(n) / kRate - t0;
        if (t > 0.7) break;  // e^-21: far below 16 bits
        const double attack = t < 0.001 ? 0.5 * (1 - std::cos(M_PI * t / 0.001)) : 1.0;
        const float v = float(amplitude * attack * std::exp(-30 * t) * std::sin(2 * M_PI * 3000 * t));
        lr[2 * n] += v;
        lr[2 * n + 1] += v;
    }
}

// 1 ms of white noise (uniform in [-0.5, 0.5], both channels) from sample `start`.
void addPop(std::vector<float>& lr, std::size_t start, std::mt19937& rng) {
    const std::size_t len = kRate / 1000;
    for (std::size_t n = start; n < start + len && 2 * n + 1 < lr.size(); ++n)
        for (int c = 0; c < 2; ++c) lr[2 * n + c] += float(double(rng()) / 4294967296.0 - 0.5);
}

SoundFigures analyse(const std::vector<float>& lr, SoundAnalyzer& a) {
    a.addSamples(lr);
    return a.figures();
}

}  // namespace

TEST_CASE("sandbox.sound_report: silence passes, with no loudness, onsets or clicks") {
    SoundAnalyzer a(kRate, kFrameDt);
    const SoundFigures f = analyse(silence(5.0), a);
    CHECK(f.duration == doctest::Approx(5.0));
    CHECK(f.peak == 0);
    CHECK(f.windows == 50);
    CHECK(f.silentWindows == 50);
    CHECK(f.silenceOk);
    CHECK_FALSE(f.loudnessLufs.has_value());
    CHECK(f.onsets.empty());
    CHECK(std::fabs(f.clickRatioDb) < 0.01);
    CHECK(f.clicksOk);
    CHECK(f.ok);

    // The JSON says silence with nulls, not -inf or made-up numbers.
    const nlohmann::json j = a.report();
    CHECK(j["loudness"]["integratedLufs"].is_null());
    CHECK(j["peak"]["dbfs"].is_null());
    CHECK(j["windows"]["silentMaxDbfs"].is_null());
    CHECK(j["windows"]["silenceOk"] == true);
    CHECK(j["onsets"]["count"] == 0);
    CHECK(j["ok"] == true);

    // An analyzer that never got a sample still reports.
    SoundAnalyzer empty(kRate, kFrameDt);
    const nlohmann::json e = empty.report();
    CHECK(e["duration"] == 0.0);
    CHECK(e["ok"] == true);
}

TEST_CASE("sandbox.sound_report: EBU Tech 3341 case 1, 1 kHz stereo at -23 dBFS, reads -23.0 LUFS") {
    const double amplitude = std::pow(10.0, -23.0 / 20);
    std::vector<float> lr = silence(20.0);
    for (std::size_t n = 0; n < lr.size() / 2; ++n)
        lr[2 * n] = lr[2 * n + 1] = float(amplitude * std::sin(2 * M_PI * 1000 * double(n) / kRate));
    SoundAnalyzer a(kRate, kFrameDt);
    const SoundFigures f = analyse(lr, a);
    REQUIRE(f.loudnessLufs.has_value());
    CHECK(std::fabs(*f.loudnessLufs + 23.0) <= 0.1);
    CHECK(std::fabs(f.peakDb + 23.0) <= 0.05);
    CHECK(std::fabs(f.rmsDb - (-23.0 - 10 * std::log10(2.0))) <= 0.05);  // a sine's RMS is 3 dB below its peak
    REQUIRE(f.loudnessRangeLu.has_value());
    CHECK(*f.loudnessRangeLu < 0.1);  // a steady tone has no loudness range
}

TEST_CASE("sandbox.sound_report: a burst after an impact is voiced and heard; an impact with nothing after it is missed") {
    std::vector<float> lr = silence(4.0);
    addBurst(lr, 1.013, 0.5);
    {
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(1.0);
        a.addVoice(1.013, 1.013 + std::log(1000.0) / 30);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.impactsVoiced == 1);
        CHECK(f.impacts[0].voiced);
        REQUIRE(f.onsets.size() == 1);
        CHECK(f.onsets[0] >= 1.013 - SoundAnalyzer::kHop);
        CHECK(f.onsets[0] <= 1.013 + SoundAnalyzer::kHop);
        REQUIRE(f.impacts.size() == 1);
        REQUIRE(f.impacts[0].onset.has_value());
        CHECK(*f.impacts[0].onset - 1.0 < 0.050);
        CHECK(f.impactsHeard == 1);
        CHECK(f.impactsOk);
        const nlohmann::json j = a.report();
        CHECK(j["impacts"]["list"][0]["delay"].get<double>() == doctest::Approx(*f.impacts[0].onset - 1.0));
        // the plink's peak: amplitude 0.5 x the attack-and-decay envelope's largest sine sample
        double peak = 0;
        for (std::size_t i = 0; i < lr.size(); ++i) peak = std::max(peak, double(std::fabs(lr[i])));
        CHECK(peak > 0.45);
        CHECK(f.impacts[0].peakDb == doctest::Approx(20 * std::log10(peak)).epsilon(1e-6));
        CHECK(*f.impactPeakMedianDb == doctest::Approx(f.impacts[0].peakDb));
    }
    {
        // two impacts: the peak of each is its own burst's (300 ms after it), not the other's
        std::vector<float> two = silence(4.0);
        addBurst(two, 1.0, 0.5);
        addBurst(two, 2.5, 0.125);
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(1.0);
        a.addImpact(2.5);
        const SoundFigures f = analyse(two, a);
        REQUIRE(f.impacts.size() == 2);
        CHECK(f.impacts[0].peakDb - f.impacts[1].peakDb == doctest::Approx(12.04).epsilon(0.01));
        CHECK(*f.impactPeakMaxDb == doctest::Approx(f.impacts[0].peakDb));
    }
    {
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(3.0);  // nothing sounds near 3 s, no voice was asked for
        a.addVoice(1.013, 1.013 + std::log(1000.0) / 30);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.impactsHeard == 0);
        CHECK(f.impactsMissed == 1);
        CHECK(f.impactsUnvoiced == 1);
        CHECK_FALSE(f.impactsOk);
        CHECK_FALSE(f.ok);
    }
    {
        // A voice at the impact that the signal does not show (dense sound, or too quiet):
        // voiced, so the impact passes, but not heard.
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(3.0);
        a.addVoice(3.02, 3.1);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.impactsVoiced == 1);
        CHECK(f.impactsHeard == 0);
        CHECK(f.impactsOk);
    }
    {
        // A second impact 20 ms after the first is inside the first's onset (the detector
        // resolves onsets 30 ms apart): heard; one 80 ms after, with nothing new, is not.
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(0.993);
        a.addImpact(1.013);
        a.addImpact(1.073);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.impacts[0].onset.has_value());
        CHECK(f.impacts[1].onset.has_value());
        CHECK_FALSE(f.impacts[2].onset.has_value());
    }
    {
        // A burst at -80 dBFS peak is under the onset threshold (-80 dBFS over a 5 ms hop); one at -60 is not.
        std::vector<float> quiet = silence(2.0);
        addBurst(quiet, 1.013, 1e-3);
        SoundAnalyzer heard(kRate, kFrameDt);
        heard.addImpact(1.0);
        CHECK(analyse(quiet, heard).impactsHeard == 1);
        quiet = silence(2.0);
        addBurst(quiet, 1.013, 1e-4);
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(1.0);
        const SoundFigures f = analyse(quiet, a);
        CHECK(f.onsets.empty());
        CHECK(f.impactsMissed == 1);
    }
    {
        // Midway through a run an impact whose interval is still coming is pending.
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(0.98);
        a.addVoice(0.99, 1.2);
        a.addSamples(silence(1.0));
        SoundFigures f = a.figures();
        CHECK(f.impactsPending == 1);
        CHECK(f.impactsMissed == 0);
        CHECK(f.impactsOk);
        a.addSamples(silence(0.1));
        f = a.figures();
        CHECK(f.impactsPending == 0);
        CHECK(f.impactsMissed == 1);
    }
}

TEST_CASE("sandbox.sound_report: sound outside every voice span fails the silence check") {
    std::vector<float> lr = silence(4.0);
    addBurst(lr, 1.013, 0.5);
    const double ring = std::log(1000.0) / 30;  // 60 dB of the 30 /s decay
    {
        SoundAnalyzer a(kRate, kFrameDt);
        a.addVoice(1.0, 1.013 + ring);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.silentWindows == f.windows - 3);  // [1.0, 1.1) .. [1.2, 1.3)
        CHECK(f.silentMaxDb <= -60);
        CHECK(f.silenceOk);
    }
    {
        // No voice span at all: the same burst is sound nobody asked for.
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        CHECK_FALSE(f.silenceOk);
        REQUIRE(f.silentMaxTime.has_value());
        CHECK(std::fabs(*f.silentMaxTime - 1.013) < 0.1);
    }
    {
        // A second burst at 2.52 s without a voice.
        addBurst(lr, 2.52, 0.5);
        SoundAnalyzer a(kRate, kFrameDt);
        a.addVoice(1.0, 1.013 + ring);
        const SoundFigures f = analyse(lr, a);
        CHECK_FALSE(f.silenceOk);
        CHECK(f.silentMaxDb > -20);
        REQUIRE(f.silentMaxTime.has_value());
        CHECK(std::fabs(*f.silentMaxTime - 2.52) < 0.1);
        CHECK_FALSE(f.ok);
    }
}

TEST_CASE("sandbox.sound_report: pops on the frame clock raise the click ratio, pops spread over frames do not") {
    const double seconds = 20;
    const std::size_t frameSamples = std::size_t(std::llround(kFrameDt * kRate));  // 1600
    const std::size_t frames = std::size_t(seconds / kFrameDt);
    {
        std::vector<float> lr = silence(seconds);
        std::mt19937 rng(1);
        for (std::size_t k = 1; k < frames; ++k) addPop(lr, k * frameSamples, rng);
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        MESSAGE("on the frame clock: ", f.clickRatioDb, " dB");
        CHECK(f.clickRatioDb > 10);
        CHECK_FALSE(f.clicksOk);
        CHECK_FALSE(f.ok);
    }
    {
        std::vector<float> lr = silence(seconds);
        std::mt19937 rng(2), place(3);
        for (std::size_t k = 0; k < frames; ++k) {
            const auto offset = std::size_t(double(place()) / 4294967296.0 * double(frameSamples));
            addPop(lr, k * frameSamples + offset, rng);
        }
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        MESSAGE("spread over the frame: ", f.clickRatioDb, " dB, ", f.clickMeanRatioDb, " dB to the mean");
        CHECK(f.clickRatioDb < 3);
        CHECK(std::fabs(f.clickMeanRatioDb) < 3);
        CHECK(f.clicksOk);
    }
    {
        // The same pops 4 ms after each frame boundary: outside the boundary's +-1 ms
        // window, and that phase is the loudest.
        std::vector<float> lr = silence(seconds);
        std::mt19937 rng(1);
        for (std::size_t k = 1; k < frames; ++k) addPop(lr, k * frameSamples + kRate * 4 / 1000, rng);
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        CHECK(f.clickRatioDb < -10);
        CHECK(f.clicksOk);
    }
    {
        // A few real events that happen to lie 2 ms before a boundary (a fast-decaying
        // 14 kHz ring, whose onset reaches above the cutoff) among others elsewhere: the
        // boundary is not louder than every other phase.
        std::vector<float> lr = silence(seconds);
        auto tick = [&](double t0) {
            for (std::size_t n = std::size_t(t0 * kRate); n < std::size_t((t0 + 0.01) * kRate); ++n) {
                const double t = double(n) / kRate - t0;
                const double att = t < 0.001 ? 0.5 * (1 - std::cos(M_PI * t / 0.001)) : 1.0;
                lr[2 * n] = lr[2 * n + 1] += float(0.2 * att * std::exp(-2900 * t) * std::sin(2 * M_PI * 14000 * t));
            }
        };
        for (int k : {25, 64, 90}) tick(k * kFrameDt - 0.002);
        for (double t : {1.01, 2.345, 4.567, 5.2, 7.77}) tick(t);
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        MESSAGE("ticks near boundaries: ", f.clickRatioDb, " dB, ", f.clickMeanRatioDb, " dB to the mean");
        CHECK(f.clicksOk);
    }
    {
        // A smooth 1 kHz burst (10 ms Hann) centred on every frame boundary has
        // nothing above the cutoff: not a click.
        std::vector<float> lr = silence(seconds);
        const std::size_t half = kRate * 5 / 1000;
        for (std::size_t k = 1; k + 1 < frames; ++k)
            for (std::size_t i = k * frameSamples - half; i < k * frameSamples + half; ++i) {
                const double t = double(i) / kRate - double(k) * kFrameDt;  // in [-5 ms, 5 ms)
                const double w = 0.5 * (1 + std::cos(M_PI * t / 0.005));
                lr[2 * i] = lr[2 * i + 1] = float(0.5 * w * std::sin(2 * M_PI * 1000 * t));
            }
        SoundAnalyzer a(kRate, kFrameDt);
        const SoundFigures f = analyse(lr, a);
        MESSAGE("1 kHz bursts on the frame clock: ", f.clickRatioDb, " dB");
        CHECK(f.rmsDb > -30);
        CHECK(std::fabs(f.clickRatioDb) < 3);
    }
}

TEST_CASE("sandbox.sound_report: balance is the left/right level in dB, left louder positive") {
    const auto sine = [](double left, double right) {
        std::vector<float> lr = silence(2.0);
        for (std::size_t n = 0; n < lr.size() / 2; ++n) {
            const double s = std::sin(2 * M_PI * 1000 * double(n) / kRate);
            lr[2 * n] = float(left * s);
            lr[2 * n + 1] = float(right * s);
        }
        return lr;
    };
    const double minus6 = std::pow(10.0, -6.0 / 20);
    {
        SoundAnalyzer a(kRate, kFrameDt);
        CHECK(analyse(sine(0.5, 0), a).balanceDb > 100);
    }
    {
        SoundAnalyzer a(kRate, kFrameDt);
        CHECK(analyse(sine(0.5, 0.5 * minus6), a).balanceDb == doctest::Approx(6.0).epsilon(0.1 / 6));
    }
    {
        SoundAnalyzer a(kRate, kFrameDt);
        CHECK(analyse(sine(0.5 * minus6, 0.5), a).balanceDb == doctest::Approx(-6.0).epsilon(0.1 / 6));
    }
    {
        SoundAnalyzer a(kRate, kFrameDt);
        CHECK(std::fabs(analyse(sine(0.5, 0.5), a).balanceDb) < 1e-6);
    }
}

TEST_CASE("sandbox.sound_report: DC offset and clipped samples fail the report") {
    const auto dc = [](double offset) {
        std::vector<float> lr = silence(1.0);
        for (float& x : lr) x = float(offset);
        SoundAnalyzer a(kRate, kFrameDt);
        a.addVoice(0.0, 1.0);  // so that only the offset can fail it
        return analyse(lr, a);
    };
    const SoundFigures big = dc(0.01);
    CHECK(big.dcLeft == doctest::Approx(0.01).epsilon(1e-4));
    CHECK(big.dcRight == doctest::Approx(0.01).epsilon(1e-4));
    CHECK(big.dcMaxAbs == doctest::Approx(0.01).epsilon(1e-4));
    CHECK(big.silenceOk);
    CHECK(big.clicksOk);
    CHECK(big.clippedSamples == 0);
    CHECK_FALSE(big.ok);
    CHECK(dc(0.0005).ok);

    std::vector<float> lr = silence(1.0);
    lr[1000] = 1.0f;
    lr[2001] = 1.0f;
    lr[3000] = -1.0f;
    lr[4001] = -1.0f;
    lr[5000] = 1.0f;
    lr[6000] = 0.9999f;  // under 32767/32768: not clipped
    SoundAnalyzer a(kRate, kFrameDt);
    a.addVoice(0.0, 1.0);
    const SoundFigures f = analyse(lr, a);
    CHECK(f.clippedSamples == 5);
    CHECK(f.peak == 1.0);
    CHECK_FALSE(f.ok);
}

TEST_CASE("sandbox.sound_report: chunks of 1, 257 and 48000 frames give the same figures") {
    std::vector<float> lr = silence(3.0);
    addBurst(lr, 0.4, 0.6);
    addBurst(lr, 1.7, 0.2);
    std::mt19937 rng(5);
    for (std::size_t k = 3; k < 80; k += 7) addPop(lr, k * 1600, rng);
    for (std::size_t i = 0; i < lr.size(); i += 2) lr[i] += 0.002f;
    lr[30001] = 1.0f;

    const auto run = [&](std::size_t chunkFloats) {
        SoundAnalyzer a(kRate, kFrameDt);
        a.addImpact(0.39);
        a.addImpact(2.5);
        a.addVoice(0.4, 0.7);
        a.addVoice(1.7, 2.0);
        a.setLimiter(123);
        const std::span<const float> all(lr);
        for (std::size_t i = 0; i < all.size(); i += chunkFloats)
            a.addSamples(all.subspan(i, std::min(chunkFloats, all.size() - i)));
        return a.figures();
    };
    const SoundFigures ref = run(lr.size());
    REQUIRE(ref.onsets.size() >= 2);
    REQUIRE(ref.loudnessLufs.has_value());
    for (std::size_t chunk : {std::size_t(2), std::size_t(2 * 257), std::size_t(2 * 48000), std::size_t(3)}) {
        CAPTURE(chunk);
        const SoundFigures f = run(chunk);
        CHECK(f.frames == ref.frames);
        CHECK(f.peak == ref.peak);
        CHECK(f.clippedSamples == ref.clippedSamples);
        CHECK(f.dcLeft == ref.dcLeft);
        CHECK(f.dcRight == ref.dcRight);
        CHECK(f.rmsDb == ref.rmsDb);
        CHECK(f.balanceDb == ref.balanceDb);
        REQUIRE(f.loudnessLufs.has_value());
        CHECK(*f.loudnessLufs == doctest::Approx(*ref.loudnessLufs).epsilon(1e-9));
        CHECK(f.windows == ref.windows);
        CHECK(f.silentWindows == ref.silentWindows);
        CHECK(f.silentMaxDb == ref.silentMaxDb);
        CHECK(f.onsets == ref.onsets);
        CHECK(f.impactsHeard == ref.impactsHeard);
        CHECK(f.impactsMissed == ref.impactsMissed);
        CHECK(f.clickRatioDb == ref.clickRatioDb);
        CHECK(f.limiterFraction == ref.limiterFraction);
    }
}
