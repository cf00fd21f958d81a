// Where air comes from and where it goes (AirLifecycle.h): nothing in a pool at rest; a
// void the liquid closes around becomes air particles carrying its measured volume; a
// bubble the particles cannot resolve goes to the bubbles module (air.handovers); a bubble
// that breaks the surface escapes; the same air on 1 and 2 threads and on every SIMD target.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "TwoPhaseTestUtil.h"
#include "minnaert/sph/SimdTargets.h"

using namespace mn;
using namespace mn::sph;

namespace {

test::PoolOptions smallPool(float spacing = 0.01f) {
    test::PoolOptions o;
    o.spacing = spacing;
    o.width = 0.16f;
    o.depth = 0.16f;
    o.height = 0.24f;
    return o;
}

std::size_t carve(Simulation& sim, Vec3f c, float r) {
    std::size_t removed = 0;
    Table& t = sim.table();
    for (std::size_t i = t.size(); i-- > 0;)
        if (lengthSquared(sim.view().position[i] - c) < r * r) {
            t.removeRow(i);
            ++removed;
        }
    return removed;
}

}  // namespace

TEST_CASE("lifecycle: a pool at rest makes no air, no void and hands nothing over in 1 s") {
    TbbJobSystem jobs(2);
    test::PoolOptions o = smallPool(0.0126f);
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    std::size_t voids = 0;
    for (int f = 0; f < 30; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 30);
        voids = std::max(voids, scene.diag().voids);
    }
    CHECK(scene.diag().airCreated == 0);
    CHECK(scene.diag().airCount == 0);
    CHECK(voids == 0);
    CHECK(scene.handovers() == 0);
}

TEST_CASE("lifecycle: an enclosed void becomes air particles that carry its measured volume") {
    TbbJobSystem jobs(2);
    test::TwoPhaseScene scene(test::poolJson(smallPool()), jobs);
    const float V0 = scene.sim->phases()[kLiquid].particleMass / scene.sim->phases()[kLiquid].restDensity;
    const std::size_t removed = carve(*scene.sim, {0, 0.07f, 0}, 0.03f);
    const float dt = scene.sim->nextTimeStep(jobs, 0.002f);
    scene.sim->step(jobs, dt);
    const auto& d = scene.diag();
    REQUIRE(d.airCreated > 0);
    const ParticleView P = scene.sim->view();
    const auto& cols = scene.twoPhase->columns();
    double carried = 0;
    std::size_t trapped = 0;
    for (std::size_t i = 0; i < P.count; ++i)
        if (P.phase[i] == kAir) {
            carried += cols.volume[i];
            trapped += cols.trapped[i];
        }
    MESSAGE("carved " << removed << " particles (" << removed * V0 << " m^3): " << d.airCreated
                      << " air particles carrying " << carried << " m^3");
    CHECK(carried == doctest::Approx(double(removed) * V0).epsilon(0.15));
    CHECK(trapped == d.airCreated);
    // A multiple of nothing: the carried volume is the void's, not N V0.
    CHECK(std::abs(carried / V0 - double(d.airCreated)) > 1e-3);
}

TEST_CASE("lifecycle: a bubble below the resolved size is handed to the bubbles module with its volume") {
    TbbJobSystem jobs(2);
    test::PoolOptions o = smallPool();
    // One lattice point (at (i + 1/2) s) in the sphere: a bubble of one particle volume.
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0.005, 0.065, 0.005], "radius": 0.006} ], "handover": {"after": 2} })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    const std::size_t air0 = scene.diag().airCount;
    REQUIRE(air0 >= 1);
    REQUIRE(air0 < 5);  // below 4.2 V0
    for (int k = 0; k < 4 && scene.diag().airCount > 0; ++k) scene.twoPhase->stepAdaptive(jobs, 0.002f);
    CHECK(scene.diag().airCount == 0);
    CHECK(scene.diag().airHandedOver == air0);
    REQUIRE(scene.handovers() == air0);
    Table& t = scene.sim->world().table(twophase::kHandoverTable);
    const twophase::HandoverColumns h = twophase::registerHandoverColumns(t);
    const float V0 = scene.sim->phases()[kLiquid].particleMass / scene.sim->phases()[kLiquid].restDensity;
    for (std::size_t k = 0; k < t.size(); ++k) {
        CHECK(h.volume[k] == doctest::Approx(V0));
        CHECK(h.born[k] == 0);  // the continuation of a bubble, not a new one
        CHECK(h.position[k].y < 0.1f);
    }
}

TEST_CASE("lifecycle: a bubble that breaks the free surface escapes") {
    TbbJobSystem jobs(2);
    test::PoolOptions o = smallPool(0.0126f);
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.13, 0], "radius": 0.025} ] })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    const std::size_t air0 = scene.diag().airCount;
    REQUIRE(air0 >= 5);
    for (int f = 0; f < 30 && scene.diag().airCount > 0; ++f) scene.twoPhase->advance(jobs, 1.0 / 30);
    MESSAGE("seeded " << air0 << ", escaped " << scene.diag().airEscaped << ", handed over "
                      << scene.diag().airHandedOver << ", left " << scene.diag().airCount << " at t = "
                      << scene.sim->time());
    CHECK(scene.diag().airCount == 0);
    CHECK(scene.diag().airEscaped >= air0 / 2);
}

TEST_CASE("lifecycle: the same air on 1 and 2 threads, bit for bit") {
    auto run = [](unsigned threads) {
        auto jobs = makeJobSystem(threads);
        test::PoolOptions o = smallPool(0.0126f);
        o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.07, 0], "radius": 0.03} ] })";
        test::TwoPhaseScene scene(test::poolJson(o), *jobs);
        for (int f = 0; f < 6; ++f) scene.twoPhase->advance(*jobs, 1.0 / 30);
        const ParticleView P = scene.sim->view();
        std::vector<Vec3f> air;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kAir) air.push_back(P.position[i]);
        return std::make_pair(air, scene.sim->view().count);
    };
    const auto a = run(1), b = run(2);
    REQUIRE(a.first.size() > 0);
    REQUIRE(a.first.size() == b.first.size());
    CHECK(a.second == b.second);
    CHECK(std::memcmp(a.first.data(), b.first.data(), a.first.size() * sizeof(Vec3f)) == 0);
}

TEST_CASE("lifecycle: water and air step to the same bits on every SIMD target") {
    // Two phases take the pair loops' per-phase paths (inverse masses, XSPH's same-phase
    // mask, averaged viscosities) and the list build's phase mask: each Highway target this
    // CPU runs must give the same state.
    const std::vector<std::string> targets = simdTargets();
    REQUIRE(!targets.empty());
    std::vector<Vec3f> x0, v0;
    std::size_t air0 = 0;
    for (const std::string& t : targets) {
        CAPTURE(t);
        setSimdTarget(t);  // before the scene makes its solver and forces
        TbbJobSystem jobs(2);
        test::PoolOptions o = smallPool(0.0126f);
        o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.07, 0], "radius": 0.03} ] })";
        test::TwoPhaseScene scene(test::poolJson(o), jobs);
        for (int f = 0; f < 3; ++f) scene.twoPhase->advance(jobs, 1.0 / 30);
        const ParticleView P = scene.sim->view();
        std::size_t air = 0;
        for (std::size_t i = 0; i < P.count; ++i) air += P.phase[i] == kAir;
        if (t == targets.front()) {
            REQUIRE(air > 10);
            x0.assign(P.position, P.position + P.count);
            v0.assign(P.velocity, P.velocity + P.count);
            air0 = air;
            continue;
        }
        REQUIRE(P.count == x0.size());
        CHECK(air == air0);
        CHECK(std::memcmp(P.position, x0.data(), x0.size() * sizeof(Vec3f)) == 0);
        CHECK(std::memcmp(P.velocity, v0.data(), v0.size() * sizeof(Vec3f)) == 0);
    }
    setSimdTarget("");
}
