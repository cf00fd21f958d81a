#pragma once
// Where air particles come from and where they go (no scene fills the
// container with air): seeded in the scene's regions at initialisation,
// created where the liquid entrains air, removed when trapped air escapes at
// the free surface. Every creation and removal is counted (diagnostics), so
// mass and count per phase are conserved up to those counts.
//
// Seeding: liquid particles inside an air block become air (the same lattice,
// so nothing overlaps); with `fill`, empty lattice points of the block inside
// the container get new air particles. Air seeded inside the liquid starts
// trapped.
//
// Entrainment (where the impact says air is trapped, in the spirit of Ihmsen et
// al. 2011's trapped-air heuristic): an impactor is a liquid particle at the
// free surface (colour AND number density, which counts both phases and the
// walls, below surfaceColour: next to a bubble the colour is low but the
// number density full; and no wall in its support, where the colour is low from
// the gap to the wall particles) that approaches another
// liquid particle at a relative normal speed V >= minImpactSpeed (a drop or a
// crest closing onto the surface). Its diameter d = (6 V_p / pi)^(1/3) (V_p
// its volume) and V give Fr = V^2 / (g d) and We = rho V^2 d / sigma; below
// the lower edge of the entrainment band of Oguz & Prosperetti 1990 (JFM 219),
// We < 41.3 Fr^0.179, the impactor coalesces without trapping air. Otherwise
// it counts, once per cooldown, and adds volumeFraction * V_p to the
// entrained-air volume. volumeFraction 0.064 = (0.2 mm / 0.5 mm)^3 is the
// bubble-to-drop volume ratio of regular entrainment (a 1 mm drop of rain
// leaves a 0.2 mm bubble, Pumphrey & Elmore 1990); applied to every impactor
// it is an estimate, not a resolved cavity. Whenever the gathered volume
// reaches one air particle's volume, an air particle is made half a spacing
// outside the surface of the fastest impactor whose site is empty (no particle
// within 0.6 spacing) and covered by liquid above (the liquid is closing over
// it), moving with it. At most maxPerStep per step; nothing above
// maxAirParticles; no entrainment without gravity (Fr undefined).
//
// Escape: a trapped air particle that is mostly not in liquid (colour <
// escape.colour) and open above (no particle of either phase within h above it,
// higher than kEscapeCoverHeight h) has left the liquid through the free
// surface: it is removed. The inside of a bubble (covered by liquid, or by the
// bubble's upper air) is never removed; a bubble breaking the surface is
// removed from its top down.
#include <cstdint>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/twophase/AirCoupling.h"
#include "minnaert/sph/twophase/AirConfig.h"
#include "minnaert/sph/twophase/TwoPhaseDiagnostics.h"

namespace mn::sph {
class Simulation;
}

namespace mn::sph::twophase {

inline constexpr float kEscapeCoverHeight = 0.3f;

// The entrainment criterion: an impactor of diameter d [m] hitting the liquid at
// V [m/s] entrains air when We >= 41.3 Fr^0.179 (lower edge of the band of Oguz
// & Prosperetti 1990), Fr = V^2 / (g d), We = rho V^2 d / sigma. False without
// gravity or surface tension.
bool impactEntrainsAir(float speed, float diameter, float gravity, float density, float sigma);

class AirLifecycle {
public:
    explicit AirLifecycle(const AirConfig& config) : config_(config) {}

    // After Simulation::initialize: the scene's air blocks. Returns the number of
    // air particles made.
    std::size_t seed(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& columns);

    // After the coupling of a step: trapped flags, escape (removal), entrainment
    // (creation). Structural: call between steps only.
    void update(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& columns, float dt,
                TwoPhaseDiagnostics& diagnostics);

private:
    const AirConfig& config_;
    struct Candidate {
        float speed;         // relative normal impact speed [m/s]
        std::uint32_t row;   // the impactor
        bool site;           // the site outside its surface is free and covered
    };
    double entrainedVolume_ = 0;  // [m^3] entrained air not yet made into particles
    std::vector<std::vector<Candidate>> chunkCandidates_;
    std::vector<std::uint8_t> escape_;
    std::vector<std::uint8_t> trappedBefore_;
};

}  // namespace mn::sph::twophase
