#pragma once
// Liquid and air (thesis ch. 3.2) on top of mn::sph::Simulation: the air phase's
// parameters, the colour-field surface tension (3.14-3.18) and buoyancy (3.21)
// forces, the air coupling that keeps the real density ratio stable
// (AirCoupling.h), seeding / entrainment / escape (AirLifecycle.h) and the
// two-phase diagnostics.
//
//   mn::ConfigReader scene = mn::ConfigReader::fromFile("scenes/drop_into_pool.json");
//   mn::sph::SceneConfig sph = mn::sph::readSphConfig(scene);
//   auto air = mn::sph::twophase::readAirConfig(scene);
//   mn::sph::twophase::configurePhases(air, sph);     // air phase table entry, before the Simulation
//   mn::sph::Simulation sim(sph);
//   mn::sph::twophase::TwoPhase twoPhase(sim, air);
//   twoPhase.initialize(jobs);                          // sim.initialize + seeding + forces
//   twoPhase.advance(jobs, 1.0 / 60);                   // adaptive substeps of sim.step
//
// The air's update after each step is the system "twophase.afterStep"
// (stepSystem()): the constructor adds it to the Simulation's own step, so
// sim.step() runs it after sph.integrate; with the engine, TwoPhaseModule
// registers the same system. A scene without "air" (or enabled false) runs
// liquid only: the system does nothing.
#include <memory>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/twophase/AirConfig.h"
#include "minnaert/sph/twophase/AirCoupling.h"
#include "minnaert/sph/twophase/AirLifecycle.h"
#include "minnaert/sph/twophase/TwoPhaseDiagnostics.h"

namespace mn::sph::twophase {

// Sets the air entry of the phase table (rest density, viscosity, mass, stiffness when
// given), the number-density estimate and the air-air pairs when air is enabled, and
// resolves the coupling model when the scene named none (projection with "dfsph", drag
// with "wcsph"/"tait"). Throws mn::ConfigError for a model the solver does not take.
void configurePhases(AirConfig& air, SceneConfig& sph);

class TwoPhase {
public:
    // Adds stepSystem() to sim's step and, with air, the forces (surface tension,
    // buoyancy, step-start record), whose Force::declare extends sph.forces: the
    // TwoPhase must live as long as sim is stepped.
    TwoPhase(Simulation& sim, const AirConfig& config);
    TwoPhase(const TwoPhase&) = delete;
    TwoPhase& operator=(const TwoPhase&) = delete;
    bool enabled() const { return config_.enabled; }

    // sim.initialize, then: matched air stiffness (k_air rho0_air = k_liq rho0_liq)
    // unless the scene gives one, the air's added mass (projection) and the air
    // blocks. Once.
    void initialize(JobSystem& jobs);

    // The system "twophase.afterStep", run after sph.integrate: air coupling,
    // trapped/escape/entrainment, diagnostics (it adds and removes rows).
    SystemDesc stepSystem();
    // The resources stepSystem() and the forces name beyond the SPH module's.
    static const std::vector<std::string>& resources();

    // sim.nextTimeStep + sim.step (which runs twophase.afterStep); returns dt.
    float stepAdaptive(JobSystem& jobs, float maxDt);
    // Substeps until `duration` [s] has passed; returns the count.
    int advance(JobSystem& jobs, double duration);

    const TwoPhaseDiagnostics& diagnostics() const { return diag_; }
    const AirConfig& config() const { return config_; }
    const TwoPhaseColumns& columns() const { return cols_; }
    Simulation& simulation() { return sim_; }
    // Recounts phases, masses and trapped air (also done by afterStep).
    void updateCounts();

private:
    void afterStep(JobSystem& jobs, float dt);  // what twophase.afterStep runs
    void airMotion(JobSystem& jobs);  // projection model: the air's speed diagnostics
    Simulation& sim_;
    AirConfig config_;
    TwoPhaseColumns cols_{};
    AirCoupling coupling_;
    AirLifecycle lifecycle_;
    TwoPhaseDiagnostics diag_{};
    bool initialized_ = false;
};

}  // namespace mn::sph::twophase
