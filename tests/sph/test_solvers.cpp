#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <cstdlib>

#include "SphTestUtil.h"
#include "minnaert/engine/Engine.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/SimdTargets.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/SphModule.h"

using namespace mn;
using namespace mn::sph;

namespace {

struct Tank {
    std::string method = "dfsph";
    float spacing = 0.02f, depth = 0.4f, tolerance = 0.001f;
    std::string extra = ", \"divergenceTolerance\": 0.01";  // extra solver fields
    std::string kernel = "cubic";
    float gravity = -9.81f, maxDt = 0.004f, viscosity = 1.0f;
};

std::string tankJson(const Tank& t) {
    // MN_SPH_TEST_OVERRIDES=1 lets MN_DEBUG_* variables change the tank (for experiments only).
    auto env = [](const char* k, std::string fallback) {
        const char* on = std::getenv("MN_SPH_TEST_OVERRIDES");
        const char* v = on ? std::getenv(k) : nullptr;
        return v ? std::string(v) : fallback;
    };
    auto f = [](double v) { return std::to_string(v); };
    return std::string("{ \"spacing\": ") + f(t.spacing) + ", \"kernel\": \"" + env("MN_DEBUG_KERNEL", t.kernel) +
           "\", \"gravity\": [0, " + env("MN_DEBUG_G", f(t.gravity)) + ", 0]," +
           " \"solver\": { \"method\": \"" + env("MN_DEBUG_METHOD", t.method) + "\", \"tolerance\": " +
           f(t.tolerance) + env("MN_DEBUG_SOLVER", t.extra) + " }," +
           " \"timeStep\": { \"max\": " + env("MN_DEBUG_DT", f(t.maxDt)) + " }," +
           " \"container\": { \"shape\": \"box\", \"size\": [0.2, " + f(t.depth * 1.5) + ", 0.2] }," +
           " \"fluid\": [ { \"shape\": \"box\", \"min\": [-0.1, 0, -0.1], \"max\": [0.1, " + f(t.depth) +
           ", 0.1] } ], \"liquid\": { \"viscosity\": " + env("MN_DEBUG_VISC", f(t.viscosity)) + " } }";
}

// Height of the free surface of a resting column of cross-section `area`: the mean height of
// the area / s^2 highest particles (the top layer) plus s / 2.
float measuredSurface(const ParticleView& P, float s, float area) {
    std::vector<float> y(P.count);
    for (std::size_t i = 0; i < P.count; ++i) y[i] = P.position[i].y;
    const std::size_t top = std::min<std::size_t>(P.count, std::size_t(std::lround(area / (s * s))));
    std::nth_element(y.begin(), y.begin() + std::ptrdiff_t(top), y.end(), std::greater<float>());
    double sum = 0;
    for (std::size_t k = 0; k < top; ++k) sum += y[k];
    return float(sum / double(std::max<std::size_t>(top, 1))) + 0.5f * s;
}

// Mean pressure per lattice layer (by height), interior particles only.
struct LayerStats {
    double p = 0, y = 0, n = 0;  // weighted by step length
};

// The resting tank, settled 1 s and averaged 2 s: particle count, mass, no loss, the solver's
// tolerance every step, no projection, mean speed < 2 cm/s; every layer below 3.5 s (bottom
// layer included) within `layerBound` of rho g depth, the one above it (2-3.5 s) within
// `nearBound`, and the slope
// dp/d(depth) of the interior layers within `slopeBound` of rho g; the floor samples'
// own pressure within 10 %.
void checkTank(const Tank& tank, double layerBound, double slopeBound, double nearBound) {
    const float s = tank.spacing, tol = tank.tolerance;
    SceneConfig cfg = test::sceneFromJson(tankJson(tank));
    Simulation sim(cfg);
    TbbJobSystem jobs(2);
    sim.initialize(jobs);
    const std::size_t n0 = sim.particleCount();
    const double mass0 = double(n0) * sim.phases()[kLiquid].particleMass;
    const float rho0 = cfg.phases[kLiquid].restDensity, g = 9.81f;
    // Settle 1 s, then average pressure per depth over 2 s (time-averaged hydrostatics).
    for (int f = 0; f < 30; ++f) sim.advance(jobs, 1.0 / 30);
    std::map<int, LayerStats> layers;
    LayerStats floor;  // wall samples under the interior (DFSPH wall pressure)
    float worstSolverErr = 0;
    int projected = 0;
    double speedSum = 0;
    std::size_t speedN = 0;
    // Every step counts, weighted by its length: a frame's last steps are shorter (split
    // before the frame end), and a shorter DFSPH step reads higher pressures (it removes the
    // residual density error within dt): frame-end samples alone read up to 3 % high.
    const double end = sim.time() + 2.0;
    while (end - sim.time() > 1e-6) {
        const double frameEnd = std::min(end, std::floor(sim.time() * 30 + 1e-6 + 1) / 30);
        const float w = sim.stepAdaptive(jobs, float(frameEnd - sim.time()));
        worstSolverErr = std::max(worstSolverErr, sim.diagnostics().solverDensityError);
        projected += int(sim.diagnostics().projected);
        const ParticleView P = sim.view();
        // Free surface as it stands: the top lattice layer's mean height plus half a spacing
        // (a tank that settles a little expanded stands above N V0 / area, and depths
        // measured from that nominal surface read its layers several per cent high).
        const float surface = measuredSurface(P, s, 0.2f * 0.2f);
        const auto pb = sim.solver().boundaryPressure();
        const BoundaryParticles& B = sim.container().boundary();
        REQUIRE(pb.size() == B.size());
        for (std::size_t b = 0; b < B.size(); ++b) {
            const Vec3f x = B.position[b];
            if (x.y > 0 || x.y < -s || std::abs(x.x) > 0.1f - 2 * s || std::abs(x.z) > 0.1f - 2 * s) continue;
            floor.p += w * pb[b];
            floor.y += w * (surface - x.y);
            floor.n += w;
        }
        for (std::size_t i = 0; i < P.count; ++i) {
            const Vec3f x = P.position[i];
            speedSum += length(P.velocity[i]);
            ++speedN;
            if (std::abs(x.x) > 0.1f - 2 * s || std::abs(x.z) > 0.1f - 2 * s) continue;  // away from side walls
            LayerStats& L = layers[int(std::floor((surface - x.y) / (2 * s)))];
            L.p += w * P.pressure[i];
            L.y += w * (surface - x.y);
            L.n += w;
        }
    }
    const auto& d = sim.diagnostics();
    MESSAGE("particles " << n0 << " steps " << d.step << " dt " << d.dt << " iters " << d.solverIterations
                         << " solverErr " << d.solverDensityError << " avgErr " << d.avgDensityError << " maxErr "
                         << d.maxDensityError << " vmax " << d.maxSpeed);
    CHECK(sim.particleCount() == n0);
    CHECK(d.totalMass == doctest::Approx(mass0).epsilon(1e-5));
    CHECK(d.lost == 0);
    CHECK(worstSolverErr <= tol * 1.0001f);
    // The walls hold the fluid without putting it back by force (docs/SPH.md, wall
    // constraints), and the tank is calm.
    CHECK(projected == 0);
    const double meanSpeed = speedSum / double(speedN);
    MESSAGE("mean speed " << meanSpeed << " m/s");
    CHECK(meanSpeed < 0.02);
    // The top layer (free surface, particle deficiency) is left out.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (auto& [k, L] : layers) {
        const double depth = L.y / L.n, p = L.p / L.n;
        const double expected = rho0 * g * depth;
        MESSAGE("layer " << k << " depth " << depth << " p " << p << " rho g d " << expected << " rel "
                         << (p - expected) / expected);
        // The second layer below the surface (depth 2-3.5 s) reads a few per cent high in
        // every form; the bound there is nearBound.
        if (depth > 3.5 * s) CHECK(std::abs(p / expected - 1.0) < layerBound);
        else if (depth > 2 * s) CHECK(std::abs(p / expected - 1.0) < nearBound);
        if (depth > 3 * s && depth < 0.4 - 3 * s) {
            sx += depth; sy += p; sxx += depth * depth; sxy += depth * p; ++m;
        }
    }
    REQUIRE(m >= 4);
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    MESSAGE("dp/ddepth " << slope << " rho g " << rho0 * g);
    CHECK(std::abs(slope / (rho0 * g) - 1.0) < slopeBound);
    REQUIRE(floor.n > 0);
    const double floorDepth = floor.y / floor.n, floorP = floor.p / floor.n;
    MESSAGE("floor samples " << floor.n << " depth " << floorDepth << " p " << floorP << " rho g d "
                             << rho0 * g * floorDepth << " rel " << floorP / (rho0 * g * floorDepth) - 1
                             << " projected " << projected);
    // The wall samples' own pressure (boundaryPressure) at the floor.
    CHECK(std::abs(floorP / (rho0 * g * floorDepth) - 1.0) < 0.1);
}

}  // namespace

// Figures (cubic, s = 2 cm, 0.4 m deep; docs/SPH.md, "Hydrostatic tank"), depths from the
// surface as it stands (measuredSurface), over six realisations (max step 3, 3.5, 4, 4.5 ms,
// viscosity 0.8, 1.2 Pa s, through MN_SPH_TEST_OVERRIDES); the bounds hold that scatter.
TEST_CASE("hydrostatic tank: DFSPH with local gradient correction, layers within 2 %, slope within 3 %") {
    // Measured: layers below 3.5 s -1.05..+1.59 %, the second layer +2.45..+3.02 %, slope
    // -0.98..-2.02 %.
    Tank tank;
    tank.extra = ", \"divergenceTolerance\": 0.01, \"gradientCorrection\": true, \"gradientSmoothing\": false";
    checkTank(tank, 0.02, 0.03, 0.05);
}

TEST_CASE("hydrostatic tank: DFSPH with smoothed gradient correction, layers within 2.5 %, slope within 3 %") {
    // Measured: layers below 3.5 s -1.57..+1.48 %, the second layer +3.55..+4.44 %, slope
    // -1.68..-2.14 %.
    Tank tank;
    tank.extra = ", \"divergenceTolerance\": 0.01, \"gradientCorrection\": true";
    checkTank(tank, 0.025, 0.03, 0.06);
}

namespace {
// Kinetic energy [J] of the test tank at water's viscosity after each of `marks` [s]
// (from rest), DFSPH with the gradient correction, L_i local or smoothed.
std::vector<double> waterTankEnergy(bool smoothing, std::initializer_list<double> marks) {
    Tank tank;
    tank.viscosity = 1.0e-3f;
    tank.extra = std::string(", \"divergenceTolerance\": 0.01, \"gradientCorrection\": true, \"gradientSmoothing\": ") +
                 (smoothing ? "true" : "false");
    Simulation sim(test::sceneFromJson(tankJson(tank)));
    TbbJobSystem jobs(2);
    sim.initialize(jobs);
    std::vector<double> ke;
    for (const double t : marks) {
        while (t - sim.time() > 1e-6) sim.advance(jobs, std::min(1.0 / 30, t - sim.time()));
        ke.push_back(sim.diagnostics().kineticEnergy);
    }
    return ke;
}
}  // namespace

TEST_CASE("gradient correction at water's viscosity: the tank calms with the smoothed and the local L") {
    // With the divergence solve on the predicted velocity (it carries the pressure that
    // holds the water up) the local L_i no longer pumps energy into the tank: both forms
    // lose at least half their kinetic energy between 0.37 and 1.48 s.
    const std::vector<double> smoothed = waterTankEnergy(true, {0.37, 1.48});
    const std::vector<double> local = waterTankEnergy(false, {0.37, 1.48});
    MESSAGE("kinetic energy smoothed " << smoothed[0] << " -> " << smoothed[1] << " J, local " << local[0] << " -> "
                                       << local[1] << " J");
    CHECK(smoothed[1] < 0.5 * smoothed[0]);
    CHECK(local[1] < 0.5 * local[0]);
}

TEST_CASE("hydrostatic tank: DFSPH without gradient correction, layers within 3 %, slope within 1.5 %") {
    // Measured: layers below 3.5 s -0.11..+2.30 %, the second layer +3.38..+6.14 %, slope
    // +0.08..+0.85 %.
    Tank tank;
    checkTank(tank, 0.03, 0.015, 0.08);
}

namespace {
std::string sloshJson(const char* method) {
    return std::string(R"({
      "spacing": 0.025, "kernel": "cubic",
      "solver": { "method": ")") + method + R"(" },
      "timeStep": { "max": 0.004 },
      "container": { "shape": "box", "size": [0.4, 0.3, 0.2],
                     "motion": { "translation": [0.06, 0.02, 0], "frequency": 3.0,
                                 "rotationAxis": [0, 0, 1], "rotationAmplitude": 0.3, "rotationFrequency": 2.0 } },
      "fluid": [ { "shape": "box", "min": [-0.2, 0, -0.1], "max": [0.0, 0.15, 0.1], "velocity": [1, 0, 0] } ],
      "liquid": { "viscosity": 0.5 }
    })";
}
}  // namespace

TEST_CASE("violent sloshing: a hard-shaken box loses no particle and stays finite (all solvers)") {
    for (const char* method : {"dfsph", "wcsph", "tait"}) {
        CAPTURE(method);
        Simulation sim(test::sceneFromJson(sloshJson(method)));
        TbbJobSystem jobs(2);
        sim.initialize(jobs);
        const std::size_t n0 = sim.particleCount();
        const double m0 = double(n0) * sim.phases()[kLiquid].particleMass;
        std::size_t projected = 0;
        for (int f = 0; f < 30; ++f) {
            sim.advance(jobs, 1.0 / 60);
            const auto& d = sim.diagnostics();
            REQUIRE(d.lost == 0);
            projected += d.projected;
            CHECK(std::isfinite(d.kineticEnergy));
        }
        const auto& d = sim.diagnostics();
        MESSAGE(std::string(method) << ": n " << n0 << " steps " << d.step << " vmax " << d.maxSpeed << " projected " << projected);
        CHECK(sim.particleCount() == n0);
        CHECK(d.totalMass == doctest::Approx(m0).epsilon(1e-5));
        CHECK(d.phaseCount[kLiquid] == n0);
        const ParticleView P = sim.view();
        const auto& C = sim.container();
        for (std::size_t i = 0; i < P.count; ++i) REQUIRE(C.insideLocal(C.transform().applyInverse(P.position[i]), -1e-5f));
        CHECK(d.kineticEnergy > 0);  // the shaking made waves
    }
}

TEST_CASE("same scene on 1 and 2 threads gives the same result (bitwise)") {
    for (const char* method : {"dfsph", "wcsph"}) {
        CAPTURE(method);
        const SceneConfig cfg = test::sceneFromJson(sloshJson(method));
        Simulation a(cfg), b(cfg);
        SerialJobSystem one;
        TbbJobSystem two(2);
        a.initialize(one);
        b.initialize(two);
        for (int f = 0; f < 6; ++f) {
            a.advance(one, 1.0 / 60);
            b.advance(two, 1.0 / 60);
        }
        REQUIRE(a.particleCount() == b.particleCount());
        CHECK(a.stepCount() == b.stepCount());
        const ParticleView A = a.view(), B = b.view();
        std::size_t differ = 0;
        for (std::size_t i = 0; i < A.count; ++i)
            if (!(A.position[i] == B.position[i]) || !(A.velocity[i] == B.velocity[i])) ++differ;
        CHECK(differ == 0);
        CHECK(a.diagnostics().kineticEnergy == b.diagnostics().kineticEnergy);
    }
}

TEST_CASE("DFSPH with both viscosities gives the same bits on every SIMD target") {
    // The pair loops (DFSPH factor, rate and velocity passes, XSPH, thesis viscosity) sum
    // in 4 lanes in the same order on every Highway target: the same scene stepped on each
    // target this CPU runs must end in the same state, bit for bit.
    const SceneConfig cfg = test::sceneFromJson(sloshJson("dfsph"));
    const std::vector<std::string> targets = simdTargets();
    REQUIRE(!targets.empty());
    std::vector<Vec3f> x0, v0;
    double e0 = 0;
    for (const std::string& t : targets) {
        CAPTURE(t);
        setSimdTarget(t);  // before the solver and forces are made: they take the target then
        Simulation sim(cfg);
        TbbJobSystem two(2);
        sim.initialize(two);
        for (int f = 0; f < 4; ++f) sim.advance(two, 1.0 / 60);
        const ParticleView P = sim.view();
        CHECK(sim.diagnostics().kineticEnergy > 0);
        if (t == targets.front()) {
            x0.assign(P.position, P.position + P.count);
            v0.assign(P.velocity, P.velocity + P.count);
            e0 = sim.diagnostics().kineticEnergy;
            continue;
        }
        REQUIRE(P.count == x0.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (!(P.position[i] == x0[i]) || !(P.velocity[i] == v0[i])) ++differ;
        CHECK(differ == 0);
        CHECK(sim.diagnostics().kineticEnergy == e0);
    }
    setSimdTarget("");
}

TEST_CASE("a time step far above the CFL limit is caught by the adaptive step") {
    SceneConfig cfg = test::sceneFromJson(R"({
      "spacing": 0.02, "kernel": "cubic", "solver": { "method": "wcsph" },
      "timeStep": { "max": 0.5 },
      "container": { "shape": "box", "size": [0.4, 0.4, 0.4] },
      "fluid": [ { "shape": "box", "min": [-0.1, 0.1, -0.1], "max": [0.1, 0.2, 0.1], "velocity": [8, 0, 0] } ]
    })");
    Simulation sim(cfg);
    SerialJobSystem jobs;
    sim.initialize(jobs);
    // Ask for a whole 0.2 s frame: the adaptive step must split it.
    const float dt = sim.nextTimeStep(jobs, 0.2f);
    const float cflLimit = cfg.timeStep.cfl * cfg.spacing / 8.0f;
    CHECK(dt <= cflLimit * 1.0001f);
    // Near a frame end: no sliver. Between one and two steps left, the last two share it.
    CHECK(sim.nextTimeStep(jobs, 2.5f * dt) == dt);
    CHECK(sim.nextTimeStep(jobs, 1.5f * dt) == doctest::Approx(0.75f * dt).epsilon(1e-6));
    CHECK(sim.diagnostics().dtLimit == "frame end (split)");
    CHECK(sim.nextTimeStep(jobs, 0.5f * dt) == 0.5f * dt);
    CHECK(sim.diagnostics().dtLimit == "frame end");
    const int n = sim.advance(jobs, 0.05);
    CHECK(n > 10);
    CHECK(sim.diagnostics().lost == 0);
    CHECK(std::isfinite(sim.diagnostics().kineticEnergy));
    // Fixed mode with a huge step is still capped by the limits (unless trustFixed).
    SceneConfig fixed = cfg;
    fixed.timeStep.adaptive = false;
    fixed.timeStep.fixedStep = 0.1f;
    Simulation f(fixed);
    f.initialize(jobs);
    CHECK(f.nextTimeStep(jobs, 1.0f) <= cflLimit * 1.0001f);
}

TEST_CASE("a sliver of a step (below timeStep.min) does not kick the incompressible solver") {
    SceneConfig cfg = test::sceneFromJson(R"({
      "spacing": 0.02, "kernel": "cubic", "solver": { "method": "dfsph" },
      "container": { "shape": "box", "size": [0.6, 0.4, 0.2] },
      "fluid": [ { "shape": "box", "min": [-0.3, 0, -0.1], "max": [-0.1, 0.3, 0.1] } ]
    })");
    Simulation sim(cfg);
    SerialJobSystem jobs;
    sim.initialize(jobs);
    sim.advance(jobs, 0.05);
    const double ke = sim.diagnostics().kineticEnergy, t = sim.time();
    const std::size_t steps = sim.stepCount();
    sim.step(jobs, 1e-10f);  // a caller's frame end 1e-10 s past its last step
    CHECK(sim.time() == doctest::Approx(t + 1e-10).epsilon(1e-12));
    CHECK(sim.stepCount() == steps + 1);
    CHECK(sim.diagnostics().kineticEnergy == doctest::Approx(ke).epsilon(1e-4));
    sim.advance(jobs, 0.02);
    CHECK(sim.diagnostics().kineticEnergy < 4 * ke);  // the collapse goes on, no kick
    CHECK(sim.diagnostics().lost == 0);
}

TEST_CASE("particles collapsed onto each other stop the run with a message, not n^2 memory") {
    Simulation sim(test::sceneFromJson(sloshJson("wcsph")));
    SerialJobSystem jobs;
    sim.initialize(jobs);
    sim.step(jobs, 1e-4f);
    const ParticleView P = sim.view();
    REQUIRE(P.count > sim.neighbours().limit);  // all within h of each other: more than the limit
    for (std::size_t i = 0; i < P.count; ++i) P.position[i] = Vec3f{-0.1f, 0.05f, 0.0f} + Vec3f{0, 0, 1e-6f} * float(i % 7);
    try {
        sim.step(jobs, 1e-4f);
        FAIL("no exception");
    } catch (const SimulationError& e) {
        const std::string m = e.what();
        CHECK(m.find("neighbours") != std::string::npos);
        CHECK(m.find("blown up") != std::string::npos);
    }
    const NeighbourLists& L = sim.neighbours();
    CHECK(L.stride <= L.limit);  // the lists never grew past the limit
}

TEST_CASE("non-finite state stops with a message naming the step and the particle") {
    Simulation sim(test::sceneFromJson(sloshJson("wcsph")));
    SerialJobSystem jobs;
    sim.initialize(jobs);
    sim.step(jobs, 1e-4f);
    sim.view().velocity[17] = Vec3f{NAN, 0, 0};
    try {
        sim.step(jobs, 1e-4f);
        FAIL("no exception");
    } catch (const SimulationError& e) {
        const std::string m = e.what();
        CHECK(m.find("step 1") != std::string::npos);
        CHECK(m.find("particle row") != std::string::npos);
    }
    CHECK_THROWS_AS(sim.step(jobs, -1.0f), SimulationError);
}

TEST_CASE("weakly compressible tank: near rest density, and the pressure below the surface is rho g d") {
    // The thesis's pressure force (3.12, Mueller et al. 2003) carries a factor 1/2 that
    // halves the pressure gradient in a full neighbourhood, so a resting column needed twice
    // rho g d; the force now has the whole gradient, the walls the mirrored pressure.
    Tank t;
    t.method = "wcsph";
    t.depth = 0.2f;
    Simulation sim(test::sceneFromJson(tankJson(t)));
    TbbJobSystem jobs(2);
    sim.initialize(jobs);
    const std::size_t n0 = sim.particleCount();
    for (int f = 0; f < 30; ++f) sim.advance(jobs, 1.0 / 30);  // settle 1 s
    const auto& d = sim.diagnostics();
    MESSAGE("wcsph tank: avgErr " << d.avgDensityError << " maxErr " << d.maxDensityError << " vmax " << d.maxSpeed
                                  << " dt " << d.dt << " (" << d.dtLimit << ")");
    CHECK(sim.particleCount() == n0);
    CHECK(d.avgDensityError < 0.02);  // c = 10 sqrt(2 g H): ~1 % compression expected
    CHECK(d.lost == 0);
    const float s = t.spacing, rho0 = 998.2f, g = 9.81f;
    std::map<int, LayerStats> layers;
    for (int f = 0; f < 15; ++f) {
        sim.advance(jobs, 1.0 / 30);
        const ParticleView P = sim.view();
        const float surface = measuredSurface(P, s, 0.2f * 0.2f);
        for (std::size_t i = 0; i < P.count; ++i) {
            const Vec3f x = P.position[i];
            if (std::abs(x.x) > 0.1f - 2 * s || std::abs(x.z) > 0.1f - 2 * s) continue;
            LayerStats& L = layers[int(std::floor((surface - x.y) / (2 * s)))];
            L.p += P.pressure[i];
            L.y += surface - x.y;
            L.n += 1;
        }
    }
    int checked = 0;
    for (auto& [k, L] : layers) {
        const double depth = L.y / L.n, p = L.p / L.n, expected = rho0 * g * depth;
        MESSAGE("wcsph layer " << k << " depth " << depth << " p " << p << " rho g d " << expected << " rel "
                               << (p - expected) / expected);
        if (depth > 3 * s && depth < t.depth - 2 * s) {
            // Measured +0.2 % and +8.6 % (the column still rings after 1 s: the layers move by
            // about 5 % with the averaging window); the halved gradient read +100 %.
            CHECK(std::abs(p / expected - 1.0) < 0.15);
            ++checked;
        }
    }
    CHECK(checked >= 2);
}

TEST_CASE("SphModule runs the same step as Simulation through the engine's job graph") {
    const SceneConfig cfg = test::sceneFromJson(sloshJson("dfsph"));
    SerialJobSystem jobs;
    Engine engine(jobs);
    auto& mod = engine.emplaceModule<SphModule>(cfg);
    engine.build();
    CHECK(engine.stepGraph().hasEdge("sph.forces", "sph.divergence"));
    CHECK(engine.stepGraph().hasEdge("sph.divergence", "sph.pressure"));
    CHECK(engine.stepGraph().hasEdge("sph.grid", "sph.density"));
    mod.initialize(jobs);
    Simulation direct(cfg);
    direct.initialize(jobs);
    for (int k = 0; k < 5; ++k) {
        const float dt = mod.nextTimeStep(jobs, 1.0f);
        engine.step(dt);
        direct.step(jobs, direct.nextTimeStep(jobs, 1.0f));
    }
    Simulation& s = mod.simulation();
    CHECK(&engine.world().resource<Simulation>("sph.simulation") == &s);
    REQUIRE(s.particleCount() == direct.particleCount());
    CHECK(s.diagnostics().kineticEnergy == direct.diagnostics().kineticEnergy);
    CHECK(engine.world().table("particles").size() == s.particleCount());
}

TEST_CASE("Chebyshev acceleration: a collapsing column meets the same tolerances in fewer updates") {
    // solver.chebyshevRho (Wang 2015) against plain relaxed Jacobi (chebyshevRho 0) on a
    // column released in a box: every step within the density tolerance, the same flow
    // (kinetic energy, front), and at least a quarter fewer divergence updates. Measured over
    // 0.15 s: 4.9 -> 2.7 divergence and 7.0 -> 3.4 density updates a step, KE within 0.4 %.
    auto run = [](float rho) {
        const std::string json = std::string(R"({
          "spacing": 0.02, "kernel": "cubic",
          "solver": { "method": "dfsph", "tolerance": 0.001, "chebyshevRho": )") + std::to_string(rho) + R"( },
          "timeStep": { "max": 0.004 },
          "container": { "shape": "box", "size": [0.6, 0.4, 0.2] },
          "fluid": [ { "shape": "box", "min": [-0.3, 0, -0.1], "max": [-0.1, 0.3, 0.1] } ]
        })";
        SceneConfig cfg = test::sceneFromJson(json);
        Simulation sim(cfg);
        TbbJobSystem jobs(2);
        sim.initialize(jobs);
        struct Out { double ke = 0, front = -1; std::uint64_t divergence = 0, density = 0, steps = 0; float worst = 0; };
        Out o;
        while (sim.time() < 0.15 - 1e-6) {
            sim.stepAdaptive(jobs, float(0.15 - sim.time()));
            o.worst = std::max(o.worst, sim.diagnostics().solverDensityError);
        }
        const ParticleView P = sim.view();
        for (std::size_t i = 0; i < P.count; ++i) o.front = std::max(o.front, double(P.position[i].x));
        o.ke = sim.diagnostics().kineticEnergy;
        o.divergence = sim.diagnostics().divergenceIterationsTotal;
        o.density = sim.diagnostics().solverIterationsTotal;
        o.steps = sim.diagnostics().step;
        return o;
    };
    const auto jacobi = run(0.0f), chebyshev = run(0.9f);
    MESSAGE("Jacobi: " << jacobi.divergence << " divergence + " << jacobi.density << " density updates in "
                       << jacobi.steps << " steps, KE " << jacobi.ke << " J, front " << jacobi.front
                       << " m; Chebyshev: " << chebyshev.divergence << " + " << chebyshev.density << " in "
                       << chebyshev.steps << " steps, KE " << chebyshev.ke << " J, front " << chebyshev.front << " m");
    CHECK(jacobi.worst <= 0.001f * 1.0001f);
    CHECK(chebyshev.worst <= 0.001f * 1.0001f);
    CHECK(chebyshev.ke == doctest::Approx(jacobi.ke).epsilon(0.05));
    CHECK(chebyshev.front == doctest::Approx(jacobi.front).epsilon(0.03));
    CHECK(double(chebyshev.divergence) / double(chebyshev.steps) <= 0.75 * double(jacobi.divergence) / double(jacobi.steps));
}

namespace {
// Zones of each name recorded by `trace`.
std::map<std::string, int> zoneCounts(Trace& trace) {
    std::map<std::string, int> n;
    trace.drain([&](std::size_t, const Trace::Event& e) {
        if (e.kind == 0) ++n[e.name];
    });
    return n;
}
const char* const kStages[] = {"sph.emit",       "sph.grid",     "sph.density",  "sph.forces",
                               "sph.divergence", "sph.pressure", "sph.integrate"};
}  // namespace

TEST_CASE("one driver: each stage is timed and traced once per step, with or without an engine") {
    const SceneConfig cfg = test::sceneFromJson(sloshJson("dfsph"));
    SerialJobSystem jobs;  // no trace of its own: only the systems' zones are recorded
    {
        Simulation sim(cfg);
        Trace trace;
        sim.setTrace(&trace);
        sim.initialize(jobs);
        for (int k = 0; k < 3; ++k) sim.step(jobs, 1e-3f);
        const auto zones = zoneCounts(trace);
        for (const char* s : kStages) {
            CAPTURE(s);
            CHECK(zones.count(s) == 1);
            if (zones.count(s)) CHECK(zones.at(s) == 3);
        }
        for (const StepTimings::Entry& e : sim.timings().entries()) CHECK(e.runs == 3);
        CHECK(sim.timings().entries().size() == std::size(kStages));
        CHECK(sim.stageTimes().steps == 3);
    }
    {
        Engine engine(jobs);
        jobs.setTrace(nullptr);
        auto& mod = engine.emplaceModule<SphModule>(cfg);
        engine.build();
        mod.simulation().setTrace(&engine.trace());  // as the sandbox does (the forces' own zones)
        mod.initialize(jobs);
        for (int k = 0; k < 3; ++k) engine.step(1e-3);
        const auto zones = zoneCounts(engine.trace());
        for (const char* s : kStages) {
            CAPTURE(s);
            if (zones.count(s)) CHECK(zones.at(s) == 3);
            else CHECK(zones.count(s) == 1);
        }
        int timed = 0;
        for (const StepTimings::Entry& e : engine.timings().entries())
            if (e.name.rfind("sph.", 0) == 0) {
                CHECK(e.runs == 3);
                ++timed;
            }
        CHECK(timed == int(std::size(kStages)));
        CHECK(mod.simulation().timings().entries().empty());  // not timed a second time
    }
}

TEST_CASE("declared access: a force touching a column sph.forces does not declare fails, naming both") {
    struct TouchesExtra final : Force {
        const char* name() const override { return "test.extra"; }
        void apply(ForceContext& ctx) override { ctx.table.column<float>("test.extra")[0] += 1.0f; }
    };
    const SceneConfig cfg = test::sceneFromJson(sloshJson("wcsph"));
    SerialJobSystem jobs;
    REQUIRE(access::checking());
    for (const bool declared : {false, true}) {
        CAPTURE(declared);
        Simulation sim(cfg);
        sim.table().addColumn<float>("test.extra");
        sim.addForce(std::make_unique<TouchesExtra>());
        if (declared) sim.extendStepSystem("sph.forces", {}, {"particles.test.extra"});
        sim.initialize(jobs);
        if (declared) {
            CHECK_NOTHROW(sim.step(jobs, 1e-3f));
        } else {
            CHECK_THROWS_WITH_AS(sim.step(jobs, 1e-3f),
                                 doctest::Contains("system 'sph.forces' touched column 'particles.test.extra'"),
                                 AccessError);
        }
    }
}

TEST_CASE("a step shorter than timeStep.min coasts under the engine as in Simulation::step") {
    const SceneConfig cfg = test::sceneFromJson(sloshJson("dfsph"));
    SerialJobSystem jobs;
    Engine engine(jobs);
    auto& mod = engine.emplaceModule<SphModule>(cfg);
    engine.build();
    mod.initialize(jobs);
    Simulation direct(cfg);
    direct.initialize(jobs);
    for (int k = 0; k < 3; ++k) {
        engine.step(mod.nextTimeStep(jobs, 1.0f));
        direct.step(jobs, direct.nextTimeStep(jobs, 1.0f));
    }
    engine.step(1e-10);
    direct.step(jobs, 1e-10f);
    const ParticleView a = mod.simulation().view(), b = direct.view();
    REQUIRE(a.count == b.count);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.count; ++i)
        differ += a.position[i].x != b.position[i].x || a.position[i].y != b.position[i].y ||
                  a.velocity[i].x != b.velocity[i].x || a.velocity[i].y != b.velocity[i].y;
    CHECK(differ == 0);
    CHECK(mod.simulation().diagnostics().kineticEnergy == direct.diagnostics().kineticEnergy);
}
