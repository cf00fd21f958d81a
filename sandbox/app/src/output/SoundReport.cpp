#include "SoundReport.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <ebur128.h>

namespace mn::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double powerDb(double p) { return p > 0 ? 10 * std::log10(p) : -kInf; }
double dbPower(double db) { return std::pow(10.0, db / 10); }

// A level or time as JSON: null when it is not finite (silence).
nlohmann::json finiteOrNull(double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
nlohmann::json optionalOrNull(const std::optional<double>& x) {
    return x && std::isfinite(*x) ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

std::uint64_t samplesOf(double seconds, int sampleRate) {
    return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds * sampleRate)));
}

}  // namespace

struct SoundAnalyzer::Loudness {
    ebur128_state* st = nullptr;
    Loudness(int sampleRate)
        : st(ebur128_init(2, static_cast<unsigned long>(sampleRate),
                          EBUR128_MODE_I | EBUR128_MODE_LRA | EBUR128_MODE_SAMPLE_PEAK)) {}
    ~Loudness() {
        if (st) ebur128_destroy(&st);
    }
    Loudness(const Loudness&) = delete;
    Loudness& operator=(const Loudness&) = delete;
};

SoundAnalyzer::SoundAnalyzer(int sampleRate, double frameDt)
    : sampleRate_(sampleRate), frameDt_(frameDt) {
    if (sampleRate <= 0) throw std::invalid_argument("SoundAnalyzer: sample rate must be positive");
    if (!(frameDt > 0) || !std::isfinite(frameDt))
        throw std::invalid_argument("SoundAnalyzer: frame interval must be positive");
    loudness_ = std::make_unique<Loudness>(sampleRate);
    if (!loudness_->st) throw std::runtime_error("SoundAnalyzer: libebur128 could not start at " +
                                         std::to_string(sampleRate) + " Hz");

    windowLen_ = samplesOf(kWindow, sampleRate);
    hopLen_ = samplesOf(kHop, sampleRate);
    const double hopSeconds = double(hopLen_) / sampleRate;
    lookbackHops_ = std::max<std::uint64_t>(1, std::uint64_t(std::llround(kOnsetLookback / hopSeconds)));
    minGapHops_ = std::max<std::uint64_t>(1, std::uint64_t(std::llround(kOnsetMinGap / hopSeconds)));
    recentHops_.assign(lookbackHops_, 0.0);  // silence before the start

    // High-pass: 4th-order Butterworth as two biquads with the Butterworth
    // pole pairs' Q = 1 / (2 cos(theta)), theta = pi/8, 3pi/8; coefficients from
    // R. Bristow-Johnson, "Cookbook formulae for audio EQ biquad filter coefficients".
    clickCutoff_ = sampleRate >= 44100 ? 18000.0 : 0.375 * sampleRate;
    const double w0 = 2 * std::numbers::pi * clickCutoff_ / sampleRate;
    const double q[2] = {1 / (2 * std::cos(std::numbers::pi / 8)),
                         1 / (2 * std::cos(3 * std::numbers::pi / 8))};
    for (int s = 0; s < 2; ++s) {
        const double alpha = std::sin(w0) / (2 * q[s]), c = std::cos(w0), a0 = 1 + alpha;
        Biquad b;
        b.b0 = (1 + c) / 2 / a0;
        b.b1 = -(1 + c) / a0;
        b.b2 = (1 + c) / 2 / a0;
        b.a1 = -2 * c / a0;
        b.a2 = (1 - alpha) / a0;
        hp_[0][s] = hp_[1][s] = b;
    }
    // Phase bins of kClickBin (at least 16 a frame); the windows' half-width kClickHalfWidth,
    // at most an eighth of the frame.
    const std::size_t bins = std::max<std::size_t>(16, std::size_t(std::llround(frameDt / kClickBin)));
    halfBins_ = std::max<std::size_t>(1, std::min(bins / 8, std::size_t(std::llround(kClickHalfWidth / frameDt * double(bins)))));
    frameSamples_ = frameDt * sampleRate;
    phaseEnergy_.assign(bins, 0.0);
    phaseCount_.assign(bins, 0);
}

SoundAnalyzer::~SoundAnalyzer() = default;

void SoundAnalyzer::addSamples(std::span<const float> in) {
    if (in.empty()) return;
    if (pendingLeft_) {
        const float f[2] = {*pendingLeft_, in[0]};
        pendingLeft_.reset();
        addFrame(f[0], f[1]);
        ebur128_add_frames_float(loudness_->st, f, 1);
        in = in.subspan(1);
    }
    const std::size_t n = in.size() / 2;
    for (std::size_t i = 0; i < n; ++i) addFrame(in[2 * i], in[2 * i + 1]);
    if (n) ebur128_add_frames_float(loudness_->st, in.data(), n);
    if (in.size() % 2) pendingLeft_ = in.back();
}

void SoundAnalyzer::addFrame(float lf, float rf) {
    const double l = lf, r = rf;
    const std::uint64_t n = frames_++;

    sumL_ += l;
    sumR_ += r;
    sumSqL_ += l * l;
    sumSqR_ += r * r;
    peak_ = std::max({peak_, std::fabs(l), std::fabs(r)});
    clipped_ += (std::fabs(l) >= kClipLevel) + (std::fabs(r) >= kClipLevel);

    windowSum_ += (l * l + r * r) / 2;
    if (++windowFill_ == windowLen_) {
        windowPower_.push_back(windowSum_ / double(windowLen_));
        windowSum_ = 0;
        windowFill_ = 0;
    }

    const double mid = (l + r) / 2;
    hopSum_ += mid * mid;
    hopMax_ = std::max({hopMax_, std::fabs(lf), std::fabs(rf)});
    if (++hopFill_ == hopLen_) {
        hopPeak_.push_back(hopMax_);
        hopMax_ = 0;
        const double p = hopSum_ / double(hopLen_);
        const double quietest = *std::min_element(recentHops_.begin(), recentHops_.end());
        const bool spaced = !lastOnsetHop_ || hopIndex_ - *lastOnsetHop_ >= minGapHops_;
        if (p >= dbPower(kOnsetMinDb) && p >= quietest * dbPower(kOnsetRiseDb) && spaced) {
            onsets_.push_back(double(hopIndex_ * hopLen_) / sampleRate_);
            lastOnsetHop_ = hopIndex_;
        }
        recentHops_[hopIndex_ % lookbackHops_] = p;
        ++hopIndex_;
        hopSum_ = 0;
        hopFill_ = 0;
    }

    const double yl = hp_[0][1].step(hp_[0][0].step(l));
    const double yr = hp_[1][1].step(hp_[1][0].step(r));
    if (double(n) >= 0.5 * frameSamples_) {  // the file's start is not a frame join
        // Bin b holds phases [b, b + 1) / bins of the frame, shifted by half a bin so that
        // phase 0 (the boundary) is the centre of bin 0.
        const std::size_t bins = phaseEnergy_.size();
        const double phase = std::fmod(double(n) / frameSamples_ + 0.5 / double(bins), 1.0);
        const std::size_t b = std::min(bins - 1, std::size_t(phase * double(bins)));
        phaseEnergy_[b] += yl * yl + yr * yr;
        phaseCount_[b] += 2;
    }
}

void SoundAnalyzer::addImpact(double time) { impacts_.push_back(time); }

void SoundAnalyzer::addVoice(double start, double audibleUntil) {
    if (!(audibleUntil >= 0) || !std::isfinite(start)) return;
    voiceStarts_.push_back(start);
    const double w = double(windowLen_) / sampleRate_;
    // Windows [i w, (i + 1) w) with start < (i + 1) w and audibleUntil >= i w.
    const auto index = [w](double t) {  // clamped far beyond any run's length
        return std::int64_t(std::min(std::floor(t / w), 1e15));
    };
    std::int64_t first = index(std::max(start, 0.0));
    std::int64_t last = index(std::max(audibleUntil, start)) + 1;
    // Merge with the intervals it touches.
    auto it = voiced_.upper_bound(first);
    if (it != voiced_.begin() && std::prev(it)->second >= first) --it;
    while (it != voiced_.end() && it->first <= last) {
        first = std::min(first, it->first);
        last = std::max(last, it->second);
        it = voiced_.erase(it);
    }
    voiced_.emplace(first, last);
}

void SoundAnalyzer::setLimiter(std::uint64_t engagedFrames) { limiterFrames_ = engagedFrames; }

SoundFigures SoundAnalyzer::figures() const {
    SoundFigures f;
    f.sampleRate = sampleRate_;
    f.frames = frames_;
    f.duration = double(frames_) / sampleRate_;
    const double nf = std::max<double>(1, double(frames_));

    f.peak = peak_;
    f.peakDb = peak_ > 0 ? 20 * std::log10(peak_) : -kInf;
    f.clippedSamples = clipped_;
    f.dcLeft = sumL_ / nf;
    f.dcRight = sumR_ / nf;
    f.dcMaxAbs = std::max(std::fabs(f.dcLeft), std::fabs(f.dcRight));
    f.rmsDb = powerDb((sumSqL_ + sumSqR_) / (2 * nf));
    const double balanceFloor = 1e-20;  // -200 dBFS
    f.balanceDb = 10 * std::log10((sumSqL_ / nf + balanceFloor) / (sumSqR_ / nf + balanceFloor));

    double lufs = -kInf;
    if (frames_ && ebur128_loudness_global(loudness_->st, &lufs) == EBUR128_SUCCESS && std::isfinite(lufs)) {
        f.loudnessLufs = lufs;
        double lra = 0;
        if (ebur128_loudness_range(loudness_->st, &lra) == EBUR128_SUCCESS && std::isfinite(lra))
            f.loudnessRangeLu = lra;
    }
    for (unsigned ch = 0; ch < 2; ++ch) {
        double p = 0;
        if (ebur128_sample_peak(loudness_->st, ch, &p) == EBUR128_SUCCESS)
            f.loudnessSamplePeak = std::max(f.loudnessSamplePeak, p);
    }

    // Windows, the running one included when it has samples.
    f.windowLength = double(windowLen_) / sampleRate_;
    f.windows = windowPower_.size() + (windowFill_ ? 1 : 0);
    double silentMax = -1;
    auto voice = voiced_.begin();
    for (std::size_t i = 0; i < f.windows; ++i) {
        const auto wi = std::int64_t(i);
        while (voice != voiced_.end() && voice->second <= wi) ++voice;
        if (voice != voiced_.end() && voice->first <= wi) continue;  // overlaps a voice
        const double p = i < windowPower_.size() ? windowPower_[i] : windowSum_ / double(windowFill_);
        ++f.silentWindows;
        if (p > silentMax) {
            silentMax = p;
            f.silentMaxTime = double(i) * f.windowLength;
        }
    }
    f.silentMaxDb = silentMax >= 0 ? powerDb(silentMax) : -kInf;
    f.silenceOk = f.silentMaxDb <= kSilentMaxDb;

    f.onsets = onsets_;

    std::vector<double> starts = voiceStarts_;
    std::sort(starts.begin(), starts.end());
    for (double t : impacts_) {
        SoundFigures::Impact imp;
        imp.time = t;
        const auto v = std::lower_bound(starts.begin(), starts.end(), t - kImpactBefore);
        imp.voiced = v != starts.end() && *v <= t + kImpactAfter;
        ++(imp.voiced ? f.impactsVoiced : f.impactsUnvoiced);
        // Heard: an onset from kOnsetMinGap before (the detector cannot resolve two onsets
        // closer than that: an impact just after another is inside its onset) to 50 ms after.
        const auto it = std::lower_bound(onsets_.begin(), onsets_.end(), t - std::max(kImpactBefore, kOnsetMinGap));
        if (it != onsets_.end() && *it <= t + kImpactAfter) {
            imp.onset = *it;
            ++f.impactsHeard;
        } else {
            // An onset at t + 50 ms is known once that hop is complete.
            const double needed = (t + kImpactAfter) * sampleRate_ + double(hopLen_);
            imp.pending = double(frames_) < needed;
            ++(imp.pending ? f.impactsPending : f.impactsMissed);
        }
        // Peak over the hops that overlap [t - 10 ms, t + 300 ms].
        const double hop = double(hopLen_) / sampleRate_;
        const auto h0 = std::int64_t(std::floor(std::max(0.0, t - kImpactBefore) / hop));
        const auto h1 = std::min<std::int64_t>(std::int64_t(hopPeak_.size()),
                                               std::int64_t(std::ceil((t + kImpactPeakAfter) / hop)));
        float pk = 0;
        for (std::int64_t h = h0; h < h1; ++h) pk = std::max(pk, hopPeak_[std::size_t(h)]);
        imp.peakDb = pk > 0 ? 20 * std::log10(double(pk)) : -kInf;
        f.impacts.push_back(imp);
    }
    f.impactsOk = f.impactsUnvoiced == 0;
    std::vector<double> peaks;
    for (const SoundFigures::Impact& imp : f.impacts)
        if (std::isfinite(imp.peakDb)) peaks.push_back(imp.peakDb);
    if (!peaks.empty()) {
        std::sort(peaks.begin(), peaks.end());
        const std::size_t n = peaks.size();
        f.impactPeakMedianDb = n % 2 ? peaks[n / 2] : 0.5 * (peaks[n / 2 - 1] + peaks[n / 2]);
        f.impactPeakMaxDb = peaks.back();
    }

    f.clickCutoffHz = clickCutoff_;
    const std::size_t bins = phaseEnergy_.size(), hb = halfBins_;
    f.clickHalfWidth = frameDt_ * (double(hb) + 0.5) / double(bins);
    // Mean high-passed power of the window of bins [c - hb, c + hb], circular.
    auto window = [&](std::size_t c) {
        double e = 0;
        std::uint64_t k = 0;
        for (std::size_t j = 0; j <= 2 * hb; ++j) {
            const std::size_t b = (c + bins - hb + j) % bins;
            e += phaseEnergy_[b];
            k += phaseCount_[b];
        }
        return k ? e / double(k) : 0.0;
    };
    const double pb = window(0);
    double pmax = 0, psum = 0;
    std::size_t others = 0;
    for (std::size_t c = 0; c < bins; ++c) {
        const std::size_t d = std::min(c, bins - c);  // bins from the boundary
        if (d < 2 * hb + 1) continue;                 // windows that overlap the boundary's
        const double p = window(c);
        pmax = std::max(pmax, p);
        psum += p;
        ++others;
    }
    const double pmean = others ? psum / double(others) : 0;
    const double floor = dbPower(kClickFloorDb);
    f.clickBoundaryDb = powerDb(pb);
    f.clickOtherMaxDb = powerDb(pmax);
    f.clickOtherMeanDb = powerDb(pmean);
    f.clickRatioDb = 10 * std::log10((pb + floor) / (pmax + floor));
    f.clickMeanRatioDb = 10 * std::log10((pb + floor) / (pmean + floor));
    f.clicksOk = f.clickRatioDb <= kClickMaxDb;

    f.limiterFrames = limiterFrames_;
    f.limiterFraction = frames_ ? double(limiterFrames_) / double(frames_) : 0;

    f.ok = f.silenceOk && f.impactsOk && f.clicksOk && f.clippedSamples == 0 && f.dcMaxAbs < kDcMax;
    return f;
}

nlohmann::json SoundAnalyzer::report() const {
    using nlohmann::json;
    const SoundFigures f = figures();

    json onsetTimes = json::array();
    for (std::size_t i = 0; i < std::min(kListCap, f.onsets.size()); ++i) onsetTimes.push_back(f.onsets[i]);

    json impactList = json::array();
    for (std::size_t i = 0; i < std::min(kListCap, f.impacts.size()); ++i) {
        const SoundFigures::Impact& imp = f.impacts[i];
        impactList.push_back({{"time", imp.time},
                              {"onset", optionalOrNull(imp.onset)},
                              {"delay", imp.onset ? json(*imp.onset - imp.time) : json(nullptr)},
                              {"voiced", imp.voiced},
                              {"pending", imp.pending},
                              {"peakDbfs", finiteOrNull(imp.peakDb)}});
    }

    return {
        {"duration", f.duration},
        {"sampleRate", f.sampleRate},
        {"frames", f.frames},
        {"frameDt", frameDt_},
        {"peak", {{"linear", f.peak}, {"dbfs", finiteOrNull(f.peakDb)}}},
        {"clippedSamples", f.clippedSamples},
        {"dcOffset", {{"left", f.dcLeft}, {"right", f.dcRight}, {"maxAbs", f.dcMaxAbs}}},
        {"rmsDbfs", finiteOrNull(f.rmsDb)},
        {"balanceDb", f.balanceDb},
        {"loudness",
         {{"integratedLufs", optionalOrNull(f.loudnessLufs)},
          {"rangeLu", optionalOrNull(f.loudnessRangeLu)},
          {"samplePeak", f.loudnessSamplePeak}}},
        {"windows",
         {{"length", f.windowLength},
          {"count", f.windows},
          {"expectedSilent", f.silentWindows},
          {"silentMaxDbfs", finiteOrNull(f.silentMaxDb)},
          {"silentMaxTime", optionalOrNull(f.silentMaxTime)},
          {"thresholdDbfs", kSilentMaxDb},
          {"silenceOk", f.silenceOk}}},
        {"onsets", {{"count", f.onsets.size()}, {"times", onsetTimes}}},
        {"impacts",
         {{"count", f.impacts.size()},
          {"impactsVoiced", f.impactsVoiced},
          {"impactsUnvoiced", f.impactsUnvoiced},
          {"impactsHeard", f.impactsHeard},
          {"impactsMissed", f.impactsMissed},
          {"impactsPending", f.impactsPending},
          {"impactsOk", f.impactsOk},
          {"peakMedianDbfs", optionalOrNull(f.impactPeakMedianDb)},
          {"peakMaxDbfs", optionalOrNull(f.impactPeakMaxDb)},
          {"list", impactList}}},
        {"clicks",
         {{"cutoffHz", f.clickCutoffHz},
          {"halfWidth", f.clickHalfWidth},
          {"boundaryDbfs", finiteOrNull(f.clickBoundaryDb)},
          {"otherMaxDbfs", finiteOrNull(f.clickOtherMaxDb)},
          {"otherMeanDbfs", finiteOrNull(f.clickOtherMeanDb)},
          {"clickRatioDb", f.clickRatioDb},
          {"meanRatioDb", f.clickMeanRatioDb},
          {"maxDb", kClickMaxDb},
          {"clicksOk", f.clicksOk}}},
        {"limiter", {{"engagedFrames", f.limiterFrames}, {"fraction", f.limiterFraction}}},
        {"ok", f.ok},
    };
}

}  // namespace mn::app
