#include <doctest/doctest.h>

#include "SphTestUtil.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/Simulation.h"

#include <algorithm>
#include <memory>
#include <vector>

using namespace mn;
using namespace mn::sph;

TEST_CASE("shipped scenes parse and build particles inside the container") {
    for (const char* file : {"scenes/dam_break.json", "scenes/resting_tank.json"}) {
        ConfigReader r = ConfigReader::fromFile(std::string(MN_SOURCE_DIR) + "/" + file);
        SceneConfig c = readSphConfig(r);
        (void)r.string("name", ""), (void)r.string("description", ""), (void)r.number("duration", 0);
        if (r.has("acoustics")) (void)r.object("acoustics");  // another module's section
        r.finish();
        c.spacing *= 2;  // coarser for the test
        Simulation sim(c);
        SerialJobSystem jobs;
        sim.initialize(jobs);
        CHECK(sim.particleCount() > 1000);
        const ParticleView P = sim.view();
        for (std::size_t i = 0; i < P.count; ++i)
            CHECK(sim.container().insideLocal(sim.container().transform().applyInverse(P.position[i]), 0));
    }
}

TEST_CASE("scene errors name the field and list valid names") {
    CHECK_THROWS_WITH_AS(test::sceneFromJson(R"({"solver": {"method": "pcisph"}})"),
                         doctest::Contains("wcsph"), ConfigError);
    CHECK_THROWS_WITH_AS(test::sceneFromJson(R"({"container": {"shape": "box", "sise": [1,1,1]}})"),
                         doctest::Contains("sise"), ConfigError);
    CHECK_THROWS_WITH_AS(test::sceneFromJson(R"({"spacing": -1})"), doctest::Contains("spacing"), ConfigError);
    CHECK_THROWS_AS(test::sceneFromJson(R"({"fluid": [{"shape": "box", "min": [0,0,0], "max": [0,1,1]}]})"),
                    ConfigError);
    CHECK_THROWS_WITH_AS(test::sceneFromJson(R"({"solver": {"method": "wcsph", "gradientCorrection": true}})"),
                         doctest::Contains("gradientCorrection"), ConfigError);
    CHECK(test::sceneFromJson(R"({"solver": {"method": "dfsph", "gradientCorrection": true}})").solver.gradientCorrection);
    CHECK(test::sceneFromJson(R"({"solver": {"method": "dfsph", "gradientCorrection": true}})").solver.gradientSmoothing);
    CHECK_FALSE(test::sceneFromJson(R"({"solver": {"method": "dfsph", "gradientCorrection": true, "gradientSmoothing": false}})")
                    .solver.gradientSmoothing);
}

TEST_CASE("drops are spawned at their time with their velocity") {
    SceneConfig c = test::sceneFromJson(R"({
      "spacing": 0.02, "kernel": "cubic",
      "container": {"shape": "cylinder", "radius": 0.2, "height": 0.5},
      "fluid": [{"shape": "cylinder", "center": [0, 0, 0], "radius": 0.2, "height": 0.1}],
      "drops": [{"center": [0, 0.35, 0], "radius": 0.05, "velocity": [0, -1, 0], "time": 0.02}]
    })");
    Simulation sim(c);
    SerialJobSystem jobs;
    sim.initialize(jobs);
    const std::size_t n0 = sim.particleCount();
    while (sim.time() < 0.015) sim.stepAdaptive(jobs, 0.005f);
    CHECK(sim.particleCount() == n0);
    while (sim.time() < 0.03) sim.stepAdaptive(jobs, 0.005f);
    CHECK(sim.particleCount() > n0 + 40);
    CHECK(sim.diagnostics().spawned == sim.particleCount() - n0);
    CHECK(sim.diagnostics().lost == 0);
}

namespace {
// At each step's forces (the lists are the step's), a fresh search of the walls from the
// particles' local positions, compared with the lists the simulation kept.
struct WallListCheck final : Force {
    std::size_t steps = 0, pairs = 0, differing = 0;
    const char* name() const override { return "test.wallLists"; }
    void apply(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        const RigidTransform& T = ctx.container.transform();
        std::vector<Vec3f> local(P.count);
        for (std::size_t i = 0; i < P.count; ++i) local[i] = T.applyInverse(P.position[i]);
        NeighbourLists fresh;
        buildBoundaryNeighbours(ctx.jobs, ctx.container.boundaryGrid(), local, ctx.kernels.supportRadius, fresh);
        for (std::size_t i = 0; i < P.count; ++i) {
            const auto a = ctx.boundaryNeighbours.of(i), b = fresh.of(i);
            differing += !std::equal(a.begin(), a.end(), b.begin(), b.end());
            pairs += b.size();
        }
        ++steps;
    }
};
}  // namespace

TEST_CASE("the walls' lists kept between steps are a fresh search's, entry for entry, in a shaken tank hit by a drop") {
    SceneConfig c = test::sceneFromJson(R"({
      "spacing": 0.02,
      "container": {"shape": "box", "size": [0.4, 0.4, 0.3],
                    "motion": {"translation": [0.03, 0, 0], "frequency": 3, "rotationAmplitude": 0.1}},
      "fluid": [{"shape": "box", "min": [-0.2, 0, -0.15], "max": [0.2, 0.12, 0.15]}],
      "drops": [{"center": [0.05, 0.3, 0], "radius": 0.05, "velocity": [0, -2, 0], "time": 0.01}]
    })");
    Simulation sim(c);
    auto check = std::make_unique<WallListCheck>();
    WallListCheck* w = check.get();
    sim.addForce(std::move(check));
    TbbJobSystem jobs(2);
    while (sim.time() < 0.3) sim.stepAdaptive(jobs, 0.01f);
    MESSAGE(w->steps << " steps, " << w->pairs << " fluid-wall pairs, " << w->differing << " lists differing");
    CHECK(w->steps >= 40);
    CHECK(w->pairs > 1000 * w->steps);  // the walls are listed (the test means something)
    CHECK(w->differing == 0);
    CHECK(sim.diagnostics().spawned > 0);
}
