#include "minnaert/bubbles/Excitation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mn::bubbles {

Excitation::Excitation(const ExcitationConfig& c) : config_(c) {
    auto check = [](float v, const char* field) {
        if (!(v >= 0.0f && v <= 100.0f))
            throw std::invalid_argument(std::string("ExcitationConfig.") + field + ": must be in [0, 100]");
    };
    check(c.created, "created");
    check(c.split, "split");
    check(c.merged, "merged");
    check(c.popped, "popped");
    if (!(c.retrigger >= 0.0 && c.retrigger <= 1e3))
        throw std::invalid_argument("ExcitationConfig.retrigger: must be in [0, 1000] s");
}

void Excitation::reset() {
    lineage_.clear();
    recentPops_.clear();
}

bool Excitation::mayRing(std::uint32_t id, double time) const {
    const auto it = lineage_.find(id);
    return it == lineage_.end() || std::abs(time - it->second.lastRing) >= config_.retrigger;
}

// A resolved bubble where one popped less than `retrigger` ago, overlapping it.
bool Excitation::refound(const BubbleEvent& e) {
    const double t = e.time;
    std::erase_if(recentPops_, [&](const Pop& p) { return t - p.time > config_.retrigger; });
    for (const Pop& p : recentPops_) {
        const float reach = 1.5f * (p.radius + e.radius);
        if (lengthSquared(e.position - p.position) <= reach * reach) return true;
    }
    return false;
}

float Excitation::factor(const BubbleEvent& e) {
    const double t = e.time;
    const bool subgrid = (e.flags & kSubgrid) != 0;
    const bool open = config_.submergedOnly && e.depth < e.radius;
    switch (e.kind) {
        case BubbleEventKind::Created: {
            Lineage& l = lineage_[e.bubbleId];
            if (open || (!subgrid && refound(e))) {
                l.silent = true;
                return 0.0f;
            }
            l.lastRing = t;
            return (e.flags & kInitial) ? 0.0f : config_.created;  // initial air: never born, but it may pop
        }
        case BubbleEventKind::Split: {
            // The fragment inherits its parent's last ring: a flicker cannot retrigger.
            const auto parent = lineage_.find(e.otherId);
            const Lineage inherited = parent != lineage_.end() ? parent->second : Lineage{};
            const bool ring = !open && !inherited.silent && mayRing(e.otherId, t);
            Lineage& l = lineage_[e.bubbleId];  // (may rehash: parent is not used below)
            l = inherited;
            l.silent = inherited.silent || open;
            if (!ring) return 0.0f;
            l.lastRing = t;
            lineage_[e.otherId].lastRing = t;
            return config_.split;
        }
        case BubbleEventKind::Merged: {
            const bool ok = mayRing(e.bubbleId, t) && mayRing(e.otherId, t);
            Lineage& mine = lineage_[e.bubbleId];  // references survive a rehash
            if (const auto other = lineage_.find(e.otherId); other != lineage_.end()) {
                mine.lastRing = std::max(mine.lastRing, other->second.lastRing);
                mine.silent = mine.silent && other->second.silent;
                lineage_.erase(other);
            }
            if (!ok || mine.silent || !(e.radius > 0)) return 0.0f;
            // Czerski 2011: the amplitude follows the smaller parent. The kept parent's radius
            // follows from volume conservation, R^3 = r_kept^3 + r_absorbed^3.
            const double R = e.radius, ro = std::min(double(e.otherRadius), R);
            const double rk = std::cbrt(std::max(0.0, R * R * R - ro * ro * ro));
            mine.lastRing = t;
            return float(config_.merged * std::min(ro, rk) / R);
        }
        case BubbleEventKind::Popped: {
            bool silent = false;
            if (const auto it = lineage_.find(e.bubbleId); it != lineage_.end()) {
                silent = it->second.silent;
                lineage_.erase(it);
            }
            if (!subgrid) recentPops_.push_back({e.position, e.radius, t});
            return (e.flags & kAtSurface) && !silent ? config_.popped : 0.0f;
        }
    }
    return 0.0f;
}

}  // namespace mn::bubbles
