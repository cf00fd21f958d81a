#pragma once
// A sound report for a run (sound_report.json next to sound.wav): figures a
// listener would check, measured on the stereo output as it is rendered.
//
// Streaming: samples come in order in any chunk sizes; the analyzer keeps
// running sums, one RMS per 100 ms window, the onset times and libebur128's
// block lists, so memory grows as duration / 100 ms, not with the samples.
// report() can be called at any time, so a run that stops midway still reports.
//
// Units: times in s, levels in dBFS with full scale = 1.0 (a full-scale sine
// reads -3.01 dBFS RMS, 0 dBFS peak); a level of digital silence (-inf) is
// JSON null. What is measured:
//   - peak, clipped samples (|x| >= 32767/32768, the 16-bit WAV's top code),
//     DC offset (mean) per channel, RMS over both channels;
//   - balance: 10 log10(P_left / P_right), left louder positive, each power
//     plus a -200 dBFS floor (one silent channel gives about +-(level + 200) dB);
//   - loudness: integrated loudness [LUFS] and loudness range [LU] per
//     EBU R128 / ITU-R BS.1770-4 / EBU Tech 3342, via libebur128;
//   - windows: the RMS of every 100 ms window (power averaged over both
//     channels). A window is "expected silent" when it overlaps no voice span
//     [start, audibleUntil] given to addVoice (audibleUntil: the ring decayed
//     by 60 dB). Anything louder than -60 dBFS there is sound the mixer was
//     not asked for (a stuck voice, a pop, noise): silenceOk is max <= -60.
//   - onsets, from the signal alone: an envelope of 5 ms hops (power of the
//     mid signal (L+R)/2); an onset is a hop >= -80 dBFS and >= 12 dB above
//     the quietest of the previous 30 ms, at least 30 ms after the previous
//     onset. The onset time is the hop's start (5 ms resolution).
//   - impacts: each addImpact time is voiced when a voice (addVoice) starts
//     in [t - 10 ms, t + 50 ms] (impactsOk: all are), and heard when an onset
//     lies in [t - 30 ms, t + 50 ms] (30 ms: the detector's resolution; in
//     dense sound, where onsets merge, fewer are heard than voiced); an impact
//     whose interval has not been fully rendered yet and has no onset is
//     pending, not missed. Each impact's
//     peak is the largest |x| of the 5 ms hops in [t - 10 ms, t + 300 ms]
//     (the plink's level, for scaling a scene's mix), with their median and max.
//   - clicks: energy above 18 kHz (0.375 x sampleRate below 44.1 kHz; 4th-order
//     Butterworth high-pass as two RBJ-cookbook biquads, Q = 0.5412 and 1.3066),
//     folded onto the frame clock: the high-passed power is summed in bins of
//     0.25 ms of the phase t mod frameDt (the first half frame, the file's start,
//     left out). The boundary's energy is that of the +-1 ms window centred on
//     phase 0; the others are the same windows centred on every phase at least
//     2 ms from it. clickRatioDb = 10 log10((E_boundary + E_floor) /
//     (max E_other + E_floor)), E_floor that of a -100 dBFS signal; also the
//     ratio to the mean of the others. Voices that start on the frame clock, or
//     broadband pops placed at frame times, make the boundary the loudest phase
//     by far (over 30 dB); onsets spread over the frame, or real events that
//     happen to lie near a boundary, do not make it louder than every other
//     phase. clicksOk is a ratio <= 3 dB.
//   - limiter: frames (sample frames) the output limiter changed, and their
//     fraction of all frames.
//   ok = silenceOk && impactsOk && clicksOk && no clipped sample && |dc| < 1e-3.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

namespace mn::app {

// The report's figures (report() is these as JSON). Levels in dBFS are -inf
// for digital silence; loudness is empty when libebur128 gives -inf.
struct SoundFigures {
    int sampleRate = 0;
    std::uint64_t frames = 0;     // sample frames analysed
    double duration = 0;          // [s]
    double peak = 0;              // max |x| over both channels (linear)
    double peakDb = 0;            // [dBFS]
    std::uint64_t clippedSamples = 0;
    double dcLeft = 0, dcRight = 0, dcMaxAbs = 0;
    double rmsDb = 0;             // both channels [dBFS]
    double balanceDb = 0;         // left louder: positive
    std::optional<double> loudnessLufs, loudnessRangeLu;
    double loudnessSamplePeak = 0;  // libebur128's, a cross-check of peak

    double windowLength = 0;      // [s]
    std::size_t windows = 0, silentWindows = 0;
    double silentMaxDb = 0;       // loudest expected-silent window [dBFS]
    std::optional<double> silentMaxTime;  // its start [s]
    bool silenceOk = true;

    std::vector<double> onsets;   // every onset time [s], in order

    struct Impact {
        double time = 0;
        bool voiced = false;          // a voice starts in [t - 10 ms, t + 50 ms]
        std::optional<double> onset;  // the first onset in [t - 30 ms, t + 50 ms]
        bool pending = false;         // no onset yet, interval not fully rendered
        double peakDb = 0;            // peak in [t - 10 ms, t + 300 ms] [dBFS] (-inf: silent)
    };
    std::vector<Impact> impacts;  // in the order they were added
    std::size_t impactsVoiced = 0, impactsUnvoiced = 0;
    std::size_t impactsHeard = 0, impactsMissed = 0, impactsPending = 0;
    bool impactsOk = true;  // every impact voiced
    std::optional<double> impactPeakMedianDb, impactPeakMaxDb;  // over the impacts [dBFS]

    double clickCutoffHz = 0;
    double clickHalfWidth = 0;    // [s]
    double clickBoundaryDb = 0, clickOtherMaxDb = 0, clickOtherMeanDb = 0;  // mean high-passed power in the windows [dBFS]
    double clickRatioDb = 0;      // boundary against the loudest other phase
    double clickMeanRatioDb = 0;  // boundary against the mean of the others
    bool clicksOk = true;

    std::uint64_t limiterFrames = 0;
    double limiterFraction = 0;

    bool ok = true;
};

class SoundAnalyzer {
public:
    // sampleRate [Hz]; frameDt [s]: the simulation frame interval (the clock
    // bubble events are detected on). Throws std::invalid_argument for
    // non-positive values, std::runtime_error when libebur128 cannot start.
    SoundAnalyzer(int sampleRate, double frameDt);
    ~SoundAnalyzer();
    SoundAnalyzer(const SoundAnalyzer&) = delete;
    SoundAnalyzer& operator=(const SoundAnalyzer&) = delete;

    // Interleaved stereo, in order, any chunk sizes (an odd count's last
    // left sample waits for its right one).
    void addSamples(std::span<const float> interleavedStereo);
    // A simulation impact that entrains air [s].
    void addImpact(double time);
    // A voice the mixer was asked to start, and when its ring has decayed 60 dB [s].
    void addVoice(double start, double audibleUntil);
    // Sample frames the output limiter changed (a running total; the last call counts).
    void setLimiter(std::uint64_t engagedFrames);

    SoundFigures figures() const;
    nlohmann::json report() const;

    int sampleRate() const { return sampleRate_; }
    double frameDt() const { return frameDt_; }
    std::uint64_t frames() const { return frames_; }

    // Fixed parameters of the measures (see the header comment).
    static constexpr double kWindow = 0.100, kSilentMaxDb = -60;
    static constexpr double kHop = 0.005, kOnsetLookback = 0.030, kOnsetMinGap = 0.030;
    static constexpr double kOnsetMinDb = -80, kOnsetRiseDb = 12;
    static constexpr double kImpactBefore = 0.010, kImpactAfter = 0.050, kImpactPeakAfter = 0.300;
    static constexpr double kClickHalfWidth = 0.001, kClickBin = 0.00025, kClickFloorDb = -100, kClickMaxDb = 3;
    static constexpr double kClipLevel = 32767.0 / 32768.0, kDcMax = 1e-3;
    static constexpr std::size_t kListCap = 1000;  // listed onsets / impacts in the JSON

private:
    void addFrame(float l, float r);

    struct Biquad {
        double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
        double z1 = 0, z2 = 0;  // transposed direct form II state
        double step(double x) {
            const double y = b0 * x + z1;
            z1 = b1 * x - a1 * y + z2;
            z2 = b2 * x - a2 * y;
            return y;
        }
    };
    struct Loudness;  // the libebur128 state

    int sampleRate_;
    double frameDt_;
    std::unique_ptr<Loudness> loudness_;
    std::optional<float> pendingLeft_;

    std::uint64_t frames_ = 0, clipped_ = 0;
    double sumL_ = 0, sumR_ = 0, sumSqL_ = 0, sumSqR_ = 0, peak_ = 0;

    // 100 ms windows: mean power of the finished ones and the running one.
    std::uint64_t windowLen_;
    std::vector<double> windowPower_;
    double windowSum_ = 0;
    std::uint64_t windowFill_ = 0;
    // Window indices [first, last) that overlap a voice, merged.
    std::map<std::int64_t, std::int64_t> voiced_;

    // Onset envelope.
    std::uint64_t hopLen_, lookbackHops_, minGapHops_;
    double hopSum_ = 0;
    std::uint64_t hopFill_ = 0, hopIndex_ = 0;
    std::vector<double> recentHops_;  // ring of the last lookbackHops_ hop powers
    std::vector<float> hopPeak_;      // max |x| of each finished hop (impact peaks)
    float hopMax_ = 0;
    std::optional<std::uint64_t> lastOnsetHop_;
    std::vector<double> onsets_;
    std::vector<double> impacts_;
    std::vector<double> voiceStarts_;  // every addVoice start [s]

    // Clicks: per channel two high-pass sections; high-passed energy and sample count per phase bin.
    double clickCutoff_;
    Biquad hp_[2][2];
    std::size_t halfBins_;                 // bins in a window's half-width
    double frameSamples_;                  // frameDt x sampleRate
    std::vector<double> phaseEnergy_;      // per 0.25 ms bin of the frame phase
    std::vector<std::uint64_t> phaseCount_;

    std::uint64_t limiterFrames_ = 0;
};

}  // namespace mn::app
