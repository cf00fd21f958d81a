#include "minnaert/runtime/BubblePipeline.h"

#if MN_HAVE_BUBBLES
#include <minnaert/bubbles/BubblePipeline.h>
#endif

namespace mn::runtime {

BubblePipeline::BubblePipeline(bubbles::BubblePipeline* module) : module_(module) {}
BubblePipeline::~BubblePipeline() = default;

std::span<const bubbles::BubbleEvent> BubblePipeline::frameEvents() const {
#if MN_HAVE_BUBBLES
    if (module_) return module_->frameEvents();
#endif
    return {};
}

std::size_t BubblePipeline::liveBubbles() const {
#if MN_HAVE_BUBBLES
    if (module_) return module_->tracker().liveCount();
#endif
    return 0;
}

std::size_t BubblePipeline::subgridBubbles() const {
#if MN_HAVE_BUBBLES
    if (module_) return module_->subgridBubbles().size();
#endif
    return 0;
}

void BubblePipeline::particleBubbles(std::size_t particles, std::vector<std::int32_t>& out) const {
    if (particleBubble_.size() == particles)
        out = particleBubble_;
    else
        out.assign(particles, -1);
}

#if MN_HAVE_BUBBLES
namespace {
// One bubble event as a CSV row / voice request (the same fields for both).
BubbleEventRow toRow(const bubbles::BubbleEvent& e) {
    BubbleEventRow r;
    r.time = e.time;
    r.kind = bubbles::kindName(e.kind);
    r.bubble = e.bubbleId;
    r.other = e.otherId ? std::int64_t(e.otherId) : -1;
    r.radius = e.radius;
    r.x = e.position.x;
    r.y = e.position.y;
    r.z = e.position.z;
    r.depth = e.depth;
    r.frequency = e.frequency;
    r.damping = e.decayRate;
    r.glide = e.glide;
    r.amplitude = e.amplitude;
    r.subgrid = (e.flags & bubbles::kSubgrid) != 0;
    r.audible = (e.flags & bubbles::kAudible) != 0;
    if (const std::uint32_t ended = bubbles::endedBubble(e)) r.ends = ended;
    return r;
}
}  // namespace
#endif

void BubblePipeline::update(std::size_t particles, std::vector<BubbleEventRow>& rows) {
#if MN_HAVE_BUBBLES
    if (!module_) return;
    const bubbles::BubbleSet& set = module_->bubbles();
    centers_.clear();
    radii_.clear();
    for (const bubbles::Bubble& b : set.bubbles) {
        centers_.insert(centers_.end(), {b.centre.x, b.centre.y, b.centre.z});
        radii_.push_back(b.radiusVolume);
    }
    const bubbles::SubgridBubbles& sub = module_->subgridBubbles();
    for (std::size_t k = 0; k < sub.size(); ++k) {
        const Vec3f p = sub.positions()[k];
        centers_.insert(centers_.end(), {p.x, p.y, p.z});
        radii_.push_back(sub.radii()[k]);
    }
    particleBubble_.assign(particles, -1);
    if (set.particleBubble.size() == particles)
        for (std::size_t i = 0; i < particles; ++i) {
            const std::uint32_t k = set.particleBubble[i];
            if (k != bubbles::kNoBubble) particleBubble_[i] = std::int32_t(set.bubbles[k].id);
        }

    // Impacts that entrained air someone hears: an audible bubble born at the impact's time
    // (its bubbles carry it exactly; those above 20 kHz are inaudible).
    impactTimes_.clear();
    for (const bubbles::Impact& imp : module_->subgridBubbles().impacts()) {
        bool audible = false;
        for (const bubbles::BubbleEvent& e : module_->frameEvents())
            audible = audible || (e.kind == bubbles::BubbleEventKind::Created && (e.flags & bubbles::kSubgrid) &&
                                  (e.flags & bubbles::kAudible) && e.time == imp.time);
        if (imp.spawned > 0 && audible) impactTimes_.push_back(imp.time);
    }
    for (const bubbles::BubbleEvent& e : module_->frameEvents()) {
        const BubbleEventRow r = toRow(e);
        ++counts_[r.kind];
        rows.push_back(r);
    }
#else
    (void)particles, (void)rows;
#endif
}

}  // namespace mn::runtime
