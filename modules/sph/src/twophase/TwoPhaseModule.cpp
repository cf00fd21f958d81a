#include "minnaert/sph/twophase/TwoPhaseModule.h"

namespace mn::sph::twophase {

void TwoPhaseModule::registerWith(Registry& registry) {
    World& world = registry.world();
    Simulation& sim = world.resource<Simulation>("sph.simulation");
    twoPhase_ = &world.addResource<TwoPhase>("twophase", std::make_unique<TwoPhase>(sim, config_));
    registry.declareResource("twophase.diagnostics");
    registry.declareResource("air.handovers");
    TwoPhase* tp = twoPhase_;
    // depends on: sph.integrate (particles.position, particles.velocity) - air moved after the step.
    registry.addSystem(Phase::Step, {"twophase.afterStep", {},
                                     {"particles", "particles.position", "particles.velocity", "twophase.diagnostics",
                                      "air.handovers"},
                                     [tp](SystemContext& c) { tp->afterStep(c.jobs, float(c.dt)); }});
}

}  // namespace mn::sph::twophase
