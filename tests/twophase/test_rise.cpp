// Air under water: a resolved bubble rises at the terminal speed of a spherical-cap bubble
// (DFSPH, air in the projection); the weakly compressible solver's drag coupling lifts a
// ball of air to the surface too; a bubble at rest is at a higher pressure than the liquid
// around it (Laplace).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "TwoPhaseTestUtil.h"

using namespace mn;
using namespace mn::sph;

TEST_CASE("a resolved bubble rises at 55-110 % of the spherical-cap terminal speed (Davies & Taylor 1950)") {
    // Equivalent diameter ~6 cm: Eotvos number rho g d^2 / sigma ~ 500 (> 40), the
    // spherical-cap regime, where U = 0.711 sqrt(g d_e) (Davies & Taylor 1950; Clift, Grace &
    // Weber 1978, eq. 8-10) does not depend on viscosity or surface tension: it is the one
    // correlation a bubble a few particles across can be held to.
    TbbJobSystem jobs(2);
    test::PoolOptions o;
    o.spacing = 0.0126f;
    o.width = 0.252f;
    o.depth = 0.4f;
    o.height = 0.5f;
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.08, 0], "radius": 0.03} ] })";
    o.timeStep = R"({ "max": 0.005 })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    const std::size_t n0 = scene.diag().airCount;
    REQUIRE(n0 >= 40);
    double volume = 0;
    for (std::size_t i = 0; i < scene.sim->view().count; ++i)
        if (scene.sim->view().phase[i] == kAir) volume += scene.twoPhase->columns().volume[i];
    const double de = 2.0 * std::cbrt(3.0 * volume / (4.0 * std::numbers::pi));
    const double reference = 0.711 * std::sqrt(9.81 * de);
    // The centroid's speed between 0.20 and 0.30 m (after the start, before the surface).
    double t0 = -1, t1 = -1;
    for (int f = 0; f < 120 && t1 < 0; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 60);
        REQUIRE(scene.sim->diagnostics().lost == 0);
        REQUIRE(scene.diag().airCount > n0 / 2);  // the bubble holds together
        const float y = scene.airCentroid().y;
        if (t0 < 0 && y >= 0.20f) t0 = scene.sim->time();
        if (t1 < 0 && y >= 0.30f) t1 = scene.sim->time();
    }
    REQUIRE(t0 > 0);
    REQUIRE(t1 > t0);
    const double speed = 0.10 / (t1 - t0);
    MESSAGE("bubble of " << n0 << " air particles, d_e " << de * 100 << " cm: rises at " << speed
                         << " m/s; Davies & Taylor 0.711 sqrt(g d_e) = " << reference << " m/s");
    // Measured 0.375 m/s (0.69) against 0.545 m/s; what holds it back: docs/TWOPHASE.md.
    CHECK(speed > 0.55 * reference);
    CHECK(speed < 1.1 * reference);
}

TEST_CASE("weakly compressible solver, drag coupling: a ball of air at depth is stable and kept in the books") {
    // For comparison only: with the weakly compressible solver the ball breaks into groups
    // below the resolved size within about 0.1 s, and those go to the bubbles module.
    TbbJobSystem jobs(2);
    test::PoolOptions o;
    o.solver = "wcsph";
    o.width = 0.18f;
    o.depth = 0.18f;
    o.height = 0.3f;
    o.air = R"({ "blocks": [ {"shape": "sphere", "center": [0, 0.06, 0], "radius": 0.031} ] })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    const std::size_t n0 = scene.diag().airCount;
    REQUIRE(n0 >= 20);
    REQUIRE(scene.air.coupling.model == twophase::CouplingModel::Drag);
    for (int f = 0; f < 20; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 60);
        REQUIRE(scene.sim->diagnostics().lost == 0);
        REQUIRE(scene.diag().maxAirDisplacement < 1.0f);
    }
    const auto& d = scene.diag();
    MESSAGE("air ball (wcsph, drag): " << n0 << " particles; after " << scene.sim->time() << " s: " << d.airCount
                                       << " left, " << d.airHandedOver << " handed over, " << d.airEscaped << " escaped");
    CHECK(d.airCount + d.airEscaped + d.airHandedOver == n0 + d.airCreated);
    CHECK(scene.handovers() == d.airHandedOver + d.entrainedSubgrid);
}

TEST_CASE("the pressure inside a resting bubble exceeds the liquid's around it") {
    TbbJobSystem jobs(2);
    test::PoolOptions o;
    o.gravity = "[0, 0, 0]";  // at rest: only surface tension loads the bubble
    o.spacing = 0.0075f;
    o.width = 0.15f;
    o.depth = 0.15f;
    o.height = 0.2f;
    o.air = R"({ "surfaceTension": 5.0,
                 "blocks": [ {"shape": "sphere", "center": [0, 0.075, 0], "radius": 0.035} ] })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    REQUIRE(scene.diag().airCount >= 100);
    for (int f = 0; f < 6; ++f) scene.twoPhase->advance(jobs, 1.0 / 30);
    double pa = 0, pl = 0;
    int na = 0, nl = 0;
    float R = 0;
    for (int f = 0; f < 10; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 30);
        const Vec3f c = scene.airCentroid();
        R = scene.airRms() / std::sqrt(0.6f);  // radius of a uniform ball with this rms
        const ParticleView P = scene.sim->view();
        for (std::size_t i = 0; i < P.count; ++i) {
            const float d = length(P.position[i] - c);
            if (P.phase[i] == kAir) {
                pa += P.pressure[i];
                ++na;
            } else if (d > R + 0.5f * o.spacing && d < R + 2.5f * o.spacing) {
                pl += P.pressure[i];
                ++nl;
            }
        }
    }
    REQUIRE(na > 0);
    REQUIRE(nl > 0);
    pa /= na;
    pl /= nl;
    MESSAGE("resting bubble: radius " << R << " m, air p " << pa << " Pa, liquid shell p " << pl
                                      << " Pa, Laplace 2 sigma / R = " << 2.0 * 5.0 / R << " Pa");
    CHECK(pa > pl);
}
