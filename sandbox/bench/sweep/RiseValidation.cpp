// Validation case "rise": a resolved bubble against the spherical-cap terminal speed
// (RiseValidation.h). Runs through CaseRunner (the modules' own scene readers and
// stepping) with a step observer that records the air's centroid.
#include "RiseValidation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

#include "Pareto.h"
#include "Sections.h"
#include "ValidationCases.h"
#include "minnaert/sph/Simulation.h"

namespace mn::bench {

double capBubbleSpeed(double de, double g) { return de > 0 && g > 0 ? 0.711 * std::sqrt(g * de) : NAN; }

double collinsWallFactor(double de, double D) {
    if (!(de > 0) || !(D > 0)) return NAN;
    const double lambda = de / D;
    if (lambda < 0.125) return 1.0;
    return lambda <= 0.6 ? 1.13 * std::exp(-lambda) : NAN;
}

RiseMeasurement measureRise(const CaseSpec& spec) {
    RiseMeasurement m;
    double y0 = NAN, v0 = NAN;
    const StepObserver observe = [&](const sph::Simulation& simc) {
        auto& sim = const_cast<sph::Simulation&>(simc);  // reads a column; changes nothing
        const sph::ParticleView P = sim.view();
        const float* vol = sim.table().hasColumn("air.volume") ? sim.table().column<float>("air.volume").data() : nullptr;
        const float floorY = sim.config().container.position.y;
        double V = 0, cx = 0, cy = 0, cz = 0, vy = 0;
        float top = -INFINITY;
        std::size_t n = 0;
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] == sph::kLiquid) {
                top = std::max(top, P.position[i].y);
                continue;
            }
            const double w = vol ? double(vol[i]) : 1.0;
            V += w;
            cx += w * P.position[i].x, cy += w * P.position[i].y, cz += w * P.position[i].z;
            vy += w * P.velocity[i].y;
            ++n;
        }
        if (!(V > 0)) return;
        cx /= V, cy /= V, cz /= V, vy /= V;
        double sv = 0, sh = 0;  // vertical and horizontal second moments
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] == sph::kLiquid) continue;
            const double w = vol ? double(vol[i]) : 1.0;
            const double dx = P.position[i].x - cx, dy = P.position[i].y - cy, dz = P.position[i].z - cz;
            sv += w * dy * dy;
            sh += w * 0.5 * (dx * dx + dz * dz);
        }
        if (std::isnan(y0)) {
            y0 = cy - floorY;
            v0 = V;
            m.airParticles = n;
            m.surface = double(top) + 0.5 * double(sim.config().spacing) - floorY;
            const Vec3f size = sim.config().container.size;
            m.tankDiameter = 2.0 * double(size.x) * double(size.z) / double(size.x + size.z);  // 4 A / P
            m.equivalentDiameter = 2.0 * std::cbrt(3.0 * v0 / (4.0 * std::numbers::pi));
            m.windowLow = y0 + 2.0 * m.equivalentDiameter;
            m.windowHigh = m.surface - 1.5 * m.equivalentDiameter;
        }
        m.track.push_back({sim.time(), cy - floorY, vy, V, sh > 0 ? std::sqrt(sv / sh) : NAN});
    };
    // Done once the centroid has crossed the window's top.
    const auto done = [&] { return !m.track.empty() && m.track.back().height >= m.windowHigh; };
    m.run = runCase(spec, observe, done);
    if (m.track.empty() || !(v0 > 0)) return m;
    m.speedInfinite = capBubbleSpeed(m.equivalentDiameter);
    m.wallFactor = collinsWallFactor(m.equivalentDiameter, m.tankDiameter);
    m.speedReference = m.speedInfinite * m.wallFactor;
    // Least-squares slope of height against time within the window, only when the
    // centroid crossed the whole window (the first crossing of its top ends it).
    double n = 0, st = 0, sy = 0, stt = 0, sty = 0, aspect = 0;
    bool crossed = false;
    for (const RiseSample& s : m.track) {
        if (s.height >= m.windowHigh) {
            crossed = true;
            m.volumeKept = s.volume / v0;
            break;
        }
        if (s.height < m.windowLow) continue;
        n += 1, st += s.time, sy += s.height, stt += s.time * s.time, sty += s.time * s.height;
        aspect += s.aspect;
    }
    const double d = n * stt - st * st;
    if (crossed && n >= 5 && d > 0 && m.run.verdict == Verdict::Stable) {
        m.speed = (n * sty - st * sy) / d;
        m.windowSamples = int(n);
        m.aspect = aspect / n;
    }
    return m;
}

// The 6 cm bubble 3 to 7 spacings across (7k to 97k particles).
std::vector<CaseSpec> riseRuns(const SweepOptions& o) {
    const CaseSpec base{.scene = "rise",
                        .sceneFile = validationScene(o, "rising_bubble.json"),
                        .duration = 1.5,  // ends when the bubble has crossed the window
                        .wallLimit = o.quick ? 120.0 : 900.0};
    if (o.quick) return expandRuns(base, {{"dfsph", {0.0158}, {1}}});
    return expandRuns(base, {{"dfsph", {0.02, 0.0158, 0.0126, 0.01, 0.0084}, {1}},
                             {"dfsph", {0.0126}, {0.5, 2}},
                             {"wcsph", {0.02, 0.0158}, {1}}});
}


void runRiseValidation(const SweepOptions& o, ValidationTables& T) {
    T.rise = CsvTable({"solver", "spacing", "dt_factor", "particles", "air_particles", "d_e", "d_e_over_spacing",
                       "tank_diameter", "eotvos", "u_inf", "wall_factor", "u_ref", "u", "u_over_u_ref",
                       "u_over_u_inf", "error", "window_low", "window_high", "window_steps", "volume_kept", "aspect",
                       "cost_2t", "pareto", "verdict", "reason", "is_default", "reference"});
    T.riseTrack = CsvTable({"solver", "spacing", "dt_factor", "t", "height", "speed", "volume", "aspect"});
    const char* reference =
        "0.711 sqrt(g d_e) (Davies & Taylor 1950; Clift, Grace & Weber 1978 eq. 8-10) x 1.13 exp(-d_e / D) "
        "(Collins 1967)";
    std::vector<RiseMeasurement> done;
    for (const CaseSpec& spec : riseRuns(o)) {
        if (!solverWanted(o, spec.solver)) continue;
        done.push_back(measureRise(spec));
        const RiseMeasurement& m = done.back();
        const CaseResult& r = m.run;
        const double ratio = m.ratio();
        if (o.log) {
            char buf[320];
            std::snprintf(buf, sizeof buf,
                          "  rise %-6s s=%.4g f=%.3g: %zu particles, bubble %zu air particles, d_e %.3g cm "
                          "(%.2g spacings): U %.3g m/s, U_ref %.3g (U_inf %.3g x wall %.3g): %.3g of U_ref; volume "
                          "kept %.3g, aspect %.2g; %.3g s wall/s sim, %s",
                          spec.solver.c_str(), spec.spacing, spec.dtFactor, r.particles, m.airParticles,
                          100 * m.equivalentDiameter, m.equivalentDiameter / spec.spacing, m.speed,
                          m.speedReference, m.speedInfinite, m.wallFactor, ratio, m.volumeKept, m.aspect,
                          r.costPerSimSecond, r.reason.c_str());
            o.log(buf);
        }
    }
    // Pareto front of |U / U_ref - 1| against cost, over the runs that measured a speed.
    std::vector<CostError> pts;
    for (const RiseMeasurement& m : done)
        pts.push_back({m.run.verdict == Verdict::Stable ? m.run.costPerSimSecond : NAN, std::abs(m.ratio() - 1)});
    const std::vector<bool> front = paretoMask(pts);
    for (std::size_t k = 0; k < done.size(); ++k) {
        const RiseMeasurement& m = done[k];
        const CaseResult& r = m.run;
        const CaseSpec& spec = r.spec;
        const bool ok = r.verdict == Verdict::Stable;
        const double ratio = m.ratio();
        const double sigma = 0.0728;  // water-air, the scene's default (air.surfaceTension)
        const double eo = kLiquidRestDensity * 9.81 * m.equivalentDiameter * m.equivalentDiameter / sigma;
        const bool isDefault = spec.solver == kDefaultSolver && spec.dtFactor == kDefaultDtFactor;
        T.rise.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), double(m.airParticles),
                       m.equivalentDiameter, m.equivalentDiameter / spec.spacing, m.tankDiameter, eo,
                       m.speedInfinite, m.wallFactor, m.speedReference, m.speed, ratio, m.speed / m.speedInfinite,
                       std::abs(ratio - 1), m.windowLow, m.windowHigh, double(m.windowSamples), m.volumeKept,
                       m.aspect, ok ? r.costPerSimSecond : NAN, front[k] ? 1.0 : 0.0,
                       std::string(verdictName(r.verdict)),
                       std::isfinite(m.speed) || !ok ? r.reason : std::string("the bubble did not cross the window"),
                       isDefault ? 1.0 : 0.0, std::string(reference)});
        double next = 0;
        for (const RiseSample& s : m.track)
            if (s.time >= next - 1e-9) {
                T.riseTrack.addRow({spec.solver, spec.spacing, spec.dtFactor, s.time, s.height, s.speed, s.volume,
                                    s.aspect});
                next = s.time + 0.01;
            }
    }
    // Convergence order in the spacing per solver and factor: the least-squares slope of
    // log |U / U_ref - 1| against log spacing (3 spacings or more).
    T.riseOrder = CsvTable({"case", "metric", "solver", "dt_factor", "order", "points", "spacing_min", "spacing_max"});
    std::map<std::pair<std::string, double>, std::vector<std::pair<double, double>>> series;
    for (const RiseMeasurement& m : done)
        if (m.run.verdict == Verdict::Stable && std::abs(m.ratio() - 1) > 0)
            series[{m.run.spec.solver, m.run.spec.dtFactor}].push_back({m.run.spec.spacing, std::abs(m.ratio() - 1)});
    for (const auto& [key, se] : series) {
        double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, smin = INFINITY, smax = 0;
        for (const auto& [sp, e] : se) {
            const double x = std::log(sp), y = std::log(e);
            n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
            smin = std::min(smin, sp), smax = std::max(smax, sp);
        }
        const double d = n * sxx - sx * sx;
        if (n < 3 || !(d > 0)) continue;
        T.riseOrder.addRow({std::string("rise"), std::string("rise_speed_error"), key.first, key.second,
                            (n * sxy - sx * sy) / d, n, smin, smax});
    }
}

}  // namespace mn::bench
