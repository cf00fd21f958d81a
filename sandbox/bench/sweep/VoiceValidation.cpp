// Validation case "voices" (bench_sweep --only validation --scenes voices): single
// bubble voices rendered through the audio path the headless app writes sound.wav
// with, then measured from the WAV's samples.
//   path       acoustics::BubbleAcoustics -> bubbles::fillAcoustics -> audio::bubbleVoice
//              -> AudioStream, its clock anchored at 0 and rendered in bufferFrames
//              pieces (Mixer, DC blocker, limiter) -> 16-bit PCM WAV (WavWriter, as
//              sound.wav) -> readWav
//   reference  frequency: Minnaert 1933 with surface tension (thesis eq. 2.8) at
//              p0 = p_atm + rho g depth; decay: the total damping of Devin 1959
//              (radiation + viscous + thermal; Leighton 1994 ch. 3.4), and the model
//              the voice uses (Devin, or van den Doel 2005's fit); glide: the
//              instantaneous frequency f(t) = f0 (1 + xi d t) (van den Doel 2005)
//   measured   from the end of the attack down to 30 LSB of the WAV (VoiceFit.h):
//              f_start, the rise (df/dt) / f_start and the decay of ln A
//   cost       the mixer's ns per voice-sample (mixerNsPerVoiceSample) for the
//              interpolation and wave-table length
// The voices are set 0.65 loud at 1 m straight ahead (amplitudeExponent 0), 0.46 in
// each ear: below the limiter's threshold (0.5), so the limiter is transparent.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>
#include <unistd.h>

#include "Sections.h"
#include "VoiceFit.h"

#if MN_SWEEP_HAVE_AUDIO && defined(MN_AUDIO_HAS_BUBBLE_VOICES)
#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/acoustics/Damping.h"
#include "minnaert/acoustics/Minnaert.h"
#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/BubbleVoices.h"
#include "minnaert/audio/WavFile.h"
#include "minnaert/audio/WaveBank.h"
#include "minnaert/bubbles/EventAcoustics.h"
#define MN_VOICE_VALIDATION 1
#else
#define MN_VOICE_VALIDATION 0
#endif

namespace mn::bench {

namespace {

// Least-squares line y = a + b x; false with fewer than 3 points.
bool fitLine(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b) {
    const double n = double(x.size());
    if (x.size() < 3) return false;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
    const double d = n * sxx - sx * sx;
    if (!(d > 0)) return false;
    b = (n * sxy - sx * sy) / d;
    a = (sy - b * sx) / n;
    return true;
}

// Solves the symmetric 3x3 normal equations M z = b (Cramer's rule); false when singular.
bool solve3(const double M[3][3], const double b[3], double z[3]) {
    const auto det3 = [](const double A[3][3]) {
        return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
               A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    };
    const double d = det3(M);
    if (!(std::abs(d) > 0) || !std::isfinite(d)) return false;
    for (int c = 0; c < 3; ++c) {
        double A[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) A[i][j] = j == c ? b[i] : M[i][j];
        z[c] = det3(A) / d;
    }
    return true;
}

// Least squares y ~ z0 a + z1 b + z2 (a constant): accumulates the normal equations.
struct Lsq3 {
    double M[3][3]{}, v[3]{};
    void add(double a, double b, double y) {
        const double f[3] = {a, b, 1.0};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) M[i][j] += f[i] * f[j];
            v[i] += f[i] * y;
        }
    }
    bool solve(double z[3]) const { return solve3(M, v, z); }
};

}  // namespace

VoiceFit measureVoice(const std::vector<double>& x, double sr, double fGuess, std::size_t begin, double floor,
                      double tMax) {
    if (!(sr > 0) || !(fGuess > 0) || !(fGuess < 0.5 * sr))
        throw std::invalid_argument("measureVoice: need sampleRate > 0 and 0 < fGuess < sampleRate / 2");
    const double period = sr / fGuess;
    const std::size_t k = std::size_t(std::max(1L, std::lround(period / 4)));
    const std::size_t W = std::size_t(std::max(16L, std::lround(4 * period)));
    const std::size_t hop = std::max<std::size_t>(1, W / 4);
    // Pass 1, per window: the frequency at the window's weighted time. The least squares
    // weight each equation by about x[n]^2, which falls across a window of a fast-decaying
    // voice, so the estimate belongs to the x^2-weighted mean time, not the centre.
    struct Window {
        std::size_t start;
        double w, r, t;  // rad per sample, decay per sample, weighted time [samples]
    };
    std::vector<Window> windows;
    std::vector<double> tw, fw;
    for (std::size_t s = begin; s + W <= x.size(); s += hop) {
        // x[n + k] = p x[n] - q x[n - k] + e with p = 2 r^k cos(k w), q = r^(2k): least squares.
        // The constant e absorbs an offset that changes slowly across the window: the output's
        // DC blocker (a one-pole high-pass at 5 Hz) answers a tone's onset with one of about
        // A f_c / f, decaying at 2 pi f_c = 31/s, slower than a voice of a few mm.
        Lsq3 lp;
        double uu = 0, tn = 0;
        for (std::size_t n = s + k; n + k < s + W; ++n) {
            lp.add(x[n], -x[n - k], x[n + k]);
            uu += x[n] * x[n];
            tn += double(n) * x[n] * x[n];
        }
        double z[3];
        if (!lp.solve(z)) break;
        const double p = z[0], q = z[1];
        if (!(q > 0)) break;
        const double c = p / (2 * std::sqrt(q));
        if (!(std::abs(c) < 1)) break;
        const Window win{s, std::acos(c) / double(k), std::pow(q, 0.5 / double(k)), tn / uu};
        if (win.t / sr > tMax) break;
        // Amplitude, roughly, to stop at the floor: the window's RMS times sqrt 2.
        if (!(std::sqrt(2 * uu / double(W - 2 * k)) > floor)) break;
        windows.push_back(win);
        tw.push_back(win.t / sr);
        fw.push_back(win.w * sr / (2 * std::numbers::pi));
    }
    double fStart = NAN, rise = NAN, a, b;
    if (fitLine(tw, fw, a, b)) fStart = a, rise = b / a;
    // Pass 2: the amplitude at each window's centre m by least squares on
    // x[n] = r^(n - m) (a cos psi + b sin psi), psi = w_m (n - m) + g (n - m)^2 / 2, with the
    // chirp g [rad per sample^2] of the line just fitted (a gliding voice's frequency
    // changes by up to a tenth across a window of a small bubble).
    const double g = std::isfinite(rise) ? 2 * std::numbers::pi * fStart * rise / (sr * sr) : 0.0;
    std::vector<double> tA, lnA;
    for (const Window& win : windows) {
        const double m = double(win.start) + 0.5 * double(W - 1);
        const double wm = win.w + g * (m - win.t);
        Lsq3 fit;  // x[n] ~ a C + b S + an offset (above)
        for (std::size_t n = win.start; n < win.start + W; ++n) {
            const double dn = double(n) - m, amp = std::pow(win.r, dn), psi = wm * dn + 0.5 * g * dn * dn;
            fit.add(amp * std::cos(psi), amp * std::sin(psi), x[n]);
        }
        double z[3];
        if (!fit.solve(z)) break;
        const double A = std::hypot(z[0], z[1]);
        if (!(A > 0)) break;
        tA.push_back(m / sr);
        lnA.push_back(std::log(A));
    }
    VoiceFit f{fStart, rise, NAN, int(windows.size()), tA.empty() ? 0.0 : tA.back()};
    if (fitLine(tA, lnA, a, b)) f.decay = -b;
    return f;
}

namespace {

#if MN_VOICE_VALIDATION
constexpr double kDepth = 0.05;  // [m] the bubble's centre below the surface
constexpr double kLevel = 0.65;  // voice amplitude at 1 m (see the file comment)

struct Oscillator {
    audio::Interpolation mode;
    int tableLength;
};

// One voice through the offline path into a 16-bit WAV at `path`, read back; the left channel.
std::vector<double> renderThroughWav(const audio::AudioConfig& cfg, std::shared_ptr<const audio::WaveBank> bank,
                                     const audio::VoiceEvent& voice, double duration, const std::string& path) {
    audio::AudioStream stream(cfg, std::move(bank));
    stream.simClock().anchor(0);  // offline: sample n is simulation time n / sr (no latency)
    if (!stream.push(voice)) throw std::runtime_error("voice validation: the stream's ring refused the voice");
    {
        audio::WavWriter wav(path, 2, cfg.sampleRate, audio::WavFormat{.pcm16 = true, .headerAlwaysCurrent = true});
        std::vector<float> buffer(2 * std::size_t(cfg.bufferFrames));
        const std::int64_t total = std::llround(duration * cfg.sampleRate);
        for (std::int64_t at = 0; at < total; at += cfg.bufferFrames) {
            const int n = int(std::min<std::int64_t>(cfg.bufferFrames, total - at));
            stream.render(buffer.data(), n);
            wav.write(std::span<const float>(buffer.data(), 2 * std::size_t(n)));
        }
        wav.close();
    }
    const audio::WavData d = audio::readWav(path);
    std::filesystem::remove(path);
    if (d.channels != 2 || d.sampleRate != cfg.sampleRate)
        throw std::runtime_error("voice validation: " + path + " read back with another format");
    std::vector<double> left(d.frames());
    for (std::size_t i = 0; i < left.size(); ++i) left[i] = d.samples[2 * i];
    return left;
}
#endif

}  // namespace

CsvTable runVoiceValidation(const SweepOptions& o) {
    CsvTable t({"damping_model", "glide", "interpolation", "table_length", "radius", "depth", "f_minnaert",
                "f_measured", "f_error", "decay_model", "decay_devin", "decay_measured", "decay_error_model",
                "decay_error_devin", "rise_model", "rise_measured", "rise_error", "windows", "analysed_s",
                "ns_per_voice_sample", "is_default", "reference"});
#if MN_VOICE_VALIDATION
    using namespace mn::audio;
    const std::vector<double> radii =
        o.quick ? std::vector<double>{0.25e-3, 1e-3, 10e-3}
                : std::vector<double>{0.25e-3, 0.4e-3, 0.63e-3, 1e-3, 1.6e-3, 2.5e-3, 4e-3, 6.3e-3, 10e-3};
    const AudioConfig productAudio;  // the scene's defaults: the mixer, DC blocker and limiter as the app's
    const acoustics::AcousticsConfig productAcoustics;
    const int defaultLength = int(WaveBank()[0].length());
    std::vector<Oscillator> oscillators{{productAudio.interpolation, defaultLength}};
    if (o.quick) {
        oscillators.push_back({Interpolation::None, 16});
    } else {
        for (Interpolation mode : {Interpolation::None, Interpolation::Linear, Interpolation::Cubic})
            for (int L : {16, 256, 2048})
                if (!(mode == oscillators[0].mode && L == oscillators[0].tableLength)) oscillators.push_back({mode, L});
    }
    const std::string wavPath =
        (std::filesystem::temp_directory_path() / ("mn_validation_voice_" + std::to_string(::getpid()) + ".wav"))
            .string();
    const char* reference =
        "Minnaert 1933 with surface tension (thesis eq. 2.8); Devin 1959 total damping (Leighton 1994 ch. 3.4); "
        "glide f0 (1 + xi d t) (van den Doel 2005)";
    for (const Oscillator& osc : oscillators) {
        const bool defaultOscillator = &osc == &oscillators[0];
        AudioConfig cfg = productAudio;
        cfg.interpolation = osc.mode;
        std::shared_ptr<const WaveBank> bank = WaveBank::makeDefault(cfg);
        std::uint8_t waveform = kToneWaveform;
        if (osc.tableLength != defaultLength) {
            // The tone of another length: the same sine cycle, appended (the mapping's tone is waveform 0).
            auto b = std::make_shared<WaveBank>();
            waveform = b->add(WaveTable::sineCycle(osc.tableLength));
            bank = b;
        }
        const double cost = mixerNsPerVoiceSample(interpolationName(osc.mode), osc.tableLength, o.quick);
        const BubbleVoiceMapping mapping = BubbleVoiceMapping::fromBank(*bank);
        // The damping models at the default oscillator only (the oscillator does not change the model).
        std::vector<acoustics::DampingModel> models{acoustics::DampingModel::Devin};
        if (defaultOscillator) models.push_back(acoustics::DampingModel::VanDenDoel);
        for (const acoustics::DampingModel model : models)
            for (const double glide : {0.0, productAcoustics.glide})
                for (const double R : radii) {
                    acoustics::AcousticsConfig ac = productAcoustics;
                    ac.damping = model;
                    ac.glide = glide;
                    ac.amplitudeExponent = 0;
                    ac.amplitudeScale = kLevel;
                    const acoustics::BubbleAcoustics acoustics(ac);
                    bubbles::BubbleEvent e;
                    e.kind = bubbles::BubbleEventKind::Created;
                    e.bubbleId = 1;
                    e.radius = float(R);
                    e.depth = float(kDepth);
                    e.position = {0, 0, -1};  // 1 m straight ahead of the default listener
                    bubbles::fillAcoustics(acoustics, std::span<bubbles::BubbleEvent>(&e, 1));
                    VoiceEvent v;
                    const bool audible = bubbleVoice(e, mapping, v);
                    v.waveform = waveform;
                    // References at the event's own radius and depth.
                    const acoustics::Medium& md = ac.medium;
                    const double r = double(e.radius), p0 = acoustics::localPressure(md, double(e.depth));
                    const double w0 = acoustics::minnaertAngularFrequency(md, r, p0, ac.kappa);
                    const double fMinnaert = w0 / (2 * std::numbers::pi);
                    const double dDevin =
                        acoustics::decayRateFromDamping(w0, acoustics::devinDamping(md, r, p0, w0).total());
                    VoiceFit fit{NAN, NAN, NAN, 0, 0};
                    if (audible) {
                        const double d = double(v.damping);
                        const double duration = std::clamp(std::log(1e4) / d, 0.03, 0.35) + double(cfg.attackTime);
                        const std::vector<double> x = renderThroughWav(cfg, bank, v, duration, wavPath);
                        const std::size_t attackEnd = std::size_t(std::lround(double(cfg.attackTime) * cfg.sampleRate)) + 1;
                        fit = measureVoice(x, cfg.sampleRate, double(v.frequency), attackEnd, 30.0 / 32768.0, 0.3);
                    }
                    const double riseModel = double(v.glide) * double(v.damping);
                    const bool isDefault = model == productAcoustics.damping && glide == productAcoustics.glide &&
                                           defaultOscillator;
                    t.addRow({std::string(model == acoustics::DampingModel::Devin ? "devin" : "vanDenDoel"), glide,
                              std::string(interpolationName(osc.mode)), double(osc.tableLength), r, double(e.depth),
                              fMinnaert, fit.fStart, fit.fStart / fMinnaert - 1, double(v.damping), dDevin, fit.decay,
                              fit.decay / double(v.damping) - 1, fit.decay / dDevin - 1, riseModel, fit.rise,
                              glide > 0 ? fit.rise / riseModel - 1 : NAN, double(fit.windows), fit.until, cost,
                              isDefault ? 1.0 : 0.0, std::string(reference)});
                    if (o.log) {
                        char buf[256];
                        std::snprintf(buf, sizeof buf,
                                      "  voice %-10s glide %.2g %-6s L=%-5d R=%6.3g mm: f %8.1f Hz (%+.3g %%), decay "
                                      "%7.1f/s (model %+.3g %%, Devin %+.3g %%), rise %.3g/s, %d windows",
                                      model == acoustics::DampingModel::Devin ? "devin" : "vanDenDoel", glide,
                                      interpolationName(osc.mode), osc.tableLength, 1e3 * r, fit.fStart,
                                      100 * (fit.fStart / fMinnaert - 1), fit.decay,
                                      100 * (fit.decay / double(v.damping) - 1), 100 * (fit.decay / dDevin - 1),
                                      fit.rise, fit.windows);
                        o.log(buf);
                    }
                }
    }
#else
    (void)o;
#endif
    return t;
}

}  // namespace mn::bench
