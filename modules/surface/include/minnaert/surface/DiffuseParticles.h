#pragma once
// Spray, foam and air bubbles that the SPH resolution cannot hold: diffuse
// particles after Ihmsen, Akinci, Gissler & Teschner 2012, "Unified spray,
// foam and bubbles for particle-based fluids" (CGI 2012), simplified.
//
// Each step reads the liquid particles (positions, velocities) and
//   1. moves the diffuse particles, each by its class, from its number of
//      liquid neighbours within h (2 spacings): < 6 spray (ballistic: gravity and
//      a linear air drag, integrated exactly), 6..24 foam (carried by the liquid's
//      averaged velocity, Ihmsen eq. 9), > 24 bubble (buoyancy and drag towards
//      the liquid's velocity, eq. 10); foam ages (sec. 4.3) and dies at the end of
//      its lifetime; a particle that leaves the container is removed;
//   2. spawns new ones at liquid particles with the potentials of sec. 4.1:
//      trapped air I_ta from the velocity differences to the neighbours (eq. 2),
//      wave crests I_wc from the surface's convex curvature where the liquid moves
//      along its normal (eqs. 4-6), kinetic energy I_k (eq. 7, here per unit mass
//      so the thresholds are speeds), each clamped to [0, 1] by
//      Phi(I) = (min(I, max) - min(I, min)) / (max - min) (eq. 1); a particle makes
//      n = I_k (k_ta I_ta + k_wc I_wc) dt of them (eq. 8), fractions rounded by a
//      hash, placed in the cylinder its velocity sweeps in dt (sec. 4.1).
// Kept from the paper: the three potentials, the neighbour-count classes, the
// three motions, foam lifetimes. Left out: the spawn velocity's radial spread, the
// potentials' per-particle lifetime scaling; the wave crest's surface test is a
// neighbour-asymmetry ratio instead of the colour-field gradient.
//
// Deterministic: the same input gives the same particles on any number of threads
// (per-particle work in parallel, spawning and removal in particle order, random
// numbers from a hash of the step and particle index). At most maxParticles live;
// spawning stops at the cap. SI units.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"

namespace mn::surface {

// Scene keys, "surface": {"spray": {...}} (all optional):
//   enabled        bool   true    simulate and draw diffuse particles
//   maxParticles   [1]    20000   cap on live diffuse particles
//   radius         [m]    0.0015  drawn radius of one diffuse particle
//   lifetime       [s]    1.5     mean foam lifetime (each in [0.5, 1.5] x this)
//   drag           [1/s]  2       spray's linear air drag (0: ballistic)
//   trappedAirRate [1/s]  1000    k_ta, particles per second at full potential
//   waveCrestRate  [1/s]  1000    k_wc
//   speedMin, speedMax [m/s] 0.5, 2.5   kinetic-energy potential 0 below, 1 above
struct SprayConfig {
    bool enabled = true;
    int maxParticles = 20000;
    double radius = 0.0015;
    double lifetime = 1.5;
    double drag = 2.0;
    double trappedAirRate = 1000;
    double waveCrestRate = 1000;
    double speedMin = 0.5;
    double speedMax = 2.5;
};
// Reads "spray" inside the given (surface) section; finish() is called on it.
SprayConfig readSprayConfig(ConfigReader& surfaceSection);

enum class DiffuseKind : std::uint8_t { Spray, Foam, Bubble };

struct DiffuseSettings {
    float spacing = 0.01f;             // [m] liquid particle spacing; h = 2 spacing
    Vec3f gravity{0, -9.81f, 0};       // [m/s^2]
    std::size_t maxParticles = 20000;
    float lifetime = 1.5f;             // [s] mean foam lifetime
    float drag = 2.0f;                 // [1/s] spray: dv/dt = g - drag v
    float buoyancy = 2.0f;             // k_b: bubbles rise with -k_b g (Ihmsen eq. 10)
    float bubbleDrag = 0.5f;           // k_d: bubbles follow the liquid (eq. 10)
    float trappedAirRate = 1000, waveCrestRate = 1000;  // [1/s] k_ta, k_wc (eq. 8)
    float trappedAirMin = 1, trappedAirMax = 5;         // [m/s] I_ta clamp (eq. 2 units)
    float waveCrestMin = 0.2f, waveCrestMax = 1;        // [1] I_wc clamp (edges of a sheet: 0.5-1.5)
    float speedMin = 0.5f, speedMax = 2.5f;             // [m/s] I_k: E/m = v^2/2 clamp
    // Neighbour counts of the classes (of about 33 within h in bulk liquid, 20-22 at a flat
    // surface's top layer).
    int sprayBelow = 6, bubbleAbove = 24;
    float maxSubstep = 1.0f / 60;                     // [s] advection substep
    // Throws std::invalid_argument naming the bad field.
    void validate() const;
};
DiffuseSettings makeDiffuseSettings(const SprayConfig& config, float spacing, Vec3f gravity);

struct DiffuseInput {
    std::span<const Vec3f> positions;   // [m] liquid particles
    std::span<const Vec3f> velocities;  // [m/s]
    std::span<const std::uint8_t> liquid = {};  // nonzero = liquid; empty: all liquid
    // Where diffuse particles may live (the container's inside); empty: everywhere.
    std::function<bool(Vec3f)> inside = {};
};

struct DiffuseStats {
    std::size_t spawned = 0, removed = 0;  // in the last step
    std::size_t spray = 0, foam = 0, bubble = 0;
    double ms = 0;  // wall time of the last step
};

class DiffuseParticles {
public:
    explicit DiffuseParticles(const DiffuseSettings& settings);

    // Advances by dt [s] (> 0) against the liquid as given. Throws std::invalid_argument
    // on mismatched spans or a bad dt.
    void step(JobSystem& jobs, const DiffuseInput& liquid, float dt);
    void clear();
    // Adds one particle (tests, emitters); false at the cap.
    bool add(Vec3f position, Vec3f velocity, DiffuseKind kind, float lifetime);

    std::size_t size() const { return position_.size(); }
    std::span<const Vec3f> positions() const { return position_; }
    std::span<const Vec3f> velocities() const { return velocity_; }
    std::span<const DiffuseKind> kinds() const { return kind_; }
    // Remaining lifetime over the initial one, in (0, 1].
    float lifeFraction(std::size_t i) const { return life_[i] / lifetime0_[i]; }
    const DiffuseStats& stats() const { return stats_; }
    const DiffuseSettings& settings() const { return settings_; }

private:
    struct Grid;
    DiffuseSettings settings_;
    DiffuseStats stats_;
    std::uint64_t stepIndex_ = 0;
    std::vector<Vec3f> position_, velocity_;
    std::vector<DiffuseKind> kind_;
    std::vector<float> life_, lifetime0_;
    // scratch
    std::vector<std::uint32_t> liquidIndex_;  // liquid particles' indices into the input
    std::vector<std::uint32_t> sorted_;        // liquid particle (index into liquidIndex_) per slot
    std::vector<std::uint32_t> cellBegin_;     // slot range per grid cell (+1)
    std::vector<std::uint32_t> cellFill_;
    std::vector<std::uint32_t> slotCell_;      // grid cell per slot
    std::vector<std::uint8_t> nearFast_;       // per grid cell: a fast particle in it or next to it
    std::vector<Vec3f> sortedX_, sortedV_, normal_;
    std::vector<float> spawnCount_;
    std::vector<std::uint8_t> keep_;
};

}  // namespace mn::surface
