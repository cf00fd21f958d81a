#pragma once
// Sub-grid bubbles: the bubbles far smaller than a particle that make the
// bright sound of drops and splashes (2-16 kHz), as light entities.
//
// Where they come from (detected on the particle data, every frame):
//  - Drop impacts. Liquid cells are grouped into connected components (6
//    neighbours, as for bubbles); a component of at most maxDropParticles
//    liquid particles is a DROP, larger ones are the BODY (pool). Drops are
//    followed through their particles' stable ids; when most of a drop's
//    particles are in the body one frame later, the drop hit it: speed V = its
//    last downward speed, diameter d from its volume. The regime follows
//    Prosperetti & Oguz 1993 (Entrainment.h): regular -> one bubble with a
//    log-normal radius near 0.2 mm (Pumphrey & Elmore 1990); irregular -> a
//    Poisson number (mean irregularMeanCount) from the splash spectrum; below
//    the band -> none.
//  - Splashes and closing waves. A body surface cell (liquid, empty cell above)
//    whose liquid moves down faster than the liquid two cells below it, by more
//    than splashSpeed, is plunging into the surface: it entrains a Poisson
//    number of bubbles, mean splashRate * cellArea * (dv - splashSpeed) * dt,
//    with radii from the Deane & Stokes 2002 spectrum (SizeDistribution.h),
//    R^-3/2 below the Hinze scale and R^-10/3 above. Particles that were in a
//    drop in the previous frame are left out (the impact rule counts them).
// What they do: ride the liquid (mean velocity of the liquid particles in the
// 27 cells around), rise at their terminal speed (Entrainment.h), and pop at
// the surface (depth <= radius, or out of the liquid), or vanish after
// maxLifetime. They produce Created and Popped events (flag kSubgrid) like
// resolved bubbles; ids have the top bit set so they never collide.
// Event times lie inside the frame that found them: an impact's bubbles at the
// drop's estimated contact time (its lowest particle, falling freely from its
// last speed, coming within a spacing of the body's top particle under it; up
// to a frame after this one, since the components join a cell before contact), a splash's at uniform random times over the frame (a Poisson
// process), a pop where the bubble's depth, linear over the frame, met its radius.
//
// Deterministic: serial passes in ascending cell/particle order with one
// fixed-seed std::mt19937; the only parallel part (component labels) does not
// depend on threads. Thread safety: one instance per stream, not shared.
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "minnaert/acoustics/Medium.h"
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleEvent.h"
#include "minnaert/bubbles/Entrainment.h"
#include "minnaert/bubbles/SizeDistribution.h"
#include "minnaert/engine/Storage.h"

namespace mn::bubbles {

struct SubgridConfig {
    bool enabled = true;
    acoustics::Medium medium{};           // liquid density, viscosity, surface tension, gravity
    float liquidParticleVolume = 1e-6f;   // [m^3] volume of one liquid particle
    int maxDropParticles = 400;           // liquid components up to this size are drops
    bool drops = true;                    // detect drop impacts
    double regularRadius = 0.22e-3;       // [m] median radius of the regular-entrainment bubble
    double regularSpread = 0.15;          // sigma of ln R
    double irregularMeanCount = 2.0;      // bubbles per irregular impact (Poisson mean)
    bool splashes = true;                 // detect plunging surface cells
    double splashSpeed = 0.5;             // [m/s] relative downward speed that starts entrainment
    double splashRate = 2.0e4;            // bubbles per (m^2 of surface) per (m/s above splashSpeed) per s [1/m^3]
    double minRadius = 0.1e-3;            // [m] spectrum bounds (Deane & Stokes 2002)
    double hinzeRadius = 1.0e-3;          // [m] Hinze scale
    double maxRadius = 5.0e-3;            // [m]
    double smallSlope = 1.5;              // N ~ R^-smallSlope below the Hinze scale
    double largeSlope = 10.0 / 3.0;       // N ~ R^-largeSlope above
    int maxBubbles = 4096;                // live sub-grid bubbles at most (spawns beyond are dropped)
    double maxLifetime = 10.0;            // [s]
    std::uint32_t seed = 1;
    int upAxis = 1;
};

struct Impact {
    double time = 0;
    Vec3f position{};      // where the bubble(s) start [m]
    double speed = 0;      // downward impact speed [m/s]
    double diameter = 0;   // drop diameter [m]
    ImpactNumbers numbers{};
    ImpactRegime regime = ImpactRegime::None;
    std::uint32_t spawned = 0;
};

class SubgridBubbles {
public:
    // Throws std::invalid_argument for a bad config (names the field).
    explicit SubgridBubbles(const SubgridConfig& config = {});
    const SubgridConfig& config() const { return config_; }

    // One frame: detects impacts and splashes on the data the clusterer was
    // last run on (its grid, phases, velocities; positions and ids given here),
    // advances the live bubbles by dt and appends the events.
    void update(JobSystem& jobs, double time, double dt, const BubbleClusterer& clusterer,
                std::span<const Vec3f> positions, std::span<const Entity> ids, std::vector<BubbleEvent>& events);

    // Building blocks (also usable alone):
    // a drop of diameter d hitting the surface at `speed` near `point` (regime by Fr/We);
    void spawnForImpact(double time, Vec3f point, double speed, double dropDiameter, std::vector<BubbleEvent>& events,
                        float depth = 0.0f);
    // `count` bubbles from the splash spectrum around `point` (within `spread` [m]).
    void spawnSplash(double time, Vec3f point, std::size_t count, float spread, std::vector<BubbleEvent>& events,
                     float depth = 0.0f);
    // A bubble the resolved model hands over (AirLifecycle.h in the sph module): `born`, a
    // new bubble (a Created event); else the continuation of a resolved one that the
    // particles no longer resolve (no event: it rings no more for changing model).
    void adopt(double time, Vec3f point, float radius, bool born, std::vector<BubbleEvent>& events, float depth = 0.0f);
    // moves live bubbles (liquid velocity + rise) and pops those at the surface.
    void advance(double time, double dt, const BubbleClusterer& clusterer, std::vector<BubbleEvent>& events);

    // Live bubbles (structure of arrays).
    std::size_t size() const { return id_.size(); }
    std::span<const std::uint32_t> ids() const { return id_; }
    std::span<const Vec3f> positions() const { return position_; }
    std::span<const float> radii() const { return radius_; }
    // Impacts seen in the last update.
    const std::vector<Impact>& impacts() const { return impacts_; }
    std::uint64_t droppedSpawns() const { return dropped_; }
    const BrokenPowerLaw& splashSpectrum() const { return spectrum_; }
    const LogNormalRadius& regularRadius() const { return regular_; }
    void reset();

private:
    void spawnOne(double time, Vec3f p, float radius, float depth, std::vector<BubbleEvent>& events);
    void detectDrops(JobSystem& jobs, double time, double dt, const BubbleClusterer& c, std::span<const Vec3f> positions,
                     std::span<const Entity> ids, std::vector<BubbleEvent>& events);
    void detectSplashes(double time, double dt, const BubbleClusterer& c, std::span<const Vec3f> positions,
                        std::span<const Entity> ids, std::vector<BubbleEvent>& events);
    bool wasInDrop(Entity e) const;

    SubgridConfig config_;
    BrokenPowerLaw spectrum_;
    LogNormalRadius regular_;
    std::mt19937 rng_;
    std::uint32_t nextId_ = 1;
    std::uint64_t dropped_ = 0;
    // live bubbles
    std::vector<std::uint32_t> id_;
    std::vector<Vec3f> position_;
    std::vector<float> radius_, age_, depth_;
    // drops of the previous frame and per-particle marks
    struct Drop {
        std::uint32_t count = 0;
        Vec3f centre{}, velocity{};
        float bottom = 3.4e38f;    // lowest particle [m, up axis]
        float bodyTop = -3.4e38f;  // the body's surface under it [m, up axis]
    };
    struct Mark {
        std::uint32_t generation = 0, drop = 0, stamp = 0;
    };
    std::vector<Drop> drops_, prevDrops_;
    std::vector<Mark> marks_;
    std::uint32_t stamp_ = 0;
    std::vector<Impact> impacts_;
    // scratch
    std::vector<std::uint32_t> liquidCells_, slot_, parent_, component_, compCount_;
};

}  // namespace mn::bubbles
