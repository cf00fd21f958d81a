#include "minnaert/bubbles/BubblesModule.h"

#include <memory>

namespace mn::bubbles {

namespace {
constexpr const char* kTable = "particles";

struct Columns {
    Column<Vec3f> position, velocity;
    Column<std::uint8_t> phase;
    Column<float> pressure;
};
Columns columnsOf(Table& t) {
    // Registers or finds them (the sph module registers the same names and types).
    return {t.addColumn<Vec3f>("position"), t.addColumn<Vec3f>("velocity"), t.addColumn<std::uint8_t>("phase"),
            t.addColumn<float>("pressure")};
}
}  // namespace

void BubblesModule::registerWith(Registry& registry) {
    World& world = registry.world();
    pipeline_ = &world.addResource<BubblePipeline>("bubbles.pipeline", std::make_unique<BubblePipeline>(config_));
    Table& table = world.addTable(kTable);
    columnsOf(table);
    for (const char* r : {"particles", "particles.position", "particles.velocity", "particles.pressure", "bubbles.set",
                          "bubbles.events", "bubbles.subgrid", "bubbles.ring"})
        registry.declareResource(r);
    if (!config_.enabled) return;
    BubblePipeline* p = pipeline_;
    Table* t = &table;
    const bool pressure = config_.cluster.criterion == TrappedCriterion::Pressure;
    std::vector<std::string> clusterReads = {"particles", "particles.position", "particles.velocity"};
    if (pressure) clusterReads.push_back("particles.pressure");
    // depends on: the step's integrate (particles.position/velocity) and emit (particles).
    registry.addSystem(Phase::Frame, {"bubbles.cluster", clusterReads, {"bubbles.set"}, [p, t](SystemContext& c) {
                                          const Columns col = columnsOf(*t);
                                          std::vector<Entity>& ids = p->idScratch();
                                          ids.resize(t->size());
                                          for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = t->entityAt(i);
                                          p->cluster(c.jobs,
                                                     {col.position.span(), col.phase.span(), col.velocity.span(),
                                                      col.pressure.span()},
                                                     ids);
                                      }});
    // depends on: bubbles.cluster (bubbles.set).
    registry.addSystem(Phase::Frame, {"bubbles.track", {}, {"bubbles.set", "bubbles.events"},
                                      [p](SystemContext& c) { p->track(c.time, p->idScratch()); }});
    // depends on: bubbles.track (bubbles.set, bubbles.events).
    registry.addSystem(Phase::Frame,
                       {"bubbles.subgrid", {"bubbles.set", "particles.position", "particles.velocity"},
                        {"bubbles.subgrid", "bubbles.events"}, [p, t](SystemContext& c) {
                            const Columns col = columnsOf(*t);
                            p->subgrid(c.jobs, c.time, c.dt, col.position.span(), p->idScratch());
                        }});
    // depends on: bubbles.subgrid (bubbles.events).
    registry.addSystem(Phase::Frame, {"bubbles.emit", {"bubbles.subgrid"}, {"bubbles.events", "bubbles.ring"},
                                      [p](SystemContext&) { p->emit(); }});
}

}  // namespace mn::bubbles
