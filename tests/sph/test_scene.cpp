#include <doctest/doctest.h>

#include "SphTestUtil.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/Simulation.h"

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
