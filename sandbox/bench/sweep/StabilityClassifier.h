#pragma once
// Stable or not, and why, from a run's per-step diagnostics (the SPH module's
// mn::sph::Diagnostics reduced to a StepSample each step).
//
// Verdicts, first one met wins:
//   NaN            a non-finite value (energy, speed, dt), or the simulation
//                  threw SimulationError for non-finite state
//   Escape         a particle left the container (Diagnostics::lost > 0)
//   RunawayEnergy  kinetic energy above `energyFactor` x the energy the scene can
//                  release (potential energy of the whole mass falling through
//                  the container's height, plus the initial kinetic energy, plus
//                  `energyFloor`), or a particle faster than `speedFactor` x
//                  the free-fall speed over that height sqrt(2 g H) (plus the
//                  fastest initial speed): energy from nowhere
//   Stalled        the time step collapsed (the simulation threw for too many
//                  substeps, or dt below minStep for a whole run)
//   Restless       a scene that should come to rest does not (only with
//                  StabilityCriteria::settleTime > 0): after the settle time the
//                  liquid's largest speed is above `calmSpeed` (the two-phase rest bound:
//                  5 cm/s), or, at finish(), its kinetic energy over the last half of
//                  the time after settling is above the first half's and above
//                  `calmEnergy` (it does not decay)
//   Stable         none of these by the end of the run
// The speed bound is loose on purpose (10, as in the two-phase tests' sweep,
// tests/twophase/test_stability.cpp): a splash jet may be several times faster
// than the drop that made it, so a single fast particle is not yet runaway; the
// energy bound is the strict one.
// Why these bounds: a closed, passive container can only turn potential energy
// into kinetic energy, so anything above what falling through its full height
// gives is made by the integrator (Monaghan 1992's energy argument; a moving
// container adds its work, which the scene's budget must then include).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mn::bench {

enum class Verdict { Stable, NaN, Escape, RunawayEnergy, Stalled, Restless };
// "stable", "nan", "escape", "runaway_energy", "stalled", "restless"
const char* verdictName(Verdict v);

struct StepSample {
    std::uint64_t step = 0;
    double time = 0;           // [s]
    double dt = 0;             // [s]
    double kineticEnergy = 0;  // [J]
    double maxSpeed = 0;       // [m/s]
    std::size_t lost = 0;      // particles outside the container
    double liquidKineticEnergy = NAN;  // [J] the liquid's alone (rest check; NaN: not measured)
    double maxLiquidSpeed = NAN;       // [m/s] the liquid's largest speed (rest check)
};

struct EnergyBudget {
    double mass = 0;             // total mass [kg]
    double gravity = 9.81;       // |g| [m/s^2]
    double height = 1;           // container height (largest fall) [m]
    double initialKinetic = 0;   // [J]
    double initialMaxSpeed = 0;  // [m/s]
    double extraEnergy = 0;      // work a moving container may do [J]

    double releasable() const { return mass * gravity * height + initialKinetic + extraEnergy; }
    double freeFallSpeed() const;
};

struct StabilityCriteria {
    double energyFactor = 2.0;   // runaway when KE > energyFactor * releasable
    double speedFactor = 10.0;   // runaway when v_max > speedFactor * sqrt(2 g H) + v0 (the two-phase tests' bound)
    double energyFloor = 1e-12;  // [J] so a scene at rest (budget 0) is not runaway at round-off
    // Rest check (off while settleTime is 0): a scene that should calm down.
    double settleTime = 0;       // [s] from this time on the liquid must be calm
    double calmSpeed = 0.05;     // [m/s] largest liquid speed allowed after settleTime
    double calmEnergy = 0;       // [J] liquid kinetic energy below which it counts as decayed
};

class StabilityClassifier {
public:
    StabilityClassifier(EnergyBudget budget, StabilityCriteria criteria = {});

    // Feed one step; returns the verdict so far (stays at the first failure).
    Verdict observe(const StepSample& s);
    // The run stopped with an exception from the simulation.
    Verdict observeError(const std::string& message, bool nonFinite);
    // The run ended: the rest check's energy decay (a no-op without settleTime).
    Verdict finish();

    Verdict verdict() const { return verdict_; }
    bool stable() const { return verdict_ == Verdict::Stable; }
    // Human-readable reason: "stable", or what failed at which step and time.
    const std::string& reason() const { return reason_; }
    std::uint64_t failStep() const { return failStep_; }
    double failTime() const { return failTime_; }
    double peakEnergyRatio() const { return peakEnergyRatio_; }  // max KE / releasable
    std::size_t samples() const { return samples_; }
    // Rest check: the liquid's largest speed after the settle time [m/s] (0 before).
    double calmMaxSpeed() const { return calmMaxSpeed_; }

private:
    void fail(Verdict v, const StepSample& s, std::string why);
    EnergyBudget budget_;
    StabilityCriteria criteria_;
    Verdict verdict_ = Verdict::Stable;
    std::string reason_ = "stable";
    std::uint64_t failStep_ = 0;
    double failTime_ = 0;
    double peakEnergyRatio_ = 0;
    std::size_t samples_ = 0;
    StepSample last_{};
    double calmMaxSpeed_ = 0;
    std::vector<std::pair<double, double>> calmEnergy_;  // (time, liquid KE) after the settle time
};

}  // namespace mn::bench
