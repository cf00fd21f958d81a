#include "minnaert/sph/SphModule.h"

namespace mn::sph {

void SphModule::registerWith(Registry& registry) {
    World& world = registry.world();
    sim_ = &world.addResource<Simulation>("sph.simulation", std::make_unique<Simulation>(world, config_));
    for (const char* r : {"particles", "particles.position", "particles.velocity", "particles.acceleration",
                          "particles.density", "particles.pressure", "sph.grid", "sph.container",
                          "sph.diagnostics"})
        registry.declareResource(r);
    Simulation* sim = sim_;
    // depends on: nothing before it in the step; structural change (drops, reorder) of the table.
    registry.addSystem(Phase::Step, {"sph.emit", {}, {"particles"}, [sim](SystemContext& c) { sim->stageEmit(c.jobs); }});
    // depends on: sph.emit (particles) - grid on the step's positions.
    registry.addSystem(Phase::Step, {"sph.grid", {"particles", "particles.position"}, {"sph.grid", "sph.container"},
                                     [sim](SystemContext& c) { sim->stageGrid(c.jobs); }});
    // depends on: sph.grid (neighbour lists).
    registry.addSystem(Phase::Step, {"sph.density", {"sph.grid", "sph.container", "particles.position"},
                                     {"particles.density"}, [sim](SystemContext& c) { sim->stageDensity(c.jobs); }});
    // depends on: sph.density (densities, DFSPH factors).
    registry.addSystem(Phase::Step, {"sph.forces", {"sph.grid", "particles.position", "particles.velocity",
                                                    "particles.density"},
                                     {"particles.acceleration"},
                                     [sim](SystemContext& c) { sim->stageForces(c.jobs, float(c.dt)); }});
    // depends on: sph.forces (acceleration): v += dt a, then the divergence solve.
    registry.addSystem(Phase::Step, {"sph.divergence", {"sph.grid", "particles.density", "particles.acceleration"},
                                     {"particles.velocity"},
                                     [sim](SystemContext& c) { sim->stageDivergence(c.jobs, float(c.dt)); }});
    // depends on: sph.divergence (velocity).
    registry.addSystem(Phase::Step, {"sph.pressure", {"sph.grid", "particles.density"},
                                     {"particles.velocity", "particles.pressure"},
                                     [sim](SystemContext& c) { sim->stagePressure(c.jobs, float(c.dt)); }});
    // depends on: sph.pressure (velocity).
    registry.addSystem(Phase::Step, {"sph.integrate", {},
                                     {"particles.position", "particles.velocity", "sph.container", "sph.diagnostics"},
                                     [sim](SystemContext& c) { sim->stageIntegrate(c.jobs, float(c.dt)); }});
}

}  // namespace mn::sph
