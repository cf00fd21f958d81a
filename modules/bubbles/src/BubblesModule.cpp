#include "minnaert/bubbles/BubblesModule.h"

#include <memory>

namespace mn::bubbles {

namespace {
constexpr const char* kTable = "particles";

struct Columns {
    Column<Vec3f> position, velocity;
    Column<std::uint8_t> phase;
    Column<float> pressure;
    Column<float> volume;  // "air.volume": the air an air particle carries (two-phase; 0 where none)
};
Columns columnsOf(Table& t) {
    // Registers or finds them (the sph module registers the same names and types).
    return {t.addColumn<Vec3f>("position"), t.addColumn<Vec3f>("velocity"), t.addColumn<std::uint8_t>("phase"),
            t.addColumn<float>("pressure"), t.addColumn<float>("air.volume")};
}
// The hand-over table of the two-phase code ("air.handovers": position, volume, time,
// born), drained each frame.
void drainHandovers(World& world, BubblePipeline& p) {
    if (!world.hasTable("air.handovers")) return;
    Table& t = world.table("air.handovers");
    if (t.size() == 0) return;
    const Column<Vec3f> x = t.addColumn<Vec3f>("position");
    const Column<float> v = t.addColumn<float>("volume");
    const Column<double> time = t.addColumn<double>("time");
    const Column<std::uint8_t> born = t.addColumn<std::uint8_t>("born");
    std::vector<BubblePipeline::Handover> h(t.size());
    for (std::size_t k = 0; k < h.size(); ++k) h[k] = {x[k], v[k], time[k], born[k] != 0};
    p.adopt(h);
    t.clear();
}
}  // namespace

void BubblesModule::registerWith(Registry& registry) {
    World& world = registry.world();
    pipeline_ = &world.addResource<BubblePipeline>("bubbles.pipeline", std::make_unique<BubblePipeline>(config_));
    Table& table = world.addTable(kTable);
    columnsOf(table);
    for (const char* r : {"particles", "particles.position", "particles.velocity", "particles.pressure",
                          "particles.phase", "particles.air.volume", "bubbles.set", "bubbles.events", "bubbles.subgrid", "air.handovers"})
        registry.declareResource(r);
    if (!config_.enabled) return;
    BubblePipeline* p = pipeline_;
    Table* t = &table;
    // The clusterer gets every column's span (pressure is used by the pressure criterion).
    const std::vector<std::string> clusterReads = {"particles", "particles.position", "particles.velocity",
                                                   "particles.phase", "particles.pressure", "particles.air.volume"};
    // depends on: the step's integrate (particles.position/velocity) and emit (particles).
    registry.addSystem(Phase::Frame, {"bubbles.cluster", clusterReads, {"bubbles.set"}, [p, t](SystemContext& c) {
                                          const Columns col = columnsOf(*t);
                                          std::vector<Entity>& ids = p->idScratch();
                                          ids.resize(t->size());
                                          for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = t->entityAt(i);
                                          ClusterInput in{col.position.span(), col.phase.span(), col.velocity.span(),
                                                          col.pressure.span()};
                                          in.volumes = col.volume.span();
                                          p->cluster(c.jobs, in, ids);
                                      }});
    // depends on: bubbles.cluster (bubbles.set).
    registry.addSystem(Phase::Frame, {"bubbles.track", {}, {"bubbles.set", "bubbles.events"},
                                      [p](SystemContext& c) { p->track(c.time, p->idScratch(), c.dt); }});
    // depends on: bubbles.track (bubbles.set, bubbles.events).
    registry.addSystem(Phase::Frame,
                       {"bubbles.subgrid", {"bubbles.set", "particles", "particles.position", "particles.velocity"},
                        {"bubbles.subgrid", "bubbles.events", "air.handovers"}, [p, t](SystemContext& c) {
                            const Columns col = columnsOf(*t);
                            drainHandovers(c.world, *p);
                            p->subgrid(c.jobs, c.time, c.dt, col.position.span(), p->idScratch());
                        }});
    // depends on: bubbles.subgrid (bubbles.events).
    registry.addSystem(Phase::Frame, {"bubbles.emit", {"bubbles.subgrid"}, {"bubbles.events"},
                                      [p](SystemContext&) { p->emit(); }});
}

}  // namespace mn::bubbles
