#include "minnaert/sph/twophase/TwoPhaseModule.h"

namespace mn::sph::twophase {

void TwoPhaseModule::registerWith(Registry& registry) {
    World& world = registry.world();
    Simulation& sim = world.resource<Simulation>("sph.simulation");
    twoPhase_ = &world.addResource<TwoPhase>("twophase", std::make_unique<TwoPhase>(sim, config_));
    for (const std::string& r : TwoPhase::resources()) registry.declareResource(r);
    // The same system and force access that the Simulation's own step has.
    registry.addSystem(Phase::Step, twoPhase_->stepSystem());
    const auto [reads, writes] = twoPhase_->forceAccess();
    registry.extendSystem(Phase::Step, "sph.forces", reads, writes);
}

}  // namespace mn::sph::twophase
