#pragma once
// Bubble identities across frames (thesis 4.2.3, extended with merge/split).
//
// Each frame's bubbles are matched to the previous frame's through the air
// particles they share, by stable particle ids (Table entities: slot index +
// generation, so a recycled slot is not mistaken for the old particle):
//  - a previous bubble hands its id to the current bubble that holds most of
//    its particles (ties: the lower index);
//  - a current bubble that receives several ids keeps the one with the largest
//    overlap (ties: the older, lower id): the others MERGED into it;
//  - a current bubble that receives no id but shares particles with a previous
//    bubble SPLIT off it and gets a new id;
//  - a current bubble sharing nothing is CREATED with a new id (flag kInitial
//    on the first update: the scene's initial air, not a birth);
//  - a previous bubble whose particles are in no current bubble POPPED (at the
//    surface if its last depth was within popSurfaceDepth (+ its radius), else
//    it vanished).
// An id is born only by Created or Split and ends only by Merged or Popped, so
// a pop always follows its bubble's creation (thesis 4.2.3) and no id pops twice.
//
// Thread safety: not thread safe; one tracker per bubble stream.
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleEvent.h"
#include "minnaert/engine/Storage.h"

namespace mn::bubbles {

enum class RadiusRule { Volume, Farthest };

struct TrackerConfig {
    RadiusRule radiusRule = RadiusRule::Volume;  // radius reported in events
    float popSurfaceDepth = 0.02f;               // [m] a pop this close (+ radius) to the surface is kAtSurface
    float particleRadius = 0.0f;                 // [m] floor for the Farthest rule (one particle's radius)
};

// The radius an event reports for a bubble under a rule.
float eventRadius(const Bubble& b, const TrackerConfig& config);

class BubbleTracker {
public:
    explicit BubbleTracker(const TrackerConfig& config = {});
    const TrackerConfig& config() const { return config_; }

    // Matches `set` (this frame, bubbles' ids are written) to the previous
    // frame and appends the events to `events`. ids[i] is the stable id of
    // input particle i (same indexing as the clustering input).
    void update(double time, BubbleSet& set, std::span<const Entity> ids, std::vector<BubbleEvent>& events);

    // out[i] = 1 when input particle i (stable id ids[i]) was in a bubble at the
    // last update, else 0: the clusterer's hysteresis input.
    void trappedLastUpdate(std::span<const Entity> ids, std::vector<std::uint8_t>& out) const;

    // Bubbles alive after the last update (persistent ids, ascending).
    std::size_t liveCount() const { return live_.size(); }
    std::uint32_t nextId() const { return nextId_; }
    void reset();

private:
    struct Mark {
        std::uint32_t generation = 0;
        std::uint32_t bubbleId = 0;
        std::uint32_t stamp = 0;  // update number that wrote it (0 = never)
    };
    struct Live {
        std::uint32_t id;
        Bubble last;
    };
    float lastRadius(std::uint32_t id) const;  // of a bubble alive after the last update (0: unknown)
    BubbleEvent makeEvent(double time, BubbleEventKind kind, const Bubble& b, std::uint32_t id,
                          std::uint32_t other) const;

    TrackerConfig config_;
    std::vector<Mark> marks_;  // by entity slot index
    std::vector<Live> live_;   // ascending id
    std::uint32_t stamp_ = 0;
    std::uint32_t nextId_ = 1;
    // scratch
    struct Overlap {
        std::uint32_t bubble, prevId, count;
    };
    std::vector<Overlap> overlaps_;
    std::vector<std::uint32_t> prevIds_;
};

}  // namespace mn::bubbles
