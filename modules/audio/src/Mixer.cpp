#include "minnaert/audio/Mixer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "minnaert/audio/Spatial.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__) && !defined(__SANITIZE_ADDRESS__)
#define MN_AUDIO_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define MN_AUDIO_CLONES
#endif

namespace mn::audio {

namespace {
constexpr int kOneShotFractionBits = 12;  // one-shot position: 20 integer bits (2^20 samples) + 12 fraction

constexpr std::size_t kRecordPadding = 4;  // floats after the last record: a lane reads 16 bytes

constexpr int recordSize(Interpolation mode) {
    return mode == Interpolation::None ? 1 : mode == Interpolation::Linear ? 2 : 4;
}

bool heapLess(const auto& a, const auto& b) {  // min-heap on (start, seq)
    return a.start != b.start ? a.start > b.start : a.seq > b.seq;
}
}  // namespace

Mixer::Mixer(const AudioConfig& config, std::shared_ptr<const WaveBank> bank)
    : config_(config), bank_(std::move(bank)), limiter_(config.limiter, config.sampleRate) {
    config_.validate();
    if (!bank_ || bank_->size() == 0) throw std::invalid_argument("Mixer: no wave bank");
    for (std::size_t w = 0; w < bank_->size(); ++w) {
        const WaveTable& t = (*bank_)[w];
        if (t.length() >= (1u << (32 - kOneShotFractionBits)) || (t.looped() && (t.length() & (t.length() - 1)) != 0))
            throw std::invalid_argument("Mixer: waveform '" + t.name() +
                                        "' must be shorter than 2^20 samples (a loop: a power of two)");
    }
    // Each table as one record per sample (Mixer.h), for the configured interpolation.
    records_.resize(bank_->size());
    const int stride = recordSize(config_.interpolation);
    for (std::size_t w = 0; w < bank_->size(); ++w) {
        const WaveTable& t = (*bank_)[w];
        const float* y = t.data();  // y[0, L + 2): guards y[L], y[L + 1] (WaveTable.h)
        const std::uint32_t L = t.length();
        std::vector<float>& r = records_[w];
        r.assign(std::size_t(stride) * (std::size_t(L) + 1) + kRecordPadding, 0.0f);
        for (std::uint32_t i = 0; i <= L; ++i) {
            float* q = r.data() + std::size_t(stride) * i;
            switch (config_.interpolation) {
                case Interpolation::None: q[0] = y[i]; break;
                case Interpolation::Linear:
                    q[0] = y[i];
                    q[1] = y[i + 1] - y[i];
                    break;
                case Interpolation::Cubic: {
                    if (!t.looped() && i == L) break;  // past a one-shot's end: silence
                    // Catmull-Rom through y[i-1..i+2] (Keys 1981, a = -1/2): before a
                    // one-shot's start y = 0, a loop wraps (y[-1] = y[L-1]).
                    const float ym = i > 0 ? y[i - 1] : (t.looped() ? y[L - 1] : 0.0f);
                    const float y0 = y[i], y1 = y[i + 1];
                    const float y2 = i + 2 <= L + 1 ? y[i + 2] : (t.looped() ? y[i + 2 - L] : 0.0f);
                    q[0] = y0;
                    q[1] = 0.5f * (y1 - ym);
                    q[2] = ym - 2.5f * y0 + 2.0f * y1 - 0.5f * y2;
                    q[3] = 0.5f * (y2 - ym) + 1.5f * (y0 - y1);
                    break;
                }
            }
        }
    }
    capacity_ = config_.voices + std::max(8, config_.voices / 4);  // sounding voices + fade slots
    const auto n = std::size_t(capacity_);
    pos_.resize(n); inc_.resize(n); incGlide_.resize(n);
    env_.resize(n); decay_.resize(n); gainL_.resize(n); gainR_.resize(n); nextL_.resize(n); nextR_.resize(n);
    shift_.resize(n); fracScale_.resize(n); limit_.resize(n); table_.resize(n); gateIdx_.resize(n); gateStop_.resize(n);
    offset_.resize(n); releasing_.resize(n); oneShotEnd_.resize(n); tableLength_.resize(n); amp_.resize(n);
    where_.resize(n);
    bubble_.resize(n);
    heap_.resize(std::size_t(config_.pendingCapacity));
    starts_.resize(std::size_t(config_.pendingCapacity) + n);
    mono_.resize(kBlock + kLanes);
    stealHeap_.reserve(n + 1);
    bus_.resize(2 * kBlock);
    busL_.resize(kBlock);
    busR_.resize(kBlock);

    // Raised-cosine attack and fade (PHYSICS.md: 0.5 to 2 ms attack).
    const int attack = int(std::lround(double(config_.attackTime) * config_.sampleRate));
    fadeLength_ = std::max(1, int(std::lround(double(config_.stealFadeTime) * config_.sampleRate)));
    attackEnd_ = attack;
    releaseEnd_ = attack + 1 + fadeLength_;
    gate_.resize(std::size_t(releaseEnd_) + 1);
    const double pi = std::numbers::pi;
    for (int i = 0; i <= attack; ++i)
        gate_[std::size_t(i)] = attack == 0 ? 1.0f : float(0.5 - 0.5 * std::cos(pi * i / attack));
    for (int j = 0; j <= fadeLength_; ++j)
        gate_[std::size_t(attack + 1 + j)] = float(0.5 + 0.5 * std::cos(pi * j / fadeLength_));
}

bool Mixer::schedule(const VoiceEvent& event, std::int64_t startSample) {
    if (pendingSize_ == heap_.size()) {
        ++stats_.pendingFull;
        return false;
    }
    heap_[pendingSize_++] = Pending{startSample, seq_++, event};
    std::push_heap(heap_.begin(), heap_.begin() + std::ptrdiff_t(pendingSize_), heapLess<Pending, Pending>);
    return true;
}

// Level at the listener; a voice in its attack counts at full gate (what it is about to be).
float Mixer::level(int v) const {
    const auto i = std::size_t(v);
    const float gate = releasing_[i] ? gate_[std::size_t(gateIdx_[i])] : 1.0f;
    return env_[i] * std::max(gainL_[i], gainR_[i]) * gate;
}

float Mixer::voiceLevel(int i) const { return i >= 0 && i < count_ ? level(i) : 0.0f; }

void Mixer::beginRelease(int v) {
    const auto i = std::size_t(v);
    if (releasing_[i]) return;
    releasing_[i] = 1;
    --sustaining_;
    // Enter the fall at the point whose value matches the current gate.
    const float g = gate_[std::size_t(gateIdx_[i])];
    const int j = int(std::ceil(fadeLength_ * std::acos(std::clamp(2.0f * g - 1.0f, -1.0f, 1.0f)) / std::numbers::pi));
    gateIdx_[i] = attackEnd_ + 1 + std::min(j, fadeLength_);
    gateStop_[i] = releaseEnd_;
}

void Mixer::moveVoice(int from, int to) {
    const auto f = std::size_t(from), t = std::size_t(to);
    pos_[t] = pos_[f]; inc_[t] = inc_[f]; incGlide_[t] = incGlide_[f];
    env_[t] = env_[f]; decay_[t] = decay_[f]; gainL_[t] = gainL_[f]; gainR_[t] = gainR_[f];
    nextL_[t] = nextL_[f]; nextR_[t] = nextR_[f]; shift_[t] = shift_[f]; fracScale_[t] = fracScale_[f]; limit_[t] = limit_[f];
    table_[t] = table_[f]; gateIdx_[t] = gateIdx_[f]; gateStop_[t] = gateStop_[f]; offset_[t] = offset_[f];
    releasing_[t] = releasing_[f]; oneShotEnd_[t] = oneShotEnd_[f]; tableLength_[t] = tableLength_[f];
    amp_[t] = amp_[f]; where_[t] = where_[f]; bubble_[t] = bubble_[f];
}

void Mixer::startVoice(const VoiceEvent& e, int frameOffset, const Listener& listener) {
    const double sr = config_.sampleRate;
    if (e.waveform >= bank_->size() || !(e.amplitude > 0) || !std::isfinite(e.amplitude) ||
        !std::isfinite(e.frequency) || !std::isfinite(e.damping) || !(e.damping >= 0)) {
        ++stats_.culled;
        return;
    }
    const WaveTable& table = (*bank_)[e.waveform];
    // Phase increment in table samples per output sample, 32.32 fixed point.
    double step;  // table samples per output sample
    if (table.looped()) {
        if (!(e.frequency > 0) || e.frequency >= 0.5 * sr) {  // above Nyquist: would alias
            ++stats_.culled;
            return;
        }
        step = double(e.frequency) * table.length() / sr;
    } else {
        const double rate = (e.frequency > 0 && table.naturalFrequency() > 0) ? e.frequency / table.naturalFrequency() : 1.0;
        step = rate * table.sampleRate() / sr;
        if (!(step > 0) || step > 64.0) {
            ++stats_.culled;
            return;
        }
    }
    const StereoGain g = stereoGain(listener, e.position, config_.referenceDistance);
    const float gl = e.amplitude * g.left, gr = e.amplitude * g.right;
    const float newLevel = std::max(gl, gr);
    if (newLevel < config_.cullLevel) {
        ++stats_.culled;
        return;
    }
    if (sustaining_ >= config_.voices) {
        // Steal the quietest sounding voice, if quieter than the newcomer. The levels are
        // gathered into a min-heap once per block (levels do not change until the block is
        // rendered), so an event storm costs O(N + k log N), not O(k N).
        const auto quieter = [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first > b.first; };
        if (!stealHeapValid_) {
            stealHeap_.clear();
            for (int v = 0; v < count_; ++v)
                if (!releasing_[std::size_t(v)]) stealHeap_.emplace_back(level(v), v);
            std::make_heap(stealHeap_.begin(), stealHeap_.end(), quieter);
            stealHeapValid_ = true;
        }
        if (stealHeap_.empty() || !(stealHeap_.front().first < newLevel)) {
            ++stats_.culled;
            return;
        }
        std::pop_heap(stealHeap_.begin(), stealHeap_.end(), quieter);
        const int victim = stealHeap_.back().second;
        stealHeap_.pop_back();
        beginRelease(victim);
        ++stats_.stolen;
    }
    int slot = count_;
    if (count_ == capacity_) {
        // Every fade slot busy: cut the quietest fading voice short.
        float quietest = 3.4e38f;
        for (int v = 0; v < count_; ++v) {
            if (!releasing_[std::size_t(v)]) continue;
            const float l = level(v);
            if (l < quietest) { quietest = l; slot = v; }
        }
        ++stats_.hardCuts;
        ++stats_.ended;
    } else {
        ++count_;
    }
    const auto i = std::size_t(slot);
    // Fixed-point position: a loop's whole cycle is 2^32 (index = top log2(L) bits), a
    // one-shot has 12 fraction bits.
    int shift = kOneShotFractionBits;
    if (table.looped()) {
        int bits = 0;
        while ((1u << bits) < table.length()) ++bits;
        shift = 32 - bits;
    }
    pos_[i] = 0;  // phase 0 (PHYSICS.md: start at phase 0)
    inc_[i] = std::uint32_t(std::llround(step * double(1u << shift)));
    shift_[i] = std::uint32_t(shift);
    fracScale_[i] = 1.0f / float(1u << shift);
    // Glide (van den Doel 2005): inc(t) = inc0 (1 + xi d t) -> per-sample change inc0 xi d / sr
    // (rounded to whole position units: relative error below 0.5 / incGlide).
    const double xi = table.looped() ? std::clamp(double(e.glide), 0.0, 10.0) : 0.0;
    incGlide_[i] = std::int32_t(std::clamp<double>(std::llround(double(inc_[i]) * xi * e.damping / sr), 0.0, 1e9));
    // Midpoint rule: the step from sample i to i + 1 uses inc at t = (i + 1/2) / sr, so the
    // position is i inc0 + i^2/2 dinc, the exact integral of the glide (PHYSICS.md: integrate
    // the phase). Without it the voice runs half a sample of glide behind (about -38 dB).
    inc_[i] += std::uint32_t(incGlide_[i]) / 2;
    env_[i] = 1.0f;
    decay_[i] = float(std::exp(-double(e.damping) / sr));  // amplitude exp(-d t) per sample
    gainL_[i] = gl; gainR_[i] = gr; nextL_[i] = gl; nextR_[i] = gr;
    limit_[i] = table.length();
    tableLength_[i] = table.length();
    table_[i] = records_[e.waveform].data();
    gateIdx_[i] = 0;
    gateStop_[i] = attackEnd_;
    offset_[i] = frameOffset;
    releasing_[i] = 0;
    oneShotEnd_[i] = table.looped() ? 0 : 1;
    amp_[i] = e.amplitude;
    where_[i] = e.position;
    bubble_[i] = e.bubbleId;
    ++sustaining_;
    ++stats_.started;
    if (stealHeapValid_) {  // the newcomer is a candidate for the next steal in this block
        stealHeap_.emplace_back(newLevel, slot);
        std::push_heap(stealHeap_.begin(), stealHeap_.end(),
                       [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first > b.first; });
    }
    if (startCount_ < starts_.size())
        starts_[startCount_++] = VoiceStart{e.pushTimeNs, position_ + frameOffset, e.dueTimeNs};
}

void Mixer::startDue(std::int64_t blockEnd, const Listener& listener) {
    stealHeapValid_ = false;
    while (pendingSize_ > 0 && heap_[0].start < blockEnd) {
        std::pop_heap(heap_.begin(), heap_.begin() + std::ptrdiff_t(pendingSize_), heapLess<Pending, Pending>);
        const Pending& p = heap_[--pendingSize_];
        std::int64_t off = p.start - position_;
        if (p.event.flags & kVoiceRelease) {
            // The bubble ended: its voices fade out (from this block's start: a fade is
            // 2 ms, a block 5 ms at most).
            for (int v = 0; v < count_; ++v)
                if (bubble_[std::size_t(v)] == p.event.bubbleId && !releasing_[std::size_t(v)]) {
                    beginRelease(v);
                    ++stats_.released;
                }
            continue;
        }
        if (off < 0) {
            ++stats_.late;
            off = 0;
        }
        startVoice(p.event, int(off), listener);
    }
}

// The lane helpers below return 32-byte vectors; they are always inlined into the voice
// loop of this file, so the ABI GCC warns about (-Wpsabi) is never used. (Not popped: GCC
// reports it where the templates are instantiated, at the end of the file.)
#pragma GCC diagnostic ignored "-Wpsabi"
namespace {
using U8 = std::uint32_t __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using F8 = float __attribute__((vector_size(32)));
using F4 = float __attribute__((vector_size(16)));

// 16 bytes at t + Stride idx[k] for each of the 8 lanes, transposed 8x4 -> 4x8: c[j][k] is
// float j of lane k's read. (Columns a caller does not use are dropped by the compiler.)
struct Columns4 {
    F8 c[4];
};
template <int Stride>
[[gnu::always_inline]] inline Columns4 readTransposed(const float* __restrict t, U8 idx) {
    F4 q[8];
    for (int k = 0; k < 8; ++k) std::memcpy(&q[k], t + Stride * idx[k], 16);
    const F8 t0 = __builtin_shufflevector(q[0], q[4], 0, 1, 2, 3, 4, 5, 6, 7);
    const F8 t1 = __builtin_shufflevector(q[1], q[5], 0, 1, 2, 3, 4, 5, 6, 7);
    const F8 t2 = __builtin_shufflevector(q[2], q[6], 0, 1, 2, 3, 4, 5, 6, 7);
    const F8 t3 = __builtin_shufflevector(q[3], q[7], 0, 1, 2, 3, 4, 5, 6, 7);
    const F8 u0 = __builtin_shufflevector(t0, t1, 0, 8, 1, 9, 4, 12, 5, 13);
    const F8 u1 = __builtin_shufflevector(t0, t1, 2, 10, 3, 11, 6, 14, 7, 15);
    const F8 u2 = __builtin_shufflevector(t2, t3, 0, 8, 1, 9, 4, 12, 5, 13);
    const F8 u3 = __builtin_shufflevector(t2, t3, 2, 10, 3, 11, 6, 14, 7, 15);
    return {{__builtin_shufflevector(u0, u2, 0, 1, 8, 9, 4, 5, 12, 13),
             __builtin_shufflevector(u0, u2, 2, 3, 10, 11, 6, 7, 14, 15),
             __builtin_shufflevector(u1, u3, 0, 1, 8, 9, 4, 5, 12, 13),
             __builtin_shufflevector(u1, u3, 2, 3, 10, 11, 6, 7, 14, 15)}};
}

// 8 lanes of the table at record indices idx (and fraction frac in [0, 1)), by the mode.
// The gather is the only scalar part: one record read per lane. Reading 16 bytes per lane and
// transposing in registers beat 8-byte reads inserted lane by lane (1.17x for linear).
template <Interpolation I>
[[gnu::always_inline]] inline F8 sampleLanes(const float* __restrict t, U8 idx, F8 frac) {
    if constexpr (I == Interpolation::None) {
        F8 v;
        for (int k = 0; k < 8; ++k) v[k] = t[idx[k]];
        return v;
    } else if constexpr (I == Interpolation::Linear) {
        // (value, slope) pair and the next pair, unused (records_ has padding after the last).
        const Columns4 r = readTransposed<2>(t, idx);
        return r.c[0] + frac * r.c[1];
    } else {
        // Catmull-Rom coefficients, then Horner.
        const Columns4 r = readTransposed<4>(t, idx);
        return ((r.c[3] * frac + r.c[2]) * frac + r.c[1]) * frac + r.c[0];
    }
}

template <Interpolation I>
[[gnu::always_inline]] inline float sampleOne(const float* __restrict t, std::uint32_t idx, float frac) {
    if constexpr (I == Interpolation::None) {
        return t[idx];
    } else if constexpr (I == Interpolation::Linear) {
        return t[2 * idx] + frac * t[2 * idx + 1];
    } else {
        const float* c = t + 4 * idx;
        return ((c[3] * frac + c[2]) * frac + c[1]) * frac + c[0];
    }
}
}  // namespace

// One voice over [offset, frames) of the block, added into the planar buses.
template <Interpolation I>
[[gnu::always_inline]] inline void Mixer::renderVoice(int v, int frames, float* __restrict busL,
                                                      float* __restrict busR, bool ramp) {
    const auto vi = std::size_t(v);
    const int begin = offset_[vi];
    offset_[vi] = 0;
    const int n = frames - begin;
    if (n <= 0) return;
    const float* __restrict t = table_[vi];
    const std::uint32_t shift = shift_[vi], limit = limit_[vi], fracMask = (1u << shift) - 1;
    // Nearest sample: round the position (half a sample up; a loop wraps by itself).
    const std::uint32_t round = I == Interpolation::None ? 1u << (shift - 1) : 0u;
    const float fracScale = fracScale_[vi];
    const std::uint32_t dinc = incGlide_[vi];
    std::uint32_t pos = pos_[vi], inc = inc_[vi];
    float env = env_[vi];
    const float r = decay_[vi];
    float* __restrict m = mono_.data();

    // Lanes: sample k of each 8-sample chunk. Position p(i) = p0 + i inc0 + i (i - 1) / 2 dinc
    // (mod 2^32: a loop's cycle wraps by itself), so p(i + 8) - p(i) = 8 inc(i) + 28 dinc and
    // that step grows by 64 dinc per chunk.
    const int chunks = n / kLanes;
    // Sustaining and no listener move: pan and mix straight from the lanes.
    const bool direct = gateIdx_[vi] == gateStop_[vi] && !ramp;
    const float gl = gainL_[vi], gr = gainR_[vi];
    float* __restrict outL = busL + begin;
    float* __restrict outR = busR + begin;
    if (chunks > 0) {
        // GCC/Clang vector extensions: 8 lanes (two SSE registers, one AVX register).
        U8 lp, ls;
        F8 le;
        float rk = 1.0f;
        for (int k = 0; k < kLanes; ++k) {
            const auto kk = std::uint32_t(k);
            lp[k] = pos + kk * inc + (kk * (kk - 1) / 2) * dinc;
            ls[k] = 8 * (inc + kk * dinc) + 28 * dinc;
            le[k] = env * rk;
            rk *= r;
        }
        const float r8 = rk;  // r^8
        const U8 lsGrow = U8{} + 64 * dinc;
        const U8 lim = U8{} + limit, fm = U8{} + fracMask;
        for (int c = 0; c < chunks; ++c) {
            U8 idx = (lp + round) >> shift;
            idx = idx < lim ? idx : lim;
            F8 frac{};
            if constexpr (I != Interpolation::None) frac = __builtin_convertvector(I8(lp & fm), F8) * fracScale;
            const F8 v = sampleLanes<I>(t, idx, frac) * le;
            if (direct) {
                F8 l, rr;
                std::memcpy(&l, outL + c * kLanes, sizeof(l));
                std::memcpy(&rr, outR + c * kLanes, sizeof(rr));
                l += v * gl;
                rr += v * gr;
                std::memcpy(outL + c * kLanes, &l, sizeof(l));
                std::memcpy(outR + c * kLanes, &rr, sizeof(rr));
            } else {
                std::memcpy(m + c * kLanes, &v, sizeof(v));
            }
            lp += ls;
            ls += lsGrow;
            le *= r8;
        }
        pos = lp[0];
        inc += std::uint32_t(chunks * kLanes) * dinc;
        env = le[0];
    }
    for (int i = chunks * kLanes; i < n; ++i) {  // tail
        std::uint32_t idx = (pos + round) >> shift;
        idx = idx < limit ? idx : limit;
        const float frac = float(std::int32_t(pos & fracMask)) * fracScale;
        m[i] = sampleOne<I>(t, idx, frac) * env;
        pos += inc;
        inc += dinc;
        env *= r;
    }
    // Attack / fade gate (only while not sustaining).
    const std::int32_t gi = gateIdx_[vi], gs = gateStop_[vi];
    if (gi != gs) {
        const float* g = gate_.data();
        for (int i = 0; i < n; ++i) m[i] *= g[std::min(gi + i, gs)];
        gateIdx_[vi] = std::min(gi + n, gs);
    }
    pos_[vi] = pos;
    inc_[vi] = inc;
    env_[vi] = env;

    // Pan + distance gain, += into the buses (the direct path did the chunks already).
    if (!ramp) {
        for (int i = direct ? chunks * kLanes : 0; i < n; ++i) {
            outL[i] += m[i] * gl;
            outR[i] += m[i] * gr;
        }
    } else {
        const float dl = (nextL_[vi] - gl) / float(n), dr = (nextR_[vi] - gr) / float(n);
        for (int i = 0; i < n; ++i) {
            outL[i] += m[i] * (gl + dl * float(i + 1));
            outR[i] += m[i] * (gr + dr * float(i + 1));
        }
        gainL_[vi] = nextL_[vi];
        gainR_[vi] = nextR_[vi];
    }
}

// Every voice over one block. Cloned for x86-64-v3 (AVX2 + FMA; runtime dispatch through an
// ifunc); the default clone stays portable. Not under sanitizers: their runtime is not up
// yet when the dynamic loader runs an ifunc resolver.
template <Interpolation I>
MN_AUDIO_CLONES void Mixer::renderVoices(int frames, bool moved, int before) {
    float* busL = busL_.data();
    float* busR = busR_.data();
    for (int v = 0; v < count_; ++v) renderVoice<I>(v, frames, busL, busR, moved && v < before);
}

void Mixer::retire() {
    for (int v = count_ - 1; v >= 0; --v) {
        const auto i = std::size_t(v);
        bool done;
        if (releasing_[i]) {
            done = gateIdx_[i] >= releaseEnd_;
        } else {
            const bool pastEnd = oneShotEnd_[i] && (pos_[i] >> shift_[i]) >= tableLength_[i];
            const bool quiet = gateIdx_[i] == attackEnd_ && env_[i] * std::max(gainL_[i], gainR_[i]) < config_.cullLevel;
            done = pastEnd || quiet;
            if (done) --sustaining_;
        }
        if (!done) continue;
        ++stats_.ended;
        --count_;
        if (v != count_) moveVoice(count_, v);
    }
}

void Mixer::render(float* out, int frames, const Listener& listener) {
    startCount_ = 0;
    for (int done = 0; done < frames;) {
        const int n = std::min(kBlock, frames - done);
        const bool moved = listenerSet_ && std::memcmp(&listener, &listener_, sizeof(Listener)) != 0;
        if (moved) {
            for (int v = 0; v < count_; ++v) {
                const auto i = std::size_t(v);
                const StereoGain g = stereoGain(listener, where_[i], config_.referenceDistance);
                nextL_[i] = amp_[i] * g.left;
                nextR_[i] = amp_[i] * g.right;
            }
        }
        const int before = count_;
        startDue(position_ + n, listener);
        listener_ = listener;
        listenerSet_ = true;
        std::fill(busL_.begin(), busL_.begin() + n, 0.0f);
        std::fill(busR_.begin(), busR_.begin() + n, 0.0f);
        switch (config_.interpolation) {
            case Interpolation::None: renderVoices<Interpolation::None>(n, moved, before); break;
            case Interpolation::Linear: renderVoices<Interpolation::Linear>(n, moved, before); break;
            case Interpolation::Cubic: renderVoices<Interpolation::Cubic>(n, moved, before); break;
        }
        float* bus = bus_.data();
        const float master = config_.masterGain;
        for (int i = 0; i < n; ++i) {
            bus[2 * i] = busL_[std::size_t(i)] * master;
            bus[2 * i + 1] = busR_[std::size_t(i)] * master;
        }
        retire();
        stats_.active = std::uint32_t(count_);
        stats_.peakActive = std::max(stats_.peakActive, stats_.active);
        limiter_.process(bus, n);
        stats_.limitedFrames = limiter_.limitedFrames();
        std::memcpy(out + 2 * done, bus, sizeof(float) * std::size_t(2 * n));
        position_ += n;
        done += n;
    }
}

}  // namespace mn::audio
