// Mass and particle count per phase are conserved except for counted creation (drops,
// entrainment) and removal (escape, hand-over); nothing becomes NaN and nothing leaves the
// container; a shortened run of the thesis's scene 1; the engine module.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "TwoPhaseTestUtil.h"
#include "minnaert/engine/Access.h"
#include "minnaert/engine/Engine.h"
#include "minnaert/sph/SphModule.h"
#include "minnaert/sph/twophase/TwoPhaseModule.h"

using namespace mn;
using namespace mn::sph;

namespace {

void checkInvariants(const test::TwoPhaseScene& scene, std::size_t liquid0, std::size_t air0) {
    const auto& d = scene.diag();
    const auto& sd = scene.sim->diagnostics();
    // Counts: liquid changes only by drops, air by entrainment, escape and hand-over.
    REQUIRE(d.liquidCount == liquid0 + sd.spawned);
    REQUIRE(d.airCount + d.airEscaped + d.airHandedOver == air0 + d.airCreated);
    const float mL = scene.sim->phases()[kLiquid].particleMass;
    REQUIRE(d.liquidMass == doctest::Approx(double(liquid0 + sd.spawned) * mL).epsilon(1e-9));
    REQUIRE(sd.lost == 0);
    const ParticleView P = scene.sim->view();
    auto& box = scene.sim->container();
    for (std::size_t i = 0; i < P.count; ++i) {
        const Vec3f x = P.position[i], v = P.velocity[i];
        REQUIRE((std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)));
        REQUIRE((std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)));
        REQUIRE(std::isfinite(P.density[i]));
        REQUIRE(box.insideLocal(box.transform().applyInverse(x), -1e-3f * scene.sph.spacing));
    }
}

}  // namespace

TEST_CASE("mass and count per phase are conserved up to counted creation, escape and hand-over") {
    for (const char* solver : {"dfsph", "wcsph"}) {
        TbbJobSystem jobs(2);
        test::PoolOptions o;
        o.solver = solver;
        o.depth = 0.09f;
        o.height = 0.3f;
        o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0.0, 0.045, 0.0], "radius": 0.024} ] })";
        std::string json = test::poolJson(o);
        json.insert(json.rfind('}'),
                    R"(, "drops": [ {"center": [0, 0.24, 0], "radius": 0.025, "velocity": [0, -1.5, 0], "time": 0.05} ])");
        test::TwoPhaseScene scene(json, jobs);
        const std::size_t liquid0 = scene.diag().liquidCount, air0 = scene.diag().airCount;
        REQUIRE(air0 > 0);
        CHECK(scene.diag().airSeeded == air0);
        CHECK(scene.diag().airTrapped == air0);
        for (int f = 0; f < 30; ++f) {
            scene.twoPhase->advance(jobs, 1.0 / 60);
            checkInvariants(scene, liquid0, air0);
        }
        const auto& d = scene.diag();
        MESSAGE(solver << ", after " << scene.sim->time() << " s: liquid " << d.liquidCount << " (drop "
                       << scene.sim->diagnostics().spawned << "), air " << d.airCount << " (seeded " << air0
                       << ", created " << d.airCreated << ", escaped " << d.airEscaped << ", handed over "
                       << d.airHandedOver << "), max air displacement " << d.maxAirDisplacement << " h");
        CHECK(scene.sim->diagnostics().spawned > 0);
        CHECK(d.maxAirDisplacement < 1.0f);
    }
}

TEST_CASE("thesis scene 1 (drop into pool), coarse and short: stable, nothing lost, air moves less than h per step") {
    TbbJobSystem jobs(2);
    ConfigReader r = ConfigReader::fromFile(std::string(MN_SOURCE_DIR) + "/scenes/drop_into_pool.json");
    (void)r.string("name", "");
    (void)r.string("description", "");
    (void)r.number("duration", 0);
    for (const char* key : {"frameRate", "output", "acoustics", "audio", "surface", "render", "bubbles"})
        if (r.has(key)) (void)r.object(key).node();
    SceneConfig sph = readSphConfig(r);
    twophase::AirConfig air = twophase::readAirConfig(r);
    sph.spacing *= 2.0f;  // about 800 liquid particles instead of 6750
    sph.drops[0].time = 0.05;
    twophase::configurePhases(air, sph);
    Simulation sim(sph);
    twophase::TwoPhase tp(sim, air);
    tp.initialize(jobs);
    float maxDisp = 0;
    for (int f = 0; f < 14; ++f) {
        tp.advance(jobs, 1.0 / 30);
        REQUIRE(sim.diagnostics().lost == 0);
        maxDisp = std::max(maxDisp, tp.diagnostics().maxAirDisplacement);
    }
    const auto& d = tp.diagnostics();
    MESSAGE("drop_into_pool x2 spacing, " << sim.time() << " s: liquid " << d.liquidCount << " air " << d.airCount
                                          << " created " << d.airCreated << " escaped " << d.airEscaped
                                          << " handed over " << d.airHandedOver << " max disp/h " << maxDisp);
    CHECK(maxDisp < 1.0f);
}

namespace {
// The test pool with a 2 cm ball of air, its phases configured for the solver.
std::pair<SceneConfig, twophase::AirConfig> pooledBall(const char* solver) {
    test::PoolOptions o;
    o.solver = solver;
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.045, 0], "radius": 0.02} ] })";
    ConfigReader r = ConfigReader::fromString(test::poolJson(o), "<test>");
    SceneConfig sph = readSphConfig(r);
    twophase::AirConfig air = twophase::readAirConfig(r);
    r.finish();
    twophase::configurePhases(air, sph);
    return {sph, air};
}
}  // namespace

TEST_CASE("engine: the two-phase forces' Force::declare reaches sph.forces, under the engine as without") {
    // Projection (dfsph): the colour field only; drag (wcsph): also the step-start record
    // and the air's density that AirStepStart writes. Stepped with access checked.
    for (const char* solver : {"dfsph", "wcsph"}) {
        CAPTURE(solver);
        SerialJobSystem jobs;
        auto [sph, air] = pooledBall(solver);
        const bool drag = std::string(solver) == "wcsph";
        Engine engine(jobs);
        auto& sphModule = engine.emplaceModule<SphModule>(sph);
        auto& tpModule = engine.emplaceModule<twophase::TwoPhaseModule>(air);
        engine.build();
        const SystemDesc& forces = engine.stepGraph().system(std::size_t(engine.stepGraph().indexOf("sph.forces")));
        const auto writes = [&](const char* c) {
            return std::find(forces.writes.begin(), forces.writes.end(), c) != forces.writes.end();
        };
        CHECK(writes("particles.acceleration"));
        for (const char* c : {"particles.twophase.colour", "particles.twophase.colourNormal",
                              "particles.twophase.colourLaplacian"})
            CHECK_MESSAGE(writes(c), c);
        CHECK(writes("particles.twophase.startPosition") == drag);
        CHECK(writes("particles.twophase.startVelocity") == drag);
        CHECK(writes("particles.density") == drag);
        // The Simulation's own sph.forces declares the same.
        for (const SystemDesc& d : sphModule.simulation().declaredStepSystems())
            if (d.name == "sph.forces") CHECK(d.writes == forces.writes);
        tpModule.initialize(jobs);
        REQUIRE(access::checking());
        for (int k = 0; k < 5; ++k) CHECK_NOTHROW(engine.step(sphModule.nextTimeStep(jobs, 0.01f)));
    }
}

TEST_CASE("engine: TwoPhaseModule runs after sph.integrate and keeps the air's books every step") {
    SerialJobSystem jobs;
    auto [sph, air] = pooledBall("dfsph");
    Engine engine(jobs);
    auto& sphModule = engine.emplaceModule<SphModule>(sph);
    auto& tpModule = engine.emplaceModule<twophase::TwoPhaseModule>(air);
    engine.build();
    CHECK(engine.stepGraph().hasEdge("sph.integrate", "twophase.afterStep"));
    tpModule.initialize(jobs);
    const std::size_t air0 = tpModule.twoPhase().diagnostics().airCount;
    REQUIRE(air0 > 0);
    for (int k = 0; k < 20; ++k) engine.step(sphModule.nextTimeStep(jobs, 0.01f));
    const auto& d = tpModule.twoPhase().diagnostics();
    CHECK(d.step == 20);
    CHECK(d.airCount + d.airEscaped + d.airHandedOver == air0 + d.airCreated);
    CHECK(engine.world().hasResource("twophase"));
}
