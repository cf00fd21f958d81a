// Validation case "laplace": scenes/validation/resting_bubble.json, a ball of air at rest in a
// closed box full of water at zero gravity (sigma = 5 N/m). Reference: Laplace's pressure jump
// 2 sigma / R across a spherical interface (Laplace 1806; Young 1805).
// Measured every step over the second half of the run: R from the air's volume (the
// particles' air.volume column), the jump between the mean DFSPH pressure of the air inside
// R - h and of the liquid in the shell R + h .. R + 2h around the air's centroid.
// Error |<jump> / (2 sigma / R) - 1|. DFSPH only: the weakly compressible solvers carry air in
// the drag coupling, outside their pressure (docs/TWOPHASE.md).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ValidationCases.h"
#include "minnaert/sph/Simulation.h"

namespace mn::bench {

namespace {

constexpr double kSigma = 5.0;  // resting_bubble.json air.surfaceTension [N/m]

struct JumpAverage {
    double jump = 0, radius = 0, shape = 0, maxSpeed = 0;
    int samples = 0;
    void add(const sph::Simulation& sim) {
        const sph::ParticleView P = sim.view();
        // Read-only: the observer sees the stepped simulation as const.
        Table& table = const_cast<sph::Simulation&>(sim).table();
        if (!table.hasColumn("air.volume")) return;
        const float* volume = table.column<float>("air.volume").data();
        Vec3f c{};
        double V = 0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == sph::kAir) c += P.position[i], V += volume[i], ++n;
        if (n == 0) return;
        c = c / float(n);
        const double R = std::cbrt(3.0 * V / (4.0 * std::numbers::pi));
        const double h = sim.supportRadius();
        double pin = 0, pout = 0, rms = 0;
        int nin = 0, nout = 0;
        for (std::size_t i = 0; i < P.count; ++i) {
            const double d = length(P.position[i] - c);
            if (P.phase[i] == sph::kAir) {
                rms += d * d;
                if (d < R - h) pin += P.pressure[i], ++nin;
            } else {
                maxSpeed = std::max(maxSpeed, double(length(P.velocity[i])));
                if (d > R + h && d < R + 2 * h) pout += P.pressure[i], ++nout;
            }
        }
        if (nin == 0 || nout == 0) return;
        jump += pin / nin - pout / nout;
        radius += R;
        // A uniform ball's rms radius is sqrt(3/5) R.
        shape = std::max(shape, std::abs(std::sqrt(rms / double(n) / 0.6) / R - 1));
        ++samples;
    }
};

}  // namespace

std::vector<CaseSpec> laplaceRuns(const SweepOptions& o) {
    const CaseSpec base{.scene = "laplace",
                        .sceneFile = validationScene(o, "resting_bubble.json"),
                        .duration = o.quick ? 0.3 : 0.4,
                        .wallLimit = o.quick ? 60.0 : 400.0};
    if (o.quick) return expandRuns(base, {{"dfsph", {0.01}, {1}}});  // R = 3.5 spacings, 3,375 particles
    return expandRuns(base, {{"dfsph", {0.0125, 0.01, 0.0075, 0.005}, {1}},  // R = 2.8 to 7 spacings
                             {"dfsph", {0.0075}, {0.5, 2.0}}});
}


CsvTable laplaceTable() {
    return CsvTable({"solver", "spacing", "dt_factor", "particles", "radius", "radius_spacings", "jump", "laplace",
                     "ratio", "shape", "max_liquid_speed", "samples", "verdict"});
}

void runLaplaceValidation(const SweepOptions& o, std::vector<ValidationMetric>& metrics, CsvTable& table) {
    for (const CaseSpec& spec : laplaceRuns(o)) {
        if (!solverWanted(o, spec.solver)) continue;
        JumpAverage avg;
        const StepObserver observe = [&](const sph::Simulation& sim) {
            if (sim.time() >= 0.5 * spec.duration) avg.add(sim);
        };
        const CaseResult r = runCase(spec, observe);
        if (o.log) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "  laplace      dfsph  s=%.4g f=%.3g: %zu particles, %llu steps, %.3g s wall/s sim, jump %.4g Pa / %.4g Pa, %s",
                          spec.spacing, spec.dtFactor, r.particles, static_cast<unsigned long long>(r.steps),
                          r.costPerSimSecond, avg.samples ? avg.jump / avg.samples : NAN,
                          avg.samples ? 2 * kSigma * avg.samples / avg.radius : NAN, r.reason.c_str());
            o.log(buf);
        }
        const bool ok = r.verdict == Verdict::Stable && avg.samples > 0;
        const double R = ok ? avg.radius / avg.samples : NAN;
        const double jump = ok ? avg.jump / avg.samples : NAN;
        const double laplace = 2 * kSigma / R;
        metrics.push_back({"laplace", "jump_error", "Laplace: p_in - p_out = 2 sigma / R", r,
                           ok ? std::abs(jump / laplace - 1) : NAN});
        table.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), R, R / spec.spacing, jump, laplace,
                      jump / laplace, ok ? avg.shape : NAN, ok ? avg.maxSpeed : NAN, double(avg.samples),
                      std::string(verdictName(r.verdict))});
    }
}

}  // namespace mn::bench
