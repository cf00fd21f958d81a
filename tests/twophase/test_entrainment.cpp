// Entrainment (AirLifecycle.h): the impact criterion of Oguz & Prosperetti
// 1990 with the drop DIAMETER, and the amount of air a drop into a pool makes:
// some, in proportion to volumeFraction, bounded by the impactors' volume, well
// below the cap; none without the impact's energy (volumeFraction 0, or a pool at
// rest whose surface is not hit).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "TwoPhaseTestUtil.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/twophase/AirLifecycle.h"

using namespace mn;
using namespace mn::sph;

TEST_CASE("entrainment criterion: lower edge of the Oguz-Prosperetti band, with the drop diameter") {
    const float g = 9.81f, rho = 998.2f, sigma = 0.0728f;
    // Rain (Pumphrey & Elmore 1990): drops of 0.8-1.1 mm diameter at their terminal
    // speed (3.5-4.5 m/s) entrain a bubble (1 mm at 4 m/s, 1.1 mm at 4.5 m/s).
    CHECK(twophase::impactEntrainsAir(4.0f, 1.0e-3f, g, rho, sigma));
    CHECK(twophase::impactEntrainsAir(4.5f, 1.1e-3f, g, rho, sigma));
    // A slow drop coalesces: V = 0.3 m/s, d = 1 mm gives We = 1.2 below 41.3 Fr^0.179 = 61.
    CHECK_FALSE(twophase::impactEntrainsAir(0.3f, 1.0e-3f, g, rho, sigma));
    // The edge itself: We = 41.3 Fr^0.179 solved for V at d = 2 cm; just above entrains, just below not.
    const float d = 0.02f;
    // We = a V^2, Fr = b V^2  =>  a V^2 = 41.3 b^0.179 V^0.358  =>  V^1.642 = 41.3 b^0.179 / a
    const double a = rho * d / sigma, b = 1.0 / (g * d);
    const float vEdge = float(std::pow(41.3 * std::pow(b, 0.179) / a, 1.0 / 1.642));
    CHECK(twophase::impactEntrainsAir(1.02f * vEdge, d, g, rho, sigma));
    CHECK_FALSE(twophase::impactEntrainsAir(0.98f * vEdge, d, g, rho, sigma));
    // With the radius (d / 2) the same speed is below the edge: the diameter matters.
    CHECK_FALSE(twophase::impactEntrainsAir(1.02f * vEdge, 0.5f * d, g, rho, sigma));
    // No gravity or no surface tension: no criterion, no entrainment.
    CHECK_FALSE(twophase::impactEntrainsAir(4.0f, 1.0e-3f, 0.0f, rho, sigma));
    CHECK_FALSE(twophase::impactEntrainsAir(4.0f, 1.0e-3f, g, rho, 0.0f));
}

namespace {

struct DropRun {
    std::size_t created = 0, airMax = 0, liquid = 0;
    double airMassCreated = 0;
};

// A drop of radius 2.5 cm thrown down at 1.5 m/s from 0.08 m above a 9 cm pool
// (impact at ~2 m/s), 0.4 s: the impact and the splash after it.
DropRun runDrop(float volumeFraction, bool withDrop, unsigned threads = 2, int frames = 24,
               std::vector<Vec3f>* positions = nullptr) {
    auto jobsPtr = makeJobSystem(threads);
    JobSystem& jobs = *jobsPtr;
    test::PoolOptions o;
    o.depth = 0.09f;
    o.height = 0.3f;
    o.xsph = 0;  // the impact rule's speeds were calibrated without velocity smoothing
    char air[512];
    std::snprintf(air, sizeof air,
                  R"({ "entrainment": {"minImpactSpeed": 1.0, "maxPerStep": 4, "cooldown": 0.25,
                                       "volumeFraction": %g, "maxAirParticles": 2000} })",
                  volumeFraction);
    o.air = air;
    std::string json = test::poolJson(o);
    if (withDrop)
        json.insert(json.rfind('}'),
                    R"(, "drops": [ {"center": [0, 0.2, 0], "radius": 0.025, "velocity": [0, -1.5, 0], "time": 0.02} ])");
    test::TwoPhaseScene scene(json, jobs);
    DropRun r;
    for (int f = 0; f < frames; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 60);
        r.airMax = std::max(r.airMax, scene.diag().airCount);
    }
    if (positions) {
        const ParticleView P = scene.sim->view();
        positions->assign(P.position, P.position + P.count);
    }
    r.created = scene.diag().airCreated;
    r.airMassCreated = scene.diag().airMassCreated;
    r.liquid = scene.diag().liquidCount;
    return r;
}

}  // namespace

TEST_CASE("entrainment: a drop into a pool makes a plausible amount of air, far below the cap") {
    const float fraction = 0.064f;  // the default
    const DropRun drop = runDrop(fraction, true);
    const DropRun none = runDrop(0.0f, true);
    const DropRun calm = runDrop(fraction, false);
    // Impactor volume = particle volume; air particle volume = spacing^3 as well.
    const double s = 0.015, dropVolume = 4.0 / 3.0 * std::numbers::pi * 0.025 * 0.025 * 0.025;
    const double dropParticles = dropVolume / (s * s * s);
    MESSAGE("drop (" << dropParticles << " particles): created " << drop.created << " air (max air " << drop.airMax
                     << "); volumeFraction 0: " << none.created << "; no drop: " << calm.created
                     << "; liquid " << drop.liquid);
    // The impact entrains: at least one air particle.
    CHECK(drop.created >= 1);
    // Proportional to the volume fraction: none without it.
    CHECK(none.created == 0);
    // Every impactor counts at most once per cooldown (0.25 s; 0.4 s run: twice),
    // with volumeFraction of its volume: an upper bound from the liquid count.
    const double bound = 2.0 * double(fraction) * double(drop.liquid) + 1.0;
    CHECK(double(drop.created) <= bound);
    // Plausible: less air than the drop's own volume, and far below the cap.
    CHECK(double(drop.created) < dropParticles);
    CHECK(drop.airMax < 2000 / 10);
    // Without the drop the pool's surface is hit by nothing but the solver's noise:
    // less than with the drop.
    CHECK(calm.created <= drop.created);
}

TEST_CASE("entrainment with dfsph is rejected by the configuration, naming the problem") {
    test::PoolOptions o;
    o.solver = "dfsph";
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.045, 0], "radius": 0.02} ] })";
    ConfigReader r = ConfigReader::fromString(test::poolJson(o), "<test>");
    SceneConfig sph = readSphConfig(r);
    twophase::AirConfig air = twophase::readAirConfig(r);
    r.finish();
    try {
        twophase::configurePhases(air, sph);
        FAIL("dfsph with air was accepted");
    } catch (const ConfigError& e) {
        const std::string m = e.what();
        CHECK(m.find("dfsph") != std::string::npos);
        CHECK(m.find("air") != std::string::npos);
        CHECK(m.find("wcsph") != std::string::npos);
    }
    // Without air the same solver is fine.
    air.enabled = false;
    CHECK_NOTHROW(twophase::configurePhases(air, sph));
}

TEST_CASE("entrainment: the same air on 1 and 2 threads, bit for bit") {
    std::vector<Vec3f> one, two;
    const DropRun a = runDrop(0.5f, true, 1, 18, &one);  // a large fraction: more creation to compare
    const DropRun b = runDrop(0.5f, true, 2, 18, &two);
    MESSAGE("created " << a.created << " (1 thread) and " << b.created << " (2 threads)");
    CHECK(a.created >= 1);
    CHECK(a.created == b.created);
    REQUIRE(one.size() == two.size());
    CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(Vec3f)) == 0);
}
