// Validation case "drop": scenes/validation/oscillating_drop.json, a drop of water-like liquid
// (R = 5 cm, sigma = 5 N/m, mu = 0.5 Pa s) in zero gravity with no air around it (the
// colour-field tension of its free surface, liquid.surfaceTension), started in its l = 2
// mode by the potential flow v = A (-x, 2 y, -z) about its centre (phi = A (2 y^2 - x^2 -
// z^2) / 2, div v = 0), pole displacement amplitude 2 A R / omega = R / 10.
// References: Rayleigh's frequency omega^2 = l (l - 1) (l + 2) sigma / (rho R^3) = 8 sigma /
// (rho R^3) for l = 2 (Rayleigh 1879; Lamb 1932, sec. 275), and Lamb's viscous decay of the
// amplitude gamma = (l - 1) (2 l + 1) nu / R^2 = 5 nu / R^2 (Lamb 1932, sec. 355; weak
// damping, gamma << omega). R is the drop's volume radius (N V0).
// Measured: the elongation e = (I_yy - (I_xx + I_zz) / 2) / (I_xx + I_yy + I_zz) of the
// second moments about the centroid, every 1/200 s, fitted by C + exp(-gamma t) (a cos
// omega t + b sin omega t) (OscillationFit.h). Errors |T / T_Rayleigh - 1| and
// |gamma / gamma_Lamb - 1|. DFSPH only: at zero gravity the weakly compressible solvers'
// default speed of sound (10 sqrt(2 g H)) is zero.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "OscillationFit.h"
#include "ValidationCases.h"
#include "minnaert/sph/Simulation.h"

namespace mn::bench {

namespace {

// oscillating_drop.json
constexpr double kSigma = 5.0, kRho = 998.2, kMu = 0.5, kRadius = 0.05;
constexpr double kSampleEvery = 1.0 / 200;

double rayleighOmega(double R) { return std::sqrt(8 * kSigma / (kRho * R * R * R)); }
double lambDecay(double R) { return 5 * (kMu / kRho) / (R * R); }

Vec3f liquidCentroid(const sph::ParticleView& P) {
    Vec3f c{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.count; ++i)
        if (P.phase[i] == sph::kLiquid) c += P.position[i], ++n;
    return n ? c / float(n) : c;
}

double elongation(const sph::ParticleView& P) {
    const Vec3f c = liquidCentroid(P);
    double xx = 0, yy = 0, zz = 0;
    for (std::size_t i = 0; i < P.count; ++i) {
        if (P.phase[i] != sph::kLiquid) continue;
        const Vec3f d = P.position[i] - c;
        xx += double(d.x) * d.x, yy += double(d.y) * d.y, zz += double(d.z) * d.z;
    }
    const double sum = xx + yy + zz;
    return sum > 0 ? (yy - 0.5 * (xx + zz)) / sum : NAN;
}

}  // namespace

std::vector<CaseSpec> dropRuns(const SweepOptions& o) {
    const CaseSpec base{.scene = "drop",
                        .sceneFile = validationScene(o, "oscillating_drop.json"),
                        .duration = o.quick ? 0.45 : 0.8,  // 1.3 and 2.3 Rayleigh periods
                        .wallLimit = o.quick ? 60.0 : 400.0};
    // n spacings in the radius
    if (o.quick) return expandRuns(base, {{"dfsph", spacingsOver(kRadius, {6}), {1}}});  // 900 particles
    return expandRuns(base, {{"dfsph", spacingsOver(kRadius, {5, 6, 8, 10, 13}), {1}},  // 500 to 9,200 particles
                             {"dfsph", spacingsOver(kRadius, {8}), {0.5, 2.0}}});
}


CsvTable dropTable() {
    return CsvTable({"solver", "spacing", "dt_factor", "particles", "radius", "radius_spacings", "period",
                     "period_rayleigh", "period_ratio", "decay", "decay_lamb", "decay_ratio", "amplitude", "fit_rms",
                     "verdict"});
}
CsvTable dropSeriesTable() { return CsvTable({"solver", "spacing", "dt_factor", "particles", "t", "elongation"}); }

void runDropValidation(const SweepOptions& o, std::vector<ValidationMetric>& metrics, CsvTable& table,
                       CsvTable& series) {
    for (const CaseSpec& spec : dropRuns(o)) {
        if (!solverWanted(o, spec.solver)) continue;
        std::vector<double> ts, es;
        double R = NAN, next = 0;
        const StartHook start = [&](sph::Simulation& sim) {
            const sph::ParticleView P = sim.view();
            std::size_t n = 0;
            for (std::size_t i = 0; i < P.count; ++i) n += P.phase[i] == sph::kLiquid;
            R = std::cbrt(3.0 * double(n) * spec.spacing * spec.spacing * spec.spacing / (4.0 * std::numbers::pi));
            const float A = float(0.05 * rayleighOmega(R));  // pole displacement R / 10
            const Vec3f c = liquidCentroid(P);
            for (std::size_t i = 0; i < P.count; ++i) {
                if (P.phase[i] != sph::kLiquid) continue;
                const Vec3f d = P.position[i] - c;
                P.velocity[i] = Vec3f{-d.x, 2 * d.y, -d.z} * A;
            }
            ts.push_back(0);
            es.push_back(elongation(P));
            next = kSampleEvery;
        };
        const StepObserver observe = [&](const sph::Simulation& sim) {
            if (sim.time() + 1e-9 < next) return;
            ts.push_back(sim.time());
            es.push_back(elongation(sim.view()));
            next += kSampleEvery;
        };
        const CaseResult r = runCase(spec, observe, {}, start);
        const bool ok = r.verdict == Verdict::Stable && ts.size() >= 8;
        const double wR = rayleighOmega(R), gL = lambDecay(R);
        OscillationFit fit;
        if (ok) fit = fitDampedOscillation(ts, es, wR, 20 * gL + 10);
        const double T = 2 * std::numbers::pi / fit.omega, TR = 2 * std::numbers::pi / wR;
        if (o.log) {
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "  drop         dfsph  s=%.4g f=%.3g: %zu particles, %llu steps, %.3g s wall/s sim, period %.4g s "
                          "(Rayleigh %.4g), decay %.3g 1/s (Lamb %.3g), %s",
                          spec.spacing, spec.dtFactor, r.particles, static_cast<unsigned long long>(r.steps),
                          r.costPerSimSecond, T, TR, fit.gamma, gL, r.reason.c_str());
            o.log(buf);
        }
        metrics.push_back({"drop", "period_error", "Rayleigh 1879: omega^2 = 8 sigma / (rho R^3)", r,
                           ok ? std::abs(T / TR - 1) : NAN});
        metrics.push_back({"drop", "decay_error", "Lamb 1932 sec. 355: gamma = 5 nu / R^2", r,
                           ok ? std::abs(fit.gamma / gL - 1) : NAN});
        table.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), R, R / spec.spacing, ok ? T : NAN,
                      TR, ok ? T / TR : NAN, ok ? fit.gamma : NAN, gL, ok ? fit.gamma / gL : NAN, fit.amplitude, fit.rms,
                      std::string(verdictName(r.verdict))});
        for (std::size_t k = 0; k < ts.size(); ++k)
            series.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), ts[k], es[k]});
    }
}

}  // namespace mn::bench
