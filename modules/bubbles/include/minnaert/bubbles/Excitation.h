#pragma once
// How strongly each bubble event drives its bubble's breathing mode, relative to
// a bubble born by pinch-off: the factor that multiplies the acoustics'
// amplitude A(R) (minnaert/acoustics/BubbleAcoustics.h) before the voice starts.
//
// The physics, per event kind:
//  - Created: a bubble pinches off (a closing crater, a plunging splash, a
//    fragment). The collapse of the neck that joined it to the air forces its
//    volume far faster than its period, so it rings at full strength
//    (Deane & Czerski 2008, JASA 123 EL126; Longuet-Higgins 1992, JFM 240).
//    A "bubble" whose centre is less than its radius below the surface is an
//    open cavity, not a closed bubble: it does not ring (submergedOnly), and
//    neither does the scene's initial air (kInitial), which was never born.
//  - Split: the fragment is born by a pinch-off, but at a resolved scale most
//    splits are a cluster losing a one-cell bridge: weaker by default (split).
//  - Merged: coalescence excites the new bubble's resonance with an amplitude
//    that scales with the radius of the SMALLER parent (Czerski 2011, JASA 129
//    EL83): factor merged x r_small / R.
//  - Popped at the surface: the film ruptures, a short broadband pop
//    (PopModel.h), quiet against the ring (popped, a choice: no measured ratio
//    is used); an open cavity makes no pop. Vanished under water (handed over,
//    dissolved): silent.
//  - A bubble that simply persists makes no event and no sound.
// Event storms, at the resolution limit:
//  - a bubble lineage (a bubble with the fragments it splits into and the
//    bubbles it absorbs) rings at most once per `retrigger` seconds, so a
//    cluster flickering between one and two components keeps no drone going;
//  - a resolved bubble that pops and is found again at the same place within
//    `retrigger` (a void opening to the surface and closing for a frame or two,
//    whose air the two-phase model releases and makes anew) is the same air
//    pocket, not a new pinch-off: the new bubble and its next pop are silent.
//
// Deterministic (no threads, state keyed by bubble id and event time); one
// instance per stream.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "minnaert/bubbles/BubbleEvent.h"

namespace mn::bubbles {

struct ExcitationConfig {
    float created = 1.0f;       // pinch-off at birth [-]
    float split = 0.3f;         // a fragment's birth [-]
    float merged = 0.3f;        // coalescence, times r_small / R [-]
    float popped = 0.1f;        // film-rupture pop at the surface [-]
    bool submergedOnly = true;  // created/split with depth < radius: silent (an open cavity)
    double retrigger = 0.25;    // [s] shortest interval between two rings of one lineage / place
};

class Excitation {
public:
    // Throws std::invalid_argument naming the bad field.
    explicit Excitation(const ExcitationConfig& config = {});
    const ExcitationConfig& config() const { return config_; }

    // The factor for one event (0: silent), updating the state. Events come in
    // frame order (inside a frame, any order).
    float factor(const BubbleEvent& event);
    void reset();
    std::size_t tracked() const { return lineage_.size(); }

private:
    struct Lineage {
        double lastRing = -1e300;  // when it last rang [s]
        bool silent = false;       // an open cavity or a re-found pocket: no pop either
    };
    struct Pop {
        Vec3f position;
        float radius;
        double time;
    };
    bool mayRing(std::uint32_t id, double time) const;
    bool refound(const BubbleEvent& e);
    ExcitationConfig config_;
    std::unordered_map<std::uint32_t, Lineage> lineage_;  // by bubble id
    std::vector<Pop> recentPops_;                          // resolved pops of the last `retrigger` s
};

}  // namespace mn::bubbles
