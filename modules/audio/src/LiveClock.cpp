#include "minnaert/audio/LiveClock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mn::audio {

LiveClock::LiveClock(double maxLead, double window)
    : maxLead_(std::llround(maxLead * 1e9)), window_(std::llround(window * 1e9)), threshold_(1'000'000) {}

void LiveClock::beginFrame(double earliest, std::int64_t nowNs) {
    if (!std::isfinite(earliest)) return;
    const std::int64_t t = std::llround(earliest * 1e9);
    const std::int64_t lo = nowNs - t, hi = nowNs + maxLead_ - t;
    ++frames_;
    if (!started_) {
        started_ = true;
        offset_ = lo;
        windowStart_ = nowNs;
        minLead_ = std::numeric_limits<std::int64_t>::max();
    }
    if (offset_ < lo) {
        offset_ = lo;
        ++behind_;
    } else if (offset_ > hi) {
        offset_ = hi;
        ++ahead_;
    }
    minLead_ = std::min(minLead_, offset_ - lo);
    if (nowNs - windowStart_ >= window_) {
        if (minLead_ > threshold_ && minLead_ != std::numeric_limits<std::int64_t>::max()) {
            offset_ -= minLead_;
            ++corrections_;
        }
        windowStart_ = nowNs;
        minLead_ = std::numeric_limits<std::int64_t>::max();
    }
}

std::int64_t LiveClock::dueNs(double simTime) const { return std::llround(simTime * 1e9) + offset_; }

}  // namespace mn::audio
