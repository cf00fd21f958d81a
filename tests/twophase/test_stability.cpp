// Stability sweep: density ratio (liquid / air, 1 to 1000) x time-step factor.
// Each cell simulates a small pool with a pocket of air; it is stable when it
// stays finite, loses nothing, its air moves less than h per step and no speed
// runs away. The default settings (DFSPH, air in the projection, factor 1) must be stable
// over the whole ratio range; the weakly compressible solver's drag and thesis couplings
// are reported for contrast (docs/VALIDATION.md has the full map with the resting-pool
// checks).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "TwoPhaseTestUtil.h"

using namespace mn;
using namespace mn::sph;

namespace {

struct Cell {
    bool stable = true;
    std::string why;
    float maxDisp = 0, maxSpeed = 0;
};

Cell runCell(float ratio, float factor, const char* model, JobSystem& jobs) {
    test::PoolOptions o;
    o.solver = std::string(model) == "projection" ? "dfsph" : "wcsph";
    o.spacing = 0.02f;
    o.width = 0.16f;
    o.depth = 0.14f;
    o.height = 0.24f;
    char air[512];
    std::snprintf(air, sizeof air,
                  R"({ "restDensity": %g, "coupling": {"model": "%s"},
                       "blocks": [ {"shape": "sphere", "center": [0.0, 0.05, 0.0], "radius": 0.025} ] })",
                  998.2 / double(ratio), model);
    o.air = air;
    Cell c;
    try {
        test::TwoPhaseScene scene(test::poolJson(o), jobs);
        const float h = scene.sim->supportRadius();
        const float speedBound = 10.0f * std::sqrt(2.0f * 9.81f * o.height);
        double t = 0;
        while (t < 0.12) {
            const float dt = factor * scene.sim->nextTimeStep(jobs, 0.01f);
            scene.sim->step(jobs, dt);
            t += dt;
            const auto& d = scene.diag();
            c.maxDisp = std::max(c.maxDisp, d.maxAirDisplacement);
            // Speeds after the air coupling (the SPH step's own diagnostics see the air's
            // transient a = f / rho velocity that the coupling replaces).
            const ParticleView P = scene.sim->view();
            float v2 = 0;
            for (std::size_t i = 0; i < P.count; ++i) {
                const float s2 = lengthSquared(P.velocity[i]);
                if (!std::isfinite(s2)) throw std::runtime_error("non-finite velocity");
                v2 = std::max(v2, s2);
            }
            c.maxSpeed = std::max(c.maxSpeed, std::sqrt(v2));
            if (scene.sim->diagnostics().lost > 0) throw std::runtime_error("particles lost");
            if (d.maxAirDisplacement >= 1.0f) throw std::runtime_error("air moved more than h in one step");
            if (c.maxSpeed > speedBound) throw std::runtime_error("speed ran away");
        }
        (void)h;
    } catch (const std::exception& e) {
        c.stable = false;
        c.why = e.what();
    }
    return c;
}

}  // namespace

TEST_CASE("stability sweep over density ratio x time-step factor: defaults stable for ratios 1 to 1000") {
    TbbJobSystem jobs(2);
    const float ratios[] = {1, 10, 100, 829, 1000};  // 829 = water / air at 20 C
    const float factors[] = {0.5f, 1.0f, 2.0f};
    std::ostringstream table;
    table << "\nratio  factor  model       result     max air disp/h  max speed\n";
    auto row = [&](float ratio, float factor, const char* model, const Cell& c) {
        char line[256];
        std::snprintf(line, sizeof line, "%5.0f  %5.1f   %-10s  %-9s  %8.3f        %6.2f  %s\n", ratio, factor, model,
                      c.stable ? "stable" : "UNSTABLE", c.maxDisp, c.maxSpeed, c.why.c_str());
        table << line;
    };
    for (const float ratio : ratios) {
        for (const float factor : factors) {
            const Cell c = runCell(ratio, factor, "projection", jobs);
            row(ratio, factor, "projection", c);
            if (factor == 1.0f) CHECK_MESSAGE(c.stable, "dfsph, ratio " << ratio << ": " << c.why);
        }
        row(ratio, 1.0f, "drag", runCell(ratio, 1.0f, "drag", jobs));
    }
    MESSAGE(table.str());
}
