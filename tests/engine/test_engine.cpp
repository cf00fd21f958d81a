#include <doctest/doctest.h>

#include "minnaert/engine/Engine.h"

using namespace mn;

namespace {
// A toy module: integrates x' = v on its own table; enough to check that the
// engine wires storage, graph and context, and that two engines do not share.
struct Ballistic : Module {
    Column<float> x, v;
    const char* name() const override { return "ballistic"; }
    void registerWith(Registry& r) override {
        Table& t = r.world().addTable("bodies");
        x = t.addColumn<float>("x");
        v = t.addColumn<float>("v");
        r.declareResource("bodies");
        r.declareResource("bodies.x");
        r.declareResource("bodies.v");
        r.addSystem(Phase::Step, {"ballistic.integrate", {"bodies", "bodies.v"}, {"bodies.x"}, [this](SystemContext& c) {
                                      c.jobs.parallelFor("ballistic.integrate", x.size(), 256,
                                                         [&](IndexRange rg, unsigned) {
                                                             for (auto i = rg.begin; i < rg.end; ++i)
                                                                 x[i] += float(c.dt) * v[i];
                                                         });
                                  }});
    }
};
}  // namespace

TEST_CASE("engine: two engines live side by side and step their own worlds") {
    TbbJobSystem jobs(2);
    Engine a(jobs), b(jobs);
    Ballistic& ma = a.emplaceModule<Ballistic>();
    Ballistic& mb = b.emplaceModule<Ballistic>();
    a.build();
    b.build();
    a.world().table("bodies").add(1000);
    b.world().table("bodies").add(10);
    for (std::size_t i = 0; i < 1000; ++i) ma.v[i] = 1.0f;
    for (std::size_t i = 0; i < 10; ++i) mb.v[i] = -2.0f;
    for (int s = 0; s < 100; ++s) a.step(0.01);
    b.step(0.5);
    CHECK(ma.x[999] == doctest::Approx(1.0f).epsilon(1e-5));
    CHECK(mb.x[9] == doctest::Approx(-1.0f));
    CHECK(a.stepCount() == 100);
    CHECK(b.stepCount() == 1);
}

TEST_CASE("engine: stepping before build() is an error, adding a module after it too") {
    SerialJobSystem jobs;
    Engine e(jobs);
    e.emplaceModule<Ballistic>();
    CHECK_THROWS(e.step(0.01));
    e.build();
    CHECK_THROWS_AS(e.emplaceModule<Ballistic>(), JobGraphError);
}
