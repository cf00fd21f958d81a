// Validation against published references: each case a scene file of
// scenes/validation/, swept over solver x spacing x time-step factor, its error
// measured against an analytic result or experimental data, and its cost.
//   hydrostatic  hydrostatic_tank.json: pressure against rho0 g d and the density
//                error; convergence order in the spacing
//   dambreak     dam_break_koshizuka_oka.json: surge front Z/a against
//                T = t sqrt(2 g / a), against the experiments of Koshizuka & Oka
//                (1996) and Martin & Moyce (1952)
//   laplace      resting_bubble.json: a resting bubble's pressure jump against 2 sigma / R
//                (LaplaceValidation.cpp)
//   drop         oscillating_drop.json: an l = 2 drop's period against Rayleigh's, its
//                decay against Lamb's (DropValidation.cpp)
//   rise         rising_bubble.json: a resolved bubble's terminal speed against
//                0.711 sqrt(g d_e) with Collins' wall factor (RiseValidation.cpp)
//   impact       drop impacts in Froude-Weber space against Oguz & Prosperetti's
//                regular-entrainment band (ImpactValidation.cpp)
//   anchor       scenes/dam_break_reference.json (the reference SPH library's own
//                scene): cost and density error beside that library's figures
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "CaseRunner.h"
#include "Pareto.h"
#include "Sections.h"
#include "ValidationCases.h"
#include "minnaert/sph/Simulation.h"

namespace mn::bench {

namespace {

// Surge front of a collapsing column of width a and height 2a (n^2 = 2), Z = z/a
// against T = t sqrt(2 g / a); values read off the papers' figures as digitised
// in PySPH's examples/db_exp_data.py (pypr/pysph).
struct Series {
    const char* name;
    const char* source;
    std::vector<std::pair<double, double>> points;  // (T, Z)
};
const std::vector<Series>& frontExperiments() {
    static const std::vector<Series> s{
        {"koshizuka_oka_1996", "Koshizuka & Oka 1996, Nucl. Sci. Eng. 123, 421 (experiment, a = 0.146 m)",
         {{0.0, 1.000}, {0.381, 1.111}, {0.769, 1.252}, {1.153, 1.505}, {1.537, 1.892}, {1.935, 2.241},
          {2.323, 2.615}, {2.719, 3.003}, {3.096, 3.624}}},
        {"martin_moyce_1952_a1.125in", "Martin & Moyce 1952, Phil. Trans. R. Soc. A 244, 312, fig. 3 (a = 1.125 in)",
         {{0.849, 1.245}, {1.212, 1.443}, {1.602, 1.884}, {2.283, 2.689}, {2.950, 3.728}}},
        {"martin_moyce_1952_a2.25in", "Martin & Moyce 1952, Phil. Trans. R. Soc. A 244, 312, fig. 3 (a = 2.25 in)",
         {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}}},
    };
    return s;
}

// Linear interpolation of (x, y) pairs sorted by x; NaN outside [x0, xn].
double interpolate(const std::vector<std::pair<double, double>>& p, double x) {
    if (p.empty() || x < p.front().first || x > p.back().first) return NAN;
    for (std::size_t i = 1; i < p.size(); ++i)
        if (x <= p[i].first) {
            const double u = (x - p[i - 1].first) / (p[i].first - p[i - 1].first);
            return p[i - 1].second + u * (p[i].second - p[i - 1].second);
        }
    return p.back().second;
}

// The reference library's figures for its dam break on this machine kind
// (SPlisHSPlasH DamBreakModel at 59,319 particles, DFSPH, 2 threads; the
// project's shared/anchors.csv, docs/VALIDATION.md "The reference library's dam break").
constexpr double kAnchorParticles = 59319;
constexpr double kAnchorCost = 41.0;              // wall s per simulated s
constexpr double kAnchorDensityError = 0.045e-2;  // average over all steps (fraction)

// --scenes hydrostatic,dambreak,laplace,drop,anchor,voices,rise,impact picks validation cases (empty: all).
bool wantedCase(const SweepOptions& o, const char* name) {
    return o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), name) != o.scenes.end();
}

void say(const SweepOptions& o, const std::string& s) {
    if (o.log) o.log(s);
}

std::string describe(const CaseResult& r) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "  %-12s %-6s s=%.4g f=%.3g: %zu particles, %llu steps, %.3g + %.3g iterations a step, %.3g s wall/s sim, %s",
                  r.spec.scene.c_str(), r.spec.solver.c_str(), r.spec.spacing, r.spec.dtFactor, r.particles,
                  static_cast<unsigned long long>(r.steps), r.meanDivergenceIterations, r.meanSolverIterations,
                  r.costPerSimSecond, r.reason.c_str());
    return buf;
}

using Metric = ValidationMetric;

// Least-squares slope of log(error) against log(spacing): the convergence order.
double order(const std::vector<std::pair<double, double>>& se) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [s, e] : se) {
        if (!(e > 0) || !std::isfinite(e)) continue;
        const double x = std::log(s), y = std::log(e);
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double d = n * sxx - sx * sx;
    return n >= 3 && d > 0 ? (n * sxy - sx * sy) / d : NAN;
}

}  // namespace

std::vector<CaseSpec> expandRuns(const CaseSpec& base, const std::vector<RunGroup>& groups) {
    std::vector<CaseSpec> runs;
    for (const RunGroup& g : groups)
        for (double s : g.spacings)
            for (double f : g.factors) {
                CaseSpec c = base;
                c.solver = g.solver;
                c.spacing = s;
                c.dtFactor = f;
                runs.push_back(std::move(c));
            }
    return runs;
}

std::vector<double> spacingsOver(double length, const std::vector<double>& counts) {
    std::vector<double> s;
    for (double n : counts) s.push_back(length / n);
    return s;
}

bool solverWanted(const SweepOptions& o, const std::string& solver) {
    return o.solvers.empty() || std::find(o.solvers.begin(), o.solvers.end(), solver) != o.solvers.end();
}

std::string validationScene(const SweepOptions& o, const std::string& file) {
    return o.sceneDir + "/validation/" + file;
}

std::vector<CaseSpec> hydrostaticRuns(const SweepOptions& o) {
    const CaseSpec base{.scene = "hydrostatic",
                        .sceneFile = validationScene(o, "hydrostatic_tank.json"),
                        .hydrostatic = true,
                        .duration = o.quick ? 0.2 : 0.4,
                        .wallLimit = o.quick ? 60.0 : 400.0};
    if (o.quick) return expandRuns(base, {{"dfsph", {0.02, 0.0125}, {1, 2}}, {"wcsph", {0.02, 0.0125}, {1, 2}}});
    // 0.1 m deep: 5 to 30 layers (125 to 27k particles). At the default step
    // (4 ms at rest) DFSPH's tank stops settling from 5 mm down, so the finer
    // spacings run at factor 0.25, where it converges.
    return expandRuns(base, {{"dfsph", {0.02, 0.01, 0.1 / 15, 0.005}, {0.5, 1, 2}},
                             {"dfsph", {0.01, 0.1 / 15, 0.005, 0.1 / 30}, {0.25}},
                             {"wcsph", {0.02, 0.01, 0.1 / 15, 0.005}, {0.5, 1, 2}}});
}

constexpr double kColumnWidth = 0.146;  // a [m], dam_break_koshizuka_oka.json

std::vector<CaseSpec> damBreakRuns(const SweepOptions& o) {
    const CaseSpec base{.scene = "dambreak_ko",
                        .sceneFile = validationScene(o, "dam_break_koshizuka_oka.json"),
                        .duration = 0.27,  // T = 3.13
                        .wallLimit = o.quick ? 60.0 : 400.0};
    // n particles across the column, n / 2 across the channel.
    const auto across = [](std::vector<double> n) { return spacingsOver(kColumnWidth, n); };
    if (o.quick) return expandRuns(base, {{"dfsph", across({10}), {1}}, {"wcsph", across({10}), {1}}});
    return expandRuns(base, {{"dfsph", across({10, 14, 20}), {0.5, 1, 2}},
                             {"dfsph", across({28, 46}), {1}},
                             {"wcsph", across({10, 14, 20}), {0.5, 1, 2}},
                             {"wcsph", across({28}), {1}}});
}

std::vector<std::pair<std::string, std::vector<CaseSpec>>> validationRunLists(const SweepOptions& o) {
    std::vector<std::pair<std::string, std::vector<CaseSpec>>> lists;
    const std::pair<const char*, std::vector<CaseSpec> (*)(const SweepOptions&)> cases[] = {
        {"hydrostatic", hydrostaticRuns}, {"dambreak", damBreakRuns}, {"laplace", laplaceRuns},
        {"drop", dropRuns},               {"rise", riseRuns}};
    for (const auto& [name, runs] : cases)
        if (wantedCase(o, name)) lists.emplace_back(name, runs(o));
    return lists;
}

ValidationTables runValidation(const SweepOptions& o) {
    ValidationTables T;
    T.runs = CsvTable({"case", "metric", "solver", "spacing", "dt_factor", "particles", "steps", "verdict", "error",
                       "cost_2t", "us_per_particle_step", "solver_iterations", "divergence_iterations", "pareto",
                       "is_default", "reference", "reason"});
    T.profile = CsvTable({"solver", "spacing", "dt_factor", "particles", "depth", "pressure", "rho_g_depth"});
    T.front = CsvTable({"solver", "spacing", "dt_factor", "particles", "T", "Z"});
    T.reference = CsvTable({"series", "T", "Z", "source"});
    T.order = CsvTable({"case", "metric", "solver", "dt_factor", "order", "points", "spacing_min", "spacing_max"});
    T.anchor = CsvTable({"code", "case", "particles", "cost_2t", "avg_density_error", "source"});
    T.laplace = laplaceTable();
    T.drop = dropTable();
    T.dropSeries = dropSeriesTable();
    if (wantedCase(o, "dambreak"))
        for (const Series& s : frontExperiments())
            for (const auto& [t, z] : s.points) T.reference.addRow({std::string(s.name), t, z, std::string(s.source)});

    std::vector<Metric> metrics;
    const char* hydroRef = "hydrostatics: p = rho0 g d";
    const char* densityRef = "incompressibility: rho = rho0";
    say(o, "validation: hydrostatic tank");
    for (const CaseSpec& spec : hydrostaticRuns(o)) {
        if (!solverWanted(o, spec.solver) || !wantedCase(o, "hydrostatic")) continue;
        const CaseResult r = runCase(spec);
        say(o, describe(r));
        const bool ok = r.verdict == Verdict::Stable;
        metrics.push_back({"hydrostatic", "pressure_error", hydroRef, r, ok ? r.hydroError : NAN});
        for (const auto& [d, p] : r.hydroProfile)
            T.profile.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), d, p, kLiquidRestDensity * 9.81 * d});
        metrics.push_back({"hydrostatic", "density_error", densityRef, r, ok ? r.avgDensityError : NAN});
    }

    say(o, "validation: dam break (Koshizuka & Oka)");
    const double g = 9.81;
    const double tScale = std::sqrt(2 * g / kColumnWidth);  // T = t sqrt(2 g / a)
    const Series& ko = frontExperiments()[0];
    for (const CaseSpec& spec : damBreakRuns(o)) {
        if (!solverWanted(o, spec.solver) || !wantedCase(o, "dambreak")) continue;
        std::vector<std::pair<double, double>> front;  // (T, Z)
        const StepObserver observe = [&](const sph::Simulation& sim) {
            const sph::ParticleView P = sim.view();
            const float left = sim.config().container.position.x - 0.5f * sim.config().container.size.x;
            float xmax = -INFINITY;
            for (std::size_t i = 0; i < P.count; ++i)
                if (P.phase[i] == sph::kLiquid && std::isfinite(P.position[i].x)) xmax = std::max(xmax, P.position[i].x);
            // the liquid's extent reaches half a spacing past the last particle centre
            front.push_back({sim.time() * tScale, (double(xmax) + 0.5 * spec.spacing - left) / kColumnWidth});
        };
        const CaseResult r = runCase(spec, observe);
        say(o, describe(r));
        const bool ok = r.verdict == Verdict::Stable;
        front.insert(front.begin(), {0.0, 1.0});
        // Error against Koshizuka & Oka: RMS of Z - Z_exp over their points after
        // the release; excess over the experiments' scatter: mean distance of Z
        // outside [min, max] of the three series at each of those times; bias:
        // mean Z - Z_exp (positive: the simulated front runs ahead).
        double sq = 0, excess = 0, bias = 0;
        int n = 0;
        for (const auto& [t, z] : ko.points) {
            if (t <= 0) continue;
            const double zs = interpolate(front, t);
            if (!std::isfinite(zs)) continue;
            double lo = INFINITY, hi = -INFINITY;
            for (const Series& s : frontExperiments()) {
                const double ze = interpolate(s.points, t);
                if (std::isfinite(ze)) lo = std::min(lo, ze), hi = std::max(hi, ze);
            }
            sq += (zs - z) * (zs - z);
            bias += zs - z;
            excess += std::max({0.0, zs - hi, lo - zs});
            ++n;
        }
        const bool full = ok && n == int(ko.points.size()) - 1;
        metrics.push_back({"dambreak", "front_rms_vs_ko", ko.source, r, full ? std::sqrt(sq / n) : NAN});
        metrics.push_back({"dambreak", "front_outside_scatter", "Koshizuka & Oka 1996; Martin & Moyce 1952 (n^2 = 2)",
                           r, full ? excess / n : NAN});
        metrics.push_back({"dambreak", "front_bias_vs_ko", ko.source, r, full ? bias / n : NAN});
        metrics.push_back({"dambreak", "density_error", densityRef, r, ok ? r.avgDensityError : NAN});
        // The front every 0.05 in T, for the chart.
        double next = 0;
        for (const auto& [t, z] : front)
            if (t >= next - 1e-9) {
                T.front.addRow({spec.solver, spec.spacing, spec.dtFactor, double(r.particles), t, z});
                next = t + 0.05;
            }
    }

    if (wantedCase(o, "laplace")) {
        say(o, "validation: resting bubble (Laplace)");
        runLaplaceValidation(o, metrics, T.laplace);
    }
    if (wantedCase(o, "drop")) {
        say(o, "validation: oscillating drop (Rayleigh, Lamb)");
        runDropValidation(o, metrics, T.drop, T.dropSeries);
    }

    // The reference library's own scene at its particle count, 1 simulated second.
    if (!o.quick && solverWanted(o, "dfsph") && wantedCase(o, "anchor")) {
        say(o, "validation: the reference library's dam break");
        CaseSpec spec;
        spec.scene = "dam_break_reference";
        spec.sceneFile = o.sceneDir + "/dam_break_reference.json";
        spec.solver = "dfsph";
        spec.spacing = 0.025641;  // that scene's own
        spec.duration = 1.0;
        spec.wallLimit = 600;
        const CaseResult r = runCase(spec);
        say(o, describe(r));
        T.anchor.addRow({std::string("minnaert"), std::string("dam_break_reference DFSPH 1 s"), double(r.particles),
                         r.verdict == Verdict::Stable ? r.costPerSimSecond : NAN, r.avgDensityError,
                         std::string("bench_sweep --only validation")});
        T.anchor.addRow({std::string("SPlisHSPlasH"), std::string("dam_break_59k DFSPH 1 s"), kAnchorParticles,
                         kAnchorCost, kAnchorDensityError,
                         std::string("shared/anchors.csv (median of 3 quiet runs on this machine kind)")});
    }

    if (wantedCase(o, "voices")) {
        say(o, "validation: bubble voices (Minnaert, Devin 1959, glide)");
        T.voices = runVoiceValidation(o);
    }

    if (wantedCase(o, "rise")) runRiseValidation(o, T);  // RiseValidation.cpp: its own tables
    if (wantedCase(o, "impact")) {
        say(o, "validation: drop impacts against Oguz & Prosperetti's band");
        T.impact = runImpactValidation(o);
    }

    // Long table with the Pareto front per case and metric (signed bias: no front).
    std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < metrics.size(); ++i) groups[{metrics[i].caseName, metrics[i].metric}].push_back(i);
    std::vector<bool> onFront(metrics.size(), false);
    for (const auto& [key, idx] : groups) {
        if (key.second == "front_bias_vs_ko") continue;
        std::vector<CostError> pts;
        for (std::size_t i : idx) pts.push_back({metrics[i].run.costPerSimSecond, metrics[i].error});
        const std::vector<bool> mask = paretoMask(pts);
        for (std::size_t k = 0; k < idx.size(); ++k) onFront[idx[k]] = mask[k];
    }
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        const Metric& m = metrics[i];
        const CaseResult& r = m.run;
        const bool isDefault = r.spec.solver == kDefaultSolver && r.spec.dtFactor == kDefaultDtFactor;
        const bool ok = r.verdict == Verdict::Stable;
        T.runs.addRow({m.caseName, m.metric, r.spec.solver, r.spec.spacing, r.spec.dtFactor, double(r.particles),
                       double(r.steps), std::string(verdictName(r.verdict)), m.error, ok ? r.costPerSimSecond : NAN,
                       r.usPerParticleStep, r.meanSolverIterations, r.meanDivergenceIterations, onFront[i] ? 1.0 : 0.0,
                       isDefault ? 1.0 : 0.0, m.reference, r.reason});
    }
    // Convergence order in the spacing per case, metric, solver and factor (3 spacings or more).
    std::map<std::tuple<std::string, std::string, std::string, double>, std::vector<std::pair<double, double>>> series;
    for (const Metric& m : metrics)
        if (m.metric != "front_bias_vs_ko")
            series[{m.caseName, m.metric, m.run.spec.solver, m.run.spec.dtFactor}].push_back({m.run.spec.spacing, m.error});
    for (const auto& [key, se] : series) {
        if (se.size() < 3) continue;
        double smin = INFINITY, smax = 0;
        int n = 0;
        for (const auto& [s, e] : se)
            if (e > 0 && std::isfinite(e)) smin = std::min(smin, s), smax = std::max(smax, s), ++n;
        T.order.addRow({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), order(se), double(n),
                        n ? smin : NAN, n ? smax : NAN});
    }
    return T;
}

}  // namespace mn::bench
