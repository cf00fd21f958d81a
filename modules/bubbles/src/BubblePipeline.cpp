#include "minnaert/bubbles/BubblePipeline.h"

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
      ring_(c.ringCapacity) {}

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

void BubblePipeline::track(double time, std::span<const Entity> ids) {
    // The tracker writes the persistent ids into the bubbles (const_cast: the
    // set is owned by our clusterer; only ids change).
    tracker_.update(time, const_cast<BubbleSet&>(clusterer_.result()), ids, events_);
}

void BubblePipeline::subgrid(JobSystem& jobs, double time, double dt, std::span<const Vec3f> positions,
                             std::span<const Entity> ids) {
    subgrid_.update(jobs, time, dt, clusterer_, positions, ids, events_);
}

void BubblePipeline::adopt(std::span<const Handover> handovers) {
    for (const Handover& h : handovers) {
        const float r = float(std::cbrt(3.0 * double(h.volume) / (4.0 * std::numbers::pi)));
        subgrid_.adopt(h.time, h.position, r, h.born, events_, clusterer_.depthBelowSurface(h.position));
    }
}

void BubblePipeline::emit() {
    std::span<BubbleEvent> fresh(events_.data() + emitted_, events_.size() - emitted_);
    fillAcoustics(acoustics_, fresh);
    for (const BubbleEvent& e : fresh) {
        ++stats_.events;
        if (!(e.flags & kAudible) && !config_.pushInaudible) {
            ++stats_.culled;
            continue;
        }
        if (ring_.push(e)) ++stats_.pushed;
        else ++stats_.ringFull;  // never wait on the consumer
    }
    emitted_ = events_.size();
}

void BubblePipeline::runFrame(JobSystem& jobs, double time, double dt, const ClusterInput& input,
                              std::span<const Entity> ids) {
    cluster(jobs, input, ids);
    track(time, ids);
    subgrid(jobs, time, dt, input.positions, ids);
    emit();
}

}  // namespace mn::bubbles
