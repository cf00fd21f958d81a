#include "minnaert/audio/SimClock.h"

#include <algorithm>
#include <cmath>

namespace mn::audio {

SimClock::SimClock(int sampleRate, double latency, double maxLead, int bufferFrames)
    : sampleRate_(sampleRate),
      latency_(std::llround(latency * sampleRate)),
      maxLead_(std::llround(maxLead * sampleRate)),
      lateTolerance_(std::max<std::int64_t>(maxLead_, bufferFrames)),
      // The smallest error worth a correction: a quarter buffer, at most 0.5 ms (the estimate is
      // the window's minimum, so the callback's own jitter does not move it).
      threshold_(std::max(16, std::min(bufferFrames / 4, sampleRate / 2000))),
      window_(sampleRate / 2) {}

void SimClock::anchor(std::int64_t offset) {
    offset_ = offset;
    anchored_ = true;
    locked_ = true;
}

void SimClock::beginBatch(double earliestSimTime, std::int64_t blockStart) {
    shifted_ = false;
    if (locked_ || !anchored_ || !std::isfinite(earliestSimTime)) return;
    const std::int64_t at = std::llround(earliestSimTime * sampleRate_) + offset_;
    if (at >= blockStart || at < blockStart - lateTolerance_) return;  // on time, or a re-anchor in place()
    batchOffset_ = offset_;
    shifted_ = true;
    offset_ += blockStart - at;
    ++shifts_;
    windowStart_ = blockStart;
    minError_ = 1e300;
}

std::int64_t SimClock::place(double simTime, std::int64_t blockStart, double idealSample) {
    const std::int64_t s = std::llround(simTime * sampleRate_);
    if (locked_) return s + offset_;
    if (shifted_ && s + batchOffset_ < blockStart) ++late_;
    std::int64_t at = s + offset_;
    // Too early: more than maxLead after where it is due (its ideal sample), or, without one,
    // after this block's start + latency.
    const bool early = std::isfinite(idealSample) ? double(at) > idealSample + double(maxLead_)
                                                  : at > blockStart + latency_ + maxLead_;
    if (!anchored_ || at < blockStart - lateTolerance_ || early) {
        if (anchored_) ++reanchors_;
        shifted_ = false;
        // On the event's ideal sample when it is known and still ahead, else latency after this block.
        const std::int64_t target = std::isfinite(idealSample) && idealSample >= double(blockStart)
                                        ? std::llround(idealSample)
                                        : blockStart + latency_;
        offset_ = target - s;
        anchored_ = true;
        at = s + offset_;
        windowStart_ = blockStart;
        minError_ = 1e300;
    }
    if (std::isfinite(idealSample)) minError_ = std::min(minError_, double(at) - idealSample);
    return at;
}

void SimClock::endBlock(std::int64_t blockStart) {
    if (locked_ || !anchored_ || blockStart - windowStart_ < window_) return;
    if (minError_ < 1e299 && std::abs(minError_) > double(threshold_)) {
        offset_ -= std::llround(minError_);
        ++corrections_;
    }
    windowStart_ = blockStart;
    minError_ = 1e300;
}

}  // namespace mn::audio
