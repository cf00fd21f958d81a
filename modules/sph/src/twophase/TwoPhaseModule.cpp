#include "minnaert/sph/twophase/TwoPhaseModule.h"

namespace mn::sph::twophase {

void TwoPhaseModule::registerWith(Registry& registry) {
    World& world = registry.world();
    Simulation& sim = world.resource<Simulation>("sph.simulation");
    twoPhase_ = &world.addResource<TwoPhase>("twophase", std::make_unique<TwoPhase>(sim, config_));
    for (const std::string& r : TwoPhase::resources()) registry.declareResource(r);
    // The same system and force access that the Simulation's own step has: the forces the
    // TwoPhase added declared their columns on the Simulation's sph.forces (Force::declare).
    registry.addSystem(Phase::Step, twoPhase_->stepSystem());
    for (const SystemDesc& d : sim.declaredStepSystems())
        if (d.name == "sph.forces") registry.extendSystem(Phase::Step, d.name, d.reads, d.writes);
}

}  // namespace mn::sph::twophase
