// Sound accuracy against cost:
//  - the audio module's wave-table oscillator (mn::audio::Mixer reading a
//    WaveTable::sineCycle of a given length with each interpolation it offers:
//    nearest sample, linear, 4-point cubic) against the exactly computed damped
//    sinusoid p(t) = A sin(phi(t)) exp(-d t), dphi/dt = 2 pi f (1 + xi d t)
//    (van den Doel 2005), error in dB against cost per voice (frequencies off
//    any ratio of the sample rate, so the error is not aliased into a gain);
//  - the bubbles module's two radius rules (volume-equivalent sphere, thesis
//    4.2.2 largest distance, exact or 13-direction estimate) against lattice
//    spheres of air particles of known radius, error against clustering time.
#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "Sections.h"

#if MN_SWEEP_HAVE_AUDIO
#include "minnaert/audio/Mixer.h"
#endif
#if MN_SWEEP_HAVE_BUBBLES
#include "minnaert/bubbles/BubbleClusterer.h"
#endif

namespace mn::bench {

using Clock = std::chrono::steady_clock;

#if MN_SWEEP_HAVE_AUDIO
double mixerNsPerVoiceSample(const std::string& interpolation, int tableLength, bool quick) {
    using namespace mn::audio;
    Interpolation mode = Interpolation::Linear;
    if (!interpolationFromName(interpolation, mode))
        throw std::invalid_argument("mixerNsPerVoiceSample: unknown interpolation '" + interpolation + "'");
    auto bank = std::make_shared<WaveBank>();
    const std::uint8_t wf = bank->add(WaveTable::sineCycle(tableLength));
    AudioConfig cfg;
    cfg.sampleRate = 48000;
    cfg.interpolation = mode;
    cfg.limiter.enabled = false;
    cfg.limiter.dcBlock = 0.0f;
    cfg.attackTime = 0.001f;
    cfg.cullLevel = 1e-9f;
    const int sr = cfg.sampleRate;
    Listener listener;  // at the origin looking down -z
    // Many voices at once, one or two seconds of audio.
    const int voices = quick ? 64 : 1024;
    cfg.voices = voices;
    Mixer mixer(cfg, bank);
    for (int v = 0; v < voices; ++v) {
        VoiceEvent e;
        e.frequency = 200.0f + 7800.0f * float(v) / float(voices);
        e.damping = 2.0f;
        e.amplitude = 1e-3f;
        e.position = {0, 0, -1};
        e.waveform = wf;
        mixer.schedule(e, 0);
    }
    std::vector<float> out(2 * Mixer::kBlock);
    const int seconds = quick ? 1 : 2;
    mixer.render(out.data(), Mixer::kBlock, listener);  // start them
    // Batches of 8 blocks; the fastest batch is the cost (the machine is shared,
    // and the fastest batch is the one least disturbed by other processes).
    const int batches = seconds * sr / (8 * Mixer::kBlock);
    double best = INFINITY;
    for (int b = 0; b < batches; ++b) {
        const Clock::time_point t0 = Clock::now();
        for (int k = 0; k < 8; ++k) mixer.render(out.data(), Mixer::kBlock, listener);
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return 1e9 * best / (double(voices) * 8 * Mixer::kBlock);
}
#else
double mixerNsPerVoiceSample(const std::string&, int, bool) { return NAN; }
#endif

CsvTable runOscillatorAccuracy(const SweepOptions& o) {
    CsvTable t({"interpolation", "table_length", "frequency_hz", "damping_per_s", "glide", "error_db",
                "ns_per_voice_sample", "voices_per_core_realtime"});
#if MN_SWEEP_HAVE_AUDIO
    using namespace mn::audio;
    const std::vector<int> lengths = o.quick ? std::vector<int>{16, 2048}
                                             : std::vector<int>{16, 32, 64, 128, 256, 512, 1024, 2048, 8192, 65536};
    struct Tone {
        float f, d, xi;
    };
    const std::vector<Tone> tones = {{443.3f, 30.0f, 0.0f}, {2011.7f, 120.0f, 0.0f}, {8123.4f, 400.0f, 0.0f}, {2011.7f, 120.0f, 0.1f}};
    const int sr = 48000;
    for (const Interpolation mode : {Interpolation::None, Interpolation::Linear, Interpolation::Cubic})
    for (int L : lengths) {
        auto bank = std::make_shared<WaveBank>();
        const std::uint8_t wf = bank->add(WaveTable::sineCycle(L));
        AudioConfig cfg;
        cfg.sampleRate = sr;
        cfg.interpolation = mode;
        cfg.limiter.enabled = false;
        // The oscillator alone: the output's 5 Hz DC blocker (a one-pole high-pass) would
        // shift a 2 kHz tone's phase by 5/2000 rad, an error floor of -52 dB.
        cfg.limiter.dcBlock = 0.0f;
        cfg.attackTime = 0.001f;
        cfg.cullLevel = 1e-9f;
        Listener listener;  // at the origin looking down -z
        // Cost: many voices at once (mixerNsPerVoiceSample).
        const double nsPerVoiceSample = mixerNsPerVoiceSample(interpolationName(mode), L, o.quick);
        // Accuracy: one voice at a time against the exact signal.
        for (const Tone& tone : tones) {
            cfg.voices = 4;
            Mixer mixer(cfg, bank);
            VoiceEvent e;
            e.frequency = tone.f;
            e.damping = tone.d;
            e.glide = tone.xi;
            e.amplitude = 0.5f;
            e.position = {0, 0, -1};  // straight ahead, 1 m: equal gain in both ears
            e.waveform = wf;
            mixer.schedule(e, 0);
            const int frames = int(std::min(0.5, 6.9 / tone.d) * sr);  // until exp(-d t) ~ 1e-3
            std::vector<float> out(2 * std::size_t(frames));
            for (int done = 0; done < frames;) {
                const int n = std::min(Mixer::kBlock, frames - done);
                mixer.render(out.data() + 2 * done, n, listener);
                done += n;
            }
            // Exact damped sinusoid, phase integrated exactly: phi = 2 pi f (t + xi d t^2 / 2).
            const int skip = int(2.0 * cfg.attackTime * sr);  // the raised-cosine attack is intended
            double xx = 0, xy = 0;
            std::vector<double> exact(static_cast<std::size_t>(frames));
            for (int n = 0; n < frames; ++n) {
                const double tt = double(n) / sr;
                const double phi = 2 * std::numbers::pi * tone.f * (tt + 0.5 * tone.xi * tone.d * tt * tt);
                exact[std::size_t(n)] = std::sin(phi) * std::exp(-double(tone.d) * tt);
                if (n < skip) continue;
                xx += exact[std::size_t(n)] * exact[std::size_t(n)];
                xy += exact[std::size_t(n)] * out[2 * std::size_t(n)];
            }
            // Amplitude x equal-power pan gain straight ahead at the reference distance
            // (cos(pi/4), Spatial.h): known exactly, so amplitude errors count too.
            (void)xy;
            const double g = double(e.amplitude) * std::cos(std::numbers::pi / 4.0);
            double ee = 0;
            for (int n = skip; n < frames; ++n) {
                const double d = out[2 * std::size_t(n)] - g * exact[std::size_t(n)];
                ee += d * d;
            }
            const double db = 10.0 * std::log10(std::max(ee, 1e-300) / (g * g * xx));
            t.addRow({std::string(interpolationName(mode)), double(L), double(tone.f), double(tone.d), double(tone.xi), db,
                      nsPerVoiceSample, 1e9 / (nsPerVoiceSample * sr)});
            if (o.log) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "  oscillator %-6s L=%-6d f=%-6g error %7.1f dB, %.2f ns/voice-sample",
                              interpolationName(mode), L, double(tone.f), db, nsPerVoiceSample);
                o.log(buf);
            }
        }
    }
#else
    (void)o;
#endif
    return t;
}

CsvTable runRadiusAccuracy(const SweepOptions& o) {
    CsvTable t({"rule", "radius_over_spacing", "particles", "true_radius", "estimated_radius", "relative_error",
                "cluster_us"});
#if MN_SWEEP_HAVE_BUBBLES
    using namespace mn::bubbles;
    const float s = 0.01f;
    const std::vector<double> radii = o.quick ? std::vector<double>{2, 4}
                                              : std::vector<double>{1.5, 2, 3, 4, 6, 8, 12};
    for (double rs : radii) {
        const float R = float(rs) * s;
        std::vector<Vec3f> pos;
        const int n = int(std::ceil(rs)) + 1;
        for (int k = -n; k <= n; ++k)
            for (int j = -n; j <= n; ++j)
                for (int i = -n; i <= n; ++i) {
                    // lattice offset by s/2: a sphere not centred on a particle
                    const Vec3f p{(float(i) + 0.5f) * s, (float(j) + 0.5f) * s, (float(k) + 0.5f) * s};
                    if (lengthSquared(p) <= R * R) pos.push_back(p);
                }
        const std::vector<std::uint8_t> phase(pos.size(), 1);
        SerialJobSystem jobs;
        // Two clusterings: the 13-direction diameter estimate (exactDiameterLimit 2)
        // and the exact O(n^2) farthest pair. The volume radius is computed in the
        // same pass either way (its own cost is one cube root per bubble), so it
        // is charged the cheaper clustering's time. Time: best of the repetitions.
        for (const bool exact : {false, true}) {
            ClusterConfig cc;
            cc.cellSize = 2 * s;
            cc.airParticleVolume = s * s * s;
            cc.criterion = TrappedCriterion::All;
            cc.exactDiameterLimit = exact ? (1 << 30) : 2;
            BubbleClusterer clusterer(cc);
            ClusterInput in{pos, phase, {}, {}};
            const int reps = o.quick ? 3 : (pos.size() > 2000 && exact ? 3 : 15);
            const BubbleSet* set = nullptr;
            double best = INFINITY;
            for (int r = 0; r < reps; ++r) {
                const Clock::time_point t0 = Clock::now();
                set = &clusterer.cluster(jobs, in);
                best = std::min(best, 1e6 * std::chrono::duration<double>(Clock::now() - t0).count());
            }
            if (set->bubbles.size() != 1) continue;  // a known sphere is one bubble
            const Bubble& b = set->bubbles[0];
            if (!exact) {
                t.addRow({std::string("volume"), rs, double(pos.size()), double(R), double(b.radiusVolume),
                          (b.radiusVolume - R) / R, best});
                t.addRow({std::string("farthest_approx"), rs, double(pos.size()), double(R), double(b.radiusFarthest),
                          (b.radiusFarthest - R) / R, best});
            } else {
                t.addRow({std::string("farthest_exact"), rs, double(pos.size()), double(R), double(b.radiusFarthest),
                          (b.radiusFarthest - R) / R, best});
            }
        }
    }
#else
    (void)o;
#endif
    return t;
}

}  // namespace mn::bench
