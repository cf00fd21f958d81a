#pragma once
// The SPH simulation as an engine module. registerWith adds the "particles"
// table (through Simulation) and Simulation::stepSystems() as Phase::Step systems
// (sph.emit, sph.grid, sph.density, sph.forces, sph.divergence, sph.pressure,
// sph.integrate; their declared access is in docs/ARCHITECTURE.md's graph).
// Each system runs one stage of Simulation with ctx.dt. The step length is the
// host's: ask nextTimeStep() before Engine::step (the adaptive step), e.g.
//   while (t < frameEnd) engine.step(sph.nextTimeStep(engine.jobs(), frameEnd - t));
// The Simulation is also a world resource "sph.simulation" (other modules find it by name).
#include <memory>

#include "minnaert/engine/Module.h"
#include "minnaert/sph/Simulation.h"

namespace mn::sph {

class SphModule final : public Module {
public:
    explicit SphModule(const SceneConfig& config) : config_(config) {}
    const char* name() const override { return "sph"; }
    void registerWith(Registry& registry) override;

    // Valid after registerWith (Engine::addModule).
    Simulation& simulation() { return *sim_; }
    // Builds container and fluid now (otherwise done lazily by the first step).
    void initialize(JobSystem& jobs) { sim_->initialize(jobs); }
    float nextTimeStep(JobSystem& jobs, float maxDt) { return sim_->nextTimeStep(jobs, maxDt); }

private:
    SceneConfig config_;
    Simulation* sim_ = nullptr;
};

}  // namespace mn::sph
