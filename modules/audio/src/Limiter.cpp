#include "minnaert/audio/Limiter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mn::audio {

Limiter::Limiter(const LimiterConfig& config, int sampleRate) : config_(config) {
    attackCoef_ = float(std::exp(-1.0 / (1e-3 * sampleRate)));
    releaseCoef_ = float(std::exp(-1.0 / (double(config.release) * sampleRate)));
    if (config.dcBlock > 0) dcR_ = float(std::exp(-2.0 * std::numbers::pi * double(config.dcBlock) / sampleRate));
}

float Limiter::softClip(float x) const {
    const float t = config_.threshold, c = config_.ceiling;
    const float a = std::abs(x);
    if (!(a > t)) return std::isfinite(x) ? x : 0.0f;
    const float y = t + (c - t) * std::tanh((a - t) / (c - t));
    return std::copysign(std::min(y, c), x);
}

void Limiter::process(float* s, int frames) {
    std::uint64_t changed = 0;
    // DC blocker (Limiter.h), on a sample already made finite.
    const auto block = [this](float x, int ch) {
        float y = x - dcX_[ch] + dcR_ * dcY_[ch];
        if (std::abs(y) < 1e-20f) y = 0.0f;  // no denormals after a long silence
        dcX_[ch] = x;
        dcY_[ch] = y;
        return y;
    };
    const bool dc = dcR_ > 0;
    if (!config_.enabled) {
        // Still never exceed full scale: hard clip as the last resort.
        for (int i = 0; i < frames; ++i) {
            bool clipped = false;
            for (int ch = 0; ch < 2; ++ch) {
                float& x = s[2 * i + ch];
                const bool finite = std::isfinite(x);
                float v = finite ? x : 0.0f;
                if (dc) v = block(v, ch);
                const float y = std::clamp(v, -1.0f, 1.0f);
                clipped |= !finite || !(y == v);
                x = y;
            }
            changed += clipped ? 1 : 0;
        }
        limitedFrames_ += changed;
        return;
    }
    const float c = config_.ceiling, t = config_.threshold;
    for (int i = 0; i < frames; ++i) {
        float l = s[2 * i], r = s[2 * i + 1];
        const bool bad = !std::isfinite(l) || !std::isfinite(r);
        if (!std::isfinite(l)) l = 0.0f;
        if (!std::isfinite(r)) r = 0.0f;
        if (dc) {
            l = block(l, 0);
            r = block(r, 1);
        }
        const float peak = std::max(std::abs(l), std::abs(r));
        const float coef = peak > level_ ? attackCoef_ : releaseCoef_;
        level_ = peak + coef * (level_ - peak);
        if (level_ < 1e-20f) level_ = 0.0f;  // no denormals after a long silence
        gain_ = level_ > c ? c / level_ : 1.0f;
        l *= gain_;
        r *= gain_;
        // Changed: the gain rides, or a sample is in the knee (softClip's own test).
        changed += std::uint64_t(bad | (gain_ < 1.0f) | (std::max(std::abs(l), std::abs(r)) > t));  // no branch
        s[2 * i] = softClip(l);
        s[2 * i + 1] = softClip(r);
    }
    limitedFrames_ += changed;
}

}  // namespace mn::audio
