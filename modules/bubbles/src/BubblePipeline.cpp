#include "minnaert/bubbles/BubblePipeline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "minnaert/bubbles/EventAcoustics.h"

namespace mn::bubbles {

BubblePipeline::BubblePipeline(const BubblesConfig& c)
    : config_(c),
      clusterer_(c.cluster),
      tracker_(c.tracker),
      subgrid_(c.subgrid),
      acoustics_(c.acoustics),
      excitation_(c.excitation) {}

void BubblePipeline::cluster(JobSystem& jobs, const ClusterInput& input, std::span<const Entity> ids) {
    events_.clear();  // a new frame
    emitted_ = 0;
    if (ids.empty() || !input.wasTrapped.empty()) {
        clusterer_.cluster(jobs, input);
        return;
    }
    tracker_.trappedLastUpdate(ids, wasTrapped_);
    ClusterInput in = input;
    in.wasTrapped = wasTrapped_;
    clusterer_.cluster(jobs, in);
}

namespace {
// A uniform number in [0, 1) from an event's identity (splitmix64; Steele et al. 2014).
double unitHash(const BubbleEvent& e, double frameTime) {
    std::uint64_t x = (std::uint64_t(e.bubbleId) << 32) ^ e.otherId ^ (std::uint64_t(e.kind) << 29) ^
                      std::uint64_t(std::llround(frameTime * 1e6)) * 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    return double(x >> 11) * 0x1.0p-53;
}
}  // namespace

void BubblePipeline::track(double time, std::span<const Entity> ids, double dt) {
    // The tracker writes the persistent ids into the bubbles (const_cast: the
    // set is owned by our clusterer; only ids change).
    const std::size_t before = events_.size();
    tracker_.update(time, const_cast<BubbleSet&>(clusterer_.result()), ids, events_);
    // The clusterer sees a frame's end only: a resolved event happened somewhere in
    // (time - dt, time]. Placing each at a time drawn from its identity, uniform over
    // the frame, keeps voices off the frame clock (which would be heard as a 30 Hz
    // pulse train) and keeps runs deterministic.
    if (dt > 0)
        for (std::size_t k = before; k < events_.size(); ++k)
            events_[k].time = std::max(0.0, time - dt * unitHash(events_[k], time));
}

void BubblePipeline::subgrid(JobSystem& jobs, double time, double dt, std::span<const Vec3f> positions,
                             std::span<const Entity> ids) {
    subgrid_.update(jobs, time, dt, clusterer_, positions, ids, events_);
}

void BubblePipeline::adopt(std::span<const Handover> handovers) {
    const float cell = clusterer_.config().cellSize;
    for (const Handover& h : handovers) {
        const float r = float(std::cbrt(3.0 * double(h.volume) / (4.0 * std::numbers::pi)));
        if (!h.born) {
            // The resolved bubble this continues vanished in this frame's tracking: the
            // nearest such, within a cell of its surface (flag it: it lives on).
            BubbleEvent* best = nullptr;
            float bestD = 3.4e38f;
            for (std::size_t k = emitted_; k < events_.size(); ++k) {
                BubbleEvent& e = events_[k];
                if (e.kind != BubbleEventKind::Popped || (e.flags & (kSubgrid | kAtSurface | kHandedOver))) continue;
                const float d = length(e.position - h.position);
                if (d <= e.radius + cell && d < bestD) {
                    bestD = d;
                    best = &e;
                }
            }
            if (best) best->flags |= kHandedOver;
        }
        subgrid_.adopt(h.time, h.position, r, h.born, events_, clusterer_.depthBelowSurface(h.position));
    }
}

void BubblePipeline::emit() {
    std::span<BubbleEvent> fresh(events_.data() + emitted_, events_.size() - emitted_);
    fillAcoustics(acoustics_, fresh, &excitation_);
    for (const BubbleEvent& e : fresh) {
        ++stats_.events;
        if (e.flags & kAudible) ++stats_.audible;
    }
    emitted_ = events_.size();
}

void BubblePipeline::runFrame(JobSystem& jobs, double time, double dt, const ClusterInput& input,
                              std::span<const Entity> ids) {
    cluster(jobs, input, ids);
    track(time, ids, dt);
    subgrid(jobs, time, dt, input.positions, ids);
    emit();
}

}  // namespace mn::bubbles
