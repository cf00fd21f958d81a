// Stability map: solver x time-step factor x liquid/air density ratio on two cases,
// classified by StabilityClassifier from every step's diagnostics:
//   bubble  the rising bubble: NaN, escape, runaway energy, a collapsed step
//   rest    a pool nobody disturbs, with a ball of trapped air that rises and leaves
//           (Scenes.h): the same checks, and "restless" when the liquid does not calm
//           after kRestSettleTime (largest liquid speed above 5 cm/s, or its kinetic
//           energy not decaying; the two-phase rest bound)
#include <cstdio>

#include "CaseRunner.h"
#include "Sections.h"
#include "minnaert/sph/PressureSolver.h"

namespace mn::bench {

CsvTable runStabilityMap(const SweepOptions& o) {
    CsvTable t({"scene", "solver", "dt_factor", "density_ratio", "spacing", "verdict", "stable", "reason", "steps",
                "simulated_s", "mean_dt", "cost_2t", "calm_max_speed", "air_end", "is_default"});
    const std::vector<std::string> solvers = o.solvers.empty() ? sph::pressureSolverNames() : o.solvers;
    const std::vector<double> factors = o.quick ? std::vector<double>{1, 8} : std::vector<double>{0.5, 1, 2, 4, 8};
    const double realRatio = kLiquidRestDensity / kAirRestDensity;
    const std::vector<double> ratios =
        o.quick ? std::vector<double>{1, realRatio} : std::vector<double>{1, 10, 100, realRatio, 1000};
    for (const char* scene : {"bubble", "rest"})
        for (const std::string& solver : solvers)
            for (double f : factors)
                for (double ratio : ratios) {
                    CaseSpec s;
                    s.scene = scene;
                    s.solver = solver;
                    s.dtFactor = f;
                    s.densityRatio = ratio;
                    s.threads = 2;
                    if (s.scene == "rest") {
                        s.spacing = 0.01;  // 8 layers deep, the air 1.5 spacings in radius
                        s.duration = kRestDuration;
                        s.settleTime = kRestSettleTime;
                        s.wallLimit = o.quick ? 60 : 300;
                    } else {
                        s.spacing = o.quick ? 0.02 : 0.01;
                        s.duration = o.quick ? 0.05 : 0.2;
                        s.wallLimit = o.quick ? 10 : 30;
                    }
                    const CaseResult r = runCase(s);
                    const bool isDefault = solver == kDefaultSolver && f == kDefaultDtFactor && ratio == realRatio;
                    t.addRow({s.scene, solver, f, ratio, s.spacing, std::string(verdictName(r.verdict)),
                              r.verdict == Verdict::Stable ? 1.0 : 0.0, r.reason, double(r.steps), r.simulatedSeconds,
                              r.meanDt, r.costPerSimSecond, r.calmMaxSpeed, double(r.air), isDefault ? 1.0 : 0.0});
                    if (o.log) {
                        char buf[240];
                        std::snprintf(buf, sizeof buf, "  stability %-6s %-6s f=%-4g ratio=%-6.4g %s", scene,
                                      solver.c_str(), f, ratio, r.reason.c_str());
                        o.log(buf);
                    }
                }
    return t;
}

}  // namespace mn::bench
