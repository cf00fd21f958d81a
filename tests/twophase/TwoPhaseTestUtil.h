#pragma once
// Fixture helpers for the two-phase tests: a liquid + air scene from JSON,
// simulated through TwoPhase, and a small pool generator.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/twophase/TwoPhase.h"

namespace mn::sph::test {

struct TwoPhaseScene {
    SceneConfig sph;
    twophase::AirConfig air;
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<twophase::TwoPhase> twoPhase;

    TwoPhaseScene(const std::string& json, JobSystem& jobs) {
        ConfigReader r = ConfigReader::fromString(json, "<test>");
        sph = readSphConfig(r);
        air = twophase::readAirConfig(r);
        r.finish();
        twophase::configurePhases(air, sph);
        sim = std::make_unique<Simulation>(sph);
        twoPhase = std::make_unique<twophase::TwoPhase>(*sim, air);
        twoPhase->initialize(jobs);
    }
    const twophase::TwoPhaseDiagnostics& diag() const { return twoPhase->diagnostics(); }
    // Mean position of the air particles (zero when there are none).
    Vec3f airCentroid() const {
        const ParticleView P = sim->view();
        Vec3f c{};
        std::size_t n = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kAir) {
                c += P.position[i];
                ++n;
            }
        return n ? c / float(n) : c;
    }
    // Largest distance of an air particle from the air centroid.
    float airSpread() const {
        const ParticleView P = sim->view();
        const Vec3f c = airCentroid();
        float r = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kAir) r = std::max(r, length(P.position[i] - c));
        return r;
    }
    // Root-mean-square distance of the air particles from their centroid.
    float airRms() const {
        const ParticleView P = sim->view();
        const Vec3f c = airCentroid();
        double s = 0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kAir) {
                s += double(lengthSquared(P.position[i] - c));
                ++n;
            }
        return n ? float(std::sqrt(s / double(n))) : 0.0f;
    }
    // Rows of the hand-over table so far (AirLifecycle.h).
    std::size_t handovers() const {
        World& w = sim->world();
        return w.hasTable(twophase::kHandoverTable) ? w.table(twophase::kHandoverTable).size() : 0;
    }
    // Highest liquid particle (free surface ~ this + spacing / 2).
    float liquidTop() const {
        const ParticleView P = sim->view();
        float y = -1e30f;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == kLiquid) y = std::max(y, P.position[i].y);
        return y;
    }
};

struct PoolOptions {
    float spacing = 0.015f;
    float width = 0.12f;      // box x and z [m]
    float depth = 0.12f;      // water depth [m]
    float height = 0.2f;      // box height [m]
    const char* solver = "dfsph";
    const char* gravity = "[0, -9.81, 0]";
    float speedOfSound = 0;   // 0: solver default
    std::string air = "{}";   // the "air" object
    std::string timeStep = R"({ "max": 0.002 })";
    float xsph = 0.05f;       // liquid.xsph
};

// A box of water at rest, filling the box up to `depth` (its lattice continues the walls').
inline std::string poolJson(const PoolOptions& o) {
    const float m = 0.0f;
    char buf[4096];
    std::snprintf(buf, sizeof buf, R"({
      "spacing": %g, "kernel": "cubic", "gravity": %s,
      "solver": { "method": "%s", "speedOfSound": %g },
      "timeStep": %s,
      "container": { "shape": "box", "size": [%g, %g, %g] },
      "fluid": [ { "shape": "box", "min": [%g, %g, %g], "max": [%g, %g, %g] } ],
      "liquid": { "xsph": %g },
      "air": %s
    })",
                  o.spacing, o.gravity, o.solver, o.speedOfSound, o.timeStep.c_str(), o.width, o.height, o.width,
                  -0.5f * o.width + m, m, -0.5f * o.width + m, 0.5f * o.width - m, o.depth, 0.5f * o.width - m,
                  double(o.xsph), o.air.c_str());
    return buf;
}

}  // namespace mn::sph::test
