// Air under water: a resolved bubble rises at the terminal speed of a spherical-cap bubble
// (DFSPH, air in the projection) within 20 %; the weakly compressible solver's drag coupling lifts a
// ball of air to the surface too; a bubble at rest holds Laplace's pressure jump.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "TwoPhaseTestUtil.h"

using namespace mn;
using namespace mn::sph;

TEST_CASE("a resolved bubble rises within 20 % of the spherical-cap terminal speed (Davies & Taylor 1950, Collins 1967)") {
    // Equivalent diameter ~6 cm: Eotvos number rho g d^2 / sigma ~ 480 (> 40), the
    // spherical-cap regime, where U = 0.711 sqrt(g d_e) (Davies & Taylor 1950; Clift, Grace &
    // Weber 1978, eq. 8-10) does not depend on viscosity or surface tension: it is the one
    // correlation a bubble a few particles across can be held to. The tank is 6.3 bubble
    // diameters wide: Collins' (1967) wall factor 1.13 exp(-d_e / D) = 0.96 for d_e / D = 0.16
    // (scenes/validation/rising_bubble.json; bench_sweep's validation case sweeps the spacing).
    TbbJobSystem jobs(2);
    test::PoolOptions o;
    o.spacing = 0.0126f;
    o.width = 0.378f;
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
    const double wall = 1.13 * std::exp(-de / o.width);  // Collins 1967, 0.125 <= d_e / D <= 0.6
    REQUIRE(de / o.width >= 0.125);
    const double reference = 0.711 * std::sqrt(9.81 * de) * wall;
    // The centroid's speed, step by step: the least-squares slope of its height against time
    // from 2 d_e above the start (the wake has formed) to 1.5 d_e below the surface.
    const double y0 = scene.airCentroid().y, lo = y0 + 2 * de, hi = o.depth - 1.5 * de;
    double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
    bool crossed = false;
    for (int f = 1; f <= 120 && !crossed; ++f) {  // frames of 1/60 s, as the app steps
        while (f / 60.0 - scene.sim->time() > 1e-9 && !crossed) {
            const float dt = scene.sim->nextTimeStep(jobs, float(f / 60.0 - scene.sim->time()));
            scene.sim->step(jobs, dt);  // with twophase.afterStep
            REQUIRE(scene.sim->diagnostics().lost == 0);
            REQUIRE(scene.diag().airCount > n0 / 2);  // the bubble holds together
            const double t = scene.sim->time(), y = scene.airCentroid().y;
            crossed = y >= hi;
            if (y >= lo && !crossed) n += 1, st += t, sy += y, stt += t * t, sty += t * y;
        }
    }
    REQUIRE(crossed);
    REQUIRE(n >= 10);
    const double speed = (n * sty - st * sy) / (n * stt - st * st);
    MESSAGE("bubble of " << n0 << " air particles, d_e " << de * 100 << " cm: rises at " << speed << " m/s over "
                         << n << " steps; 0.711 sqrt(g d_e) x Collins " << wall << " = " << reference << " m/s");
    // Measured 0.461 m/s (0.88 of the reference); what the figure depends on: docs/TWOPHASE.md.
    CHECK(speed > 0.8 * reference);
    CHECK(speed < 1.2 * reference);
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

TEST_CASE("a resting bubble holds a pressure jump within 20 % of Laplace's 2 sigma / R") {
    // Zero gravity, a closed box full of liquid (no free surface: only the bubble's interface
    // is loaded by surface tension), sigma = 5 N/m, a ball of air 4.7 spacings in radius; the
    // divergence curvature and walls that read as liquid (docs/TWOPHASE.md).
    // R from the air's volume; the jump between the DFSPH pressure of the air inside R - h
    // and of the liquid in the shell R + h .. R + 2h, averaged over 0.2 .. 0.4 s.
    TbbJobSystem jobs(2);
    test::PoolOptions o;
    o.gravity = "[0, 0, 0]";
    o.spacing = 0.0075f;
    o.width = 0.15f;
    o.depth = 0.15f;
    o.height = 0.15f;
    const double sigma = 5.0;
    o.air = R"({ "surfaceTension": 5.0, "curvature": "divergence", "wallColour": 1,
                 "blocks": [ {"shape": "sphere", "center": [0, 0.075, 0], "radius": 0.035} ] })";
    test::TwoPhaseScene scene(test::poolJson(o), jobs);
    const std::size_t n0 = scene.diag().airCount;
    REQUIRE(n0 >= 400);
    const float h = scene.sim->supportRadius();
    for (int f = 0; f < 6; ++f) scene.twoPhase->advance(jobs, 1.0 / 30);
    double jump = 0, R = 0, shape = 0, vmax = 0;
    const int frames = 6;
    for (int f = 0; f < frames; ++f) {
        scene.twoPhase->advance(jobs, 1.0 / 30);
        REQUIRE(scene.diag().airCount == n0);  // nothing entrained, escaped or handed over
        const ParticleView P = scene.sim->view();
        const Vec3f c = scene.airCentroid();
        double V = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kAir) V += scene.twoPhase->columns().volume[i];
        const double r = std::cbrt(3.0 * V / (4.0 * std::numbers::pi));
        double pin = 0, pout = 0;
        int nin = 0, nout = 0;
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] == kLiquid) vmax = std::max(vmax, double(length(P.velocity[i])));
            const double d = length(P.position[i] - c);
            if (P.phase[i] == kAir && d < r - h) pin += P.pressure[i], ++nin;
            if (P.phase[i] == kLiquid && d > r + h && d < r + 2 * h) pout += P.pressure[i], ++nout;
        }
        REQUIRE(nin > 20);
        REQUIRE(nout > 200);
        jump += (pin / nin - pout / nout) / frames;
        R += r / frames;
        // A uniform ball's rms radius is sqrt(3/5) R: the air stays a ball of its volume.
        shape = std::max(shape, std::abs(scene.airRms() / std::sqrt(0.6) / r - 1));
    }
    const double laplace = 2 * sigma / R;
    MESSAGE("resting bubble: R " << R << " m (from the air volume), jump " << jump << " Pa, 2 sigma / R = " << laplace
                                 << " Pa (ratio " << jump / laplace << "); rms radius within " << 100 * shape
                                 << " % of a ball's; liquid's largest speed " << vmax << " m/s");
    CHECK(shape < 0.05);
    // Parasitic currents: measured up to 0.19 m/s (the thesis's laplacian curvature: 0.76).
    CHECK(vmax < 0.3);
    // Measured 0.94 (divergence curvature, walls of colour 1). Not converged in the spacing:
    // 0.94 at 3.5 spacings, 0.73 at 7 (docs/VALIDATION.md, "Surface tension").
    CHECK(jump > 0.8 * laplace);
    CHECK(jump < 1.2 * laplace);
}
