#pragma once
// The two-phase code as an engine module. Add it AFTER the SphModule; it finds
// the world resource "sph.simulation" and registers TwoPhase::stepSystem()
// ("twophase.afterStep", after sph.integrate: it moves the air and adds and
// removes air rows) and the two-phase forces' columns in sph.forces.
// Call initialize(jobs) once before the first Engine::step (seeding, forces);
// otherwise the first afterStep does it (the first step then runs without them).
// The TwoPhase object is also the world resource "twophase" (diagnostics for the UI).
#include <memory>

#include "minnaert/engine/Module.h"
#include "minnaert/sph/twophase/TwoPhase.h"

namespace mn::sph::twophase {

class TwoPhaseModule final : public Module {
public:
    explicit TwoPhaseModule(const AirConfig& config) : config_(config) {}
    const char* name() const override { return "twophase"; }
    void registerWith(Registry& registry) override;
    void initialize(JobSystem& jobs) { twoPhase_->initialize(jobs); }
    TwoPhase& twoPhase() { return *twoPhase_; }

private:
    AirConfig config_;
    TwoPhase* twoPhase_ = nullptr;
};

}  // namespace mn::sph::twophase
