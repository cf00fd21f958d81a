#pragma once
// Runs one case (Scenes.h) through the modules' real APIs and measures it:
//   mn::sph::readSphConfig + twophase::readAirConfig/configurePhases -> Simulation
//   -> twophase::TwoPhase::stepAdaptive until the duration, one frame (1/60 s) at
//   a time; per frame, when asked: BubbleClusterer + BubbleTracker (+ SubgridBubbles)
//   and SurfaceExtractor, as the sandbox would run them.
// Every step's diagnostics go to a StabilityClassifier; a SimulationError stops
// the run with verdict nan (non-finite) or stalled (too many substeps).
// Cost = wall time of stepping and per-frame systems / simulated time (an
// observer's time excluded).
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "Scenes.h"
#include "StabilityClassifier.h"

namespace mn::sph {
class Simulation;
}

namespace mn::bench {

struct CaseResult {
    CaseSpec spec;
    Verdict verdict = Verdict::Stable;
    std::string reason = "stable";
    double wallSeconds = 0;         // stepping + per-frame systems [s]
    double simulatedSeconds = 0;    // reached [s]
    std::uint64_t steps = 0;
    std::size_t particles = 0, liquid = 0, air = 0;  // at the end
    double costPerSimSecond = 0;    // wallSeconds / simulatedSeconds
    double usPerParticleStep = 0;   // SPH stepping only [us]
    double meanDt = 0;              // [s]
    double meanSolverIterations = 0;      // DFSPH: constant-density (or the solver's only) iterations a step
    double meanDivergenceIterations = 0;  // DFSPH: divergence iterations a step
    // accuracy
    double avgDensityError = 0;     // mean over steps of the mean liquid density error (fraction)
    double maxDensityError = 0;     // max over steps
    double hydroError = NAN;        // tank: |<p> - rho0 g d| / (rho0 g H) by depth, time-averaged over the second half
    std::vector<std::pair<double, double>> hydroProfile;  // tank: (mean depth [m], mean pressure [Pa]) per bin
    double energyStart = 0, energyEnd = 0;  // mechanical energy (kinetic + potential above the floor) [J]
    double energyDrift = 0;         // (E_end - E_start) / (M g H_fluid), H_fluid the initial liquid height: signed
    double frontX = NAN;            // dambreak: largest x of liquid at the end [m]
    double airCentroidY = NAN;      // bubble: mean height of the air particles at the end [m]
    int bubbleCount = 0;            // resolved bubbles at the end
    double meanBubbleRadius = 0;    // mean volume-equivalent radius at the end [m]
    double maxBubbleRadius = 0;     // [m]
    std::uint64_t bubbleEvents = 0; // tracker events over the run
    std::uint64_t subgridSpawned = 0;  // sub-grid bubble Created events
    // Resolved entrainment (twophase::TwoPhaseDiagnostics): air particles the life cycle
    // made in closed voids, voids below the resolved size handed over at once, the most
    // closed voids at one search, and the first step that made either [s].
    std::size_t airCreated = 0, voidsHandedOver = 0, maxVoids = 0;
    double firstEntrainment = NAN;
    // Drop impacts the sub-grid model detected (SubgridBubbles::impacts()).
    struct Impact {
        double time = 0, speed = 0, diameter = 0, froude = 0, weber = 0;  // [s], [m/s], [m]
        int regime = 0;     // 0 none, 1 regular, 2 irregular (bubbles::ImpactRegime)
        unsigned spawned = 0;  // sub-grid bubbles it made
    };
    std::vector<Impact> impacts;
    double bubblesMs = 0, surfaceMs = 0;  // per-frame systems, summed [ms]
    std::size_t surfaceTriangles = 0;     // last frame
    double calmMaxSpeed = NAN;      // rest check: the liquid's largest speed after spec.settleTime [m/s]
};

// Called after every step with the stepped simulation (a case's own measurement,
// e.g. a dam break's front against time); outside the timed region.
using StepObserver = std::function<void(const sph::Simulation&)>;

// `done`, when given, is asked after every step: true ends the run there (a case that
// has measured what it needs); the simulated time is then less than spec.duration.
// `onStart`, when given, is called once after initialisation, before the first step (a
// case's initial state, e.g. an oscillating drop's velocity field); outside the timed region.
using StartHook = std::function<void(sph::Simulation&)>;

CaseResult runCase(const CaseSpec& spec, const StepObserver& onStep = {}, const std::function<bool()>& done = {},
                   const StartHook& onStart = {});

}  // namespace mn::bench
