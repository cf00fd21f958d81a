#pragma once
// Soft limiter on the stereo bus, so that any number of voices never clips,
// after a DC blocker. Three stages:
//  0. DC blocker (limiter.dcBlock, 5 Hz; 0: none): y = x - x[-1] + R y[-1],
//     R = exp(-2 pi fc / sr), a one-pole, one-zero high-pass (Smith, "Introduction
//     to Digital Filters", DC blocker). A tone voice starts at phase 0, so each
//     ring carries a mean of about A / omega0: loud low rings add up to a DC
//     offset a speaker should not get. It runs even with the limiter disabled;
//  1. a gain rider: the bus peak level is followed with a 1 ms attack and a
//     configurable release; above the ceiling the gain is ceiling / level;
//  2. a soft clipper with slope 1 below the threshold T and a tanh knee above,
//     y = sign(x) (T + (C - T) tanh((|x| - T) / (C - T))), so |y| <= C < 1 always.
// It counts the frames it changed (limitedFrames): the gain rode below 1, a
// sample went into the knee (|x| > T after the gain), a sample was not finite,
// or, with the limiter disabled, a sample was hard-clipped to [-1, 1].
// Real-time safe (no allocation), one instance per bus, audio thread only.
#include <cstdint>

#include "minnaert/audio/AudioConfig.h"

namespace mn::audio {

class Limiter {
public:
    Limiter(const LimiterConfig& config, int sampleRate);
    // In place on interleaved stereo.
    void process(float* stereo, int frames);
    float gain() const { return gain_; }
    float softClip(float x) const;
    // Frames process() changed since construction (see above).
    std::uint64_t limitedFrames() const { return limitedFrames_; }

private:
    LimiterConfig config_;
    float attackCoef_ = 0, releaseCoef_ = 0;
    float level_ = 0, gain_ = 1;
    float dcR_ = 0;                          // pole of the DC blocker (0: off)
    float dcX_[2] = {0, 0}, dcY_[2] = {0, 0};  // its last input and output per channel
    std::uint64_t limitedFrames_ = 0;
};

}  // namespace mn::audio
