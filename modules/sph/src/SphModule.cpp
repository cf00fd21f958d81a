#include "minnaert/sph/SphModule.h"

namespace mn::sph {

void SphModule::registerWith(Registry& registry) {
    World& world = registry.world();
    sim_ = &world.addResource<Simulation>("sph.simulation", std::make_unique<Simulation>(world, config_));
    for (const std::string& r : Simulation::stepResources()) registry.declareResource(r);
    // The step's neighbour grid for the frame systems (surface extraction), which declare
    // "sph.grid" in their reads.
    sim_->publishGrid(&world.addResource<PointGridView>("sph.grid", std::make_unique<PointGridView>()));
    // The same systems Simulation::step runs without an engine (with the scene's forces'
    // declarations; nothing else has added any yet).
    for (const SystemDesc& s : sim_->declaredStepSystems()) registry.addSystem(Phase::Step, s);
}

}  // namespace mn::sph
