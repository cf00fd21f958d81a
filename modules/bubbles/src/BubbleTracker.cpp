#include "minnaert/bubbles/BubbleTracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mn::bubbles {

const char* kindName(BubbleEventKind kind) {
    switch (kind) {
        case BubbleEventKind::Created: return "created";
        case BubbleEventKind::Merged: return "merged";
        case BubbleEventKind::Split: return "split";
        case BubbleEventKind::Popped: return "popped";
    }
    return "?";
}

float eventRadius(const Bubble& b, const TrackerConfig& c) {
    if (c.radiusRule == RadiusRule::Volume) return b.radiusVolume;
    return std::max(b.radiusFarthest, c.particleRadius);
}

BubbleTracker::BubbleTracker(const TrackerConfig& c) : config_(c) {
    if (!(c.popSurfaceDepth >= 0)) throw std::invalid_argument("TrackerConfig.popSurfaceDepth: must be >= 0");
    if (!(c.particleRadius >= 0)) throw std::invalid_argument("TrackerConfig.particleRadius: must be >= 0");
}

void BubbleTracker::reset() {
    marks_.clear();
    live_.clear();
    stamp_ = 0;
    nextId_ = 1;
}

BubbleEvent BubbleTracker::makeEvent(double time, BubbleEventKind kind, const Bubble& b, std::uint32_t id,
                                     std::uint32_t other) const {
    BubbleEvent e;
    e.time = time;
    e.kind = kind;
    e.bubbleId = id;
    e.otherId = other;
    e.radius = eventRadius(b, config_);
    e.depth = b.depth;
    e.position = b.centre;
    return e;
}

float BubbleTracker::lastRadius(std::uint32_t id) const {
    const auto it = std::lower_bound(live_.begin(), live_.end(), id, [](const Live& l, std::uint32_t v) { return l.id < v; });
    return it != live_.end() && it->id == id ? eventRadius(it->last, config_) : 0.0f;
}

void BubbleTracker::trappedLastUpdate(std::span<const Entity> ids, std::vector<std::uint8_t>& out) const {
    out.assign(ids.size(), 0);
    if (stamp_ == 0) return;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const Entity e = ids[i];
        out[i] = e.index < marks_.size() && marks_[e.index].stamp == stamp_ && marks_[e.index].generation == e.generation;
    }
}

void BubbleTracker::update(double time, BubbleSet& set, std::span<const Entity> ids,
                           std::vector<BubbleEvent>& events) {
    if (ids.size() != set.particleBubble.size())
        throw std::invalid_argument("BubbleTracker::update: one id per clustered particle is needed");
    const std::uint32_t prevStamp = stamp_;
    const std::uint32_t stamp = ++stamp_;
    const std::size_t nb = set.bubbles.size();
    // 1. Overlaps (current bubble, previous id, shared particles), sorted by bubble then id.
    overlaps_.clear();
    for (std::size_t b = 0; b < nb; ++b) {
        prevIds_.clear();
        for (std::uint32_t i : set.particlesOf(b)) {
            const Entity e = ids[i];
            if (e.index < marks_.size()) {
                const Mark& m = marks_[e.index];
                if (prevStamp != 0 && m.stamp == prevStamp && m.generation == e.generation)
                    prevIds_.push_back(m.bubbleId);
            }
        }
        std::sort(prevIds_.begin(), prevIds_.end());
        for (std::size_t k = 0; k < prevIds_.size();) {
            std::size_t j = k;
            while (j < prevIds_.size() && prevIds_[j] == prevIds_[k]) ++j;
            overlaps_.push_back({std::uint32_t(b), prevIds_[k], std::uint32_t(j - k)});
            k = j;
        }
    }
    // 2. Each previous id's best successor (most shared particles, then lower bubble index).
    std::vector<Overlap> byPrev = overlaps_;
    std::sort(byPrev.begin(), byPrev.end(), [](const Overlap& a, const Overlap& b) {
        if (a.prevId != b.prevId) return a.prevId < b.prevId;
        if (a.count != b.count) return a.count > b.count;
        return a.bubble < b.bubble;
    });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> best;  // (prevId, bubble), ascending prevId
    for (std::size_t k = 0; k < byPrev.size(); ++k)
        if (k == 0 || byPrev[k].prevId != byPrev[k - 1].prevId) best.push_back({byPrev[k].prevId, byPrev[k].bubble});
    auto bestOf = [&](std::uint32_t prevId) {
        auto it = std::lower_bound(best.begin(), best.end(), std::make_pair(prevId, 0u));
        return it != best.end() && it->first == prevId ? it->second : kNoBubble;
    };
    // 3. Identities and births/merges, bubble by bubble (overlaps_ is grouped by bubble).
    std::vector<Live> nextLive;
    nextLive.reserve(nb);
    std::size_t k = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        std::uint32_t keep = 0, keepCount = 0, parent = 0, parentCount = 0;
        const std::size_t first = k;
        for (; k < overlaps_.size() && overlaps_[k].bubble == b; ++k) {
            const Overlap& o = overlaps_[k];
            if (bestOf(o.prevId) == b) {
                if (o.count > keepCount || (o.count == keepCount && o.prevId < keep)) {
                    keep = o.prevId;
                    keepCount = o.count;
                }
            } else if (o.count > parentCount || (o.count == parentCount && o.prevId < parent)) {
                parent = o.prevId;
                parentCount = o.count;
            }
        }
        Bubble& bub = set.bubbles[b];
        if (keep != 0) {
            bub.id = keep;
            for (std::size_t j = first; j < k; ++j)
                if (overlaps_[j].prevId != keep && bestOf(overlaps_[j].prevId) == b) {
                    BubbleEvent e = makeEvent(time, BubbleEventKind::Merged, bub, keep, overlaps_[j].prevId);
                    e.otherRadius = lastRadius(overlaps_[j].prevId);
                    events.push_back(e);
                }
        } else {
            bub.id = nextId_++;
            BubbleEvent e = makeEvent(time, parent ? BubbleEventKind::Split : BubbleEventKind::Created, bub, bub.id,
                                      parent);
            if (parent) e.otherRadius = lastRadius(parent);
            if (prevStamp == 0) e.flags |= kInitial;
            events.push_back(e);
        }
        nextLive.push_back({bub.id, bub});
    }
    // 4. Previous bubbles that no current bubble continues or absorbed: popped.
    for (const Live& l : live_) {
        if (bestOf(l.id) != kNoBubble) continue;
        BubbleEvent e = makeEvent(time, BubbleEventKind::Popped, l.last, l.id, 0);
        if (l.last.depth <= config_.popSurfaceDepth + e.radius) e.flags |= kAtSurface;
        events.push_back(e);
    }
    std::sort(nextLive.begin(), nextLive.end(), [](const Live& a, const Live& b) { return a.id < b.id; });
    live_.swap(nextLive);
    // 5. Marks for the next frame.
    for (std::size_t b = 0; b < nb; ++b)
        for (std::uint32_t i : set.particlesOf(b)) {
            const Entity e = ids[i];
            if (e.index >= marks_.size()) marks_.resize(std::size_t(e.index) + 1 + marks_.size() / 2);
            marks_[e.index] = {e.generation, set.bubbles[b].id, stamp};
        }
}

}  // namespace mn::bubbles
