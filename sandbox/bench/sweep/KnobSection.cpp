// What each knob saves: the drop-into-a-pool scene with everything on (air,
// bubble clustering + tracking, sub-grid bubbles, surface extraction), then one
// thing off or coarser at a time; cost on 2 threads and what it changes.
#include <cmath>
#include <cstdio>

#include "CaseRunner.h"
#include "Sections.h"
#include "minnaert/sph/PressureSolver.h"

namespace mn::bench {

CsvTable runKnobs(const SweepOptions& o) {
    CsvTable t({"configuration", "solver", "spacing", "dt_factor", "air", "bubbles", "subgrid", "surface", "particles",
                "verdict", "cost_2t", "saving_vs_full", "bubbles_ms_per_frame", "surface_ms_per_frame", "bubble_count",
                "mean_bubble_radius", "subgrid_spawned", "surface_triangles"});
    CaseSpec full;
    full.scene = "drop";
    full.solver = kDefaultSolver;
    full.spacing = o.quick ? 0.02 : 0.01;
    full.duration = o.quick ? 0.05 : 0.3;
    full.air = full.bubbles = full.subgrid = full.surface = true;
    struct Variant {
        std::string name;
        CaseSpec spec;
    };
    std::vector<Variant> variants;
    variants.push_back({"full (air, bubbles, sub-grid, surface)", full});
    CaseSpec v = full;
    v.surface = false;
    variants.push_back({"no surface extraction", v});
    v = full;
    v.subgrid = false;
    variants.push_back({"no sub-grid bubbles", v});
    v = full;
    v.subgrid = v.bubbles = false;
    variants.push_back({"no bubble clustering (nor sub-grid)", v});
    v = full;
    v.air = false;
    variants.push_back({"no air phase (liquid only)", v});
    v = full;
    v.air = v.bubbles = v.subgrid = v.surface = false;
    variants.push_back({"liquid only, nothing per frame", v});
    v = full;
    v.spacing = full.spacing * 4.0 / 3.0;
    variants.push_back({"coarser spacing (x4/3)", v});
    v = full;
    v.dtFactor = 2;
    variants.push_back({"time-step factor 2", v});
    v = full;
    v.solver = "wcsph";
    variants.push_back({"weakly compressible solver (wcsph)", v});
    // The default solver, unless the full scene is not stable with it: then the
    // first solver that is (the table's solver column says which).
    CaseResult first = runCase(full);
    for (const std::string& solver : sph::pressureSolverNames()) {
        if (first.verdict == Verdict::Stable) break;
        if (solver == full.solver) continue;
        CaseSpec alt = full;
        alt.solver = solver;
        CaseResult r = runCase(alt);
        if (r.verdict == Verdict::Stable) {
            first = r;
            for (Variant& var : variants)
                if (var.spec.solver == full.solver) var.spec.solver = solver;
            if (solver == "wcsph") {  // the last variant compares with the other solver
                variants.back().spec.solver = full.solver;
                variants.back().name = std::string("solver ") + full.solver + " (the default)";
            }
        }
    }
    double fullCost = NAN;
    for (std::size_t k = 0; k < variants.size(); ++k) {
        const Variant& var = variants[k];
        const CaseResult r = k == 0 ? first : runCase(var.spec);
        if (std::isnan(fullCost)) fullCost = r.costPerSimSecond;
        const double frames = std::max(1.0, std::round(r.simulatedSeconds / var.spec.frame));
        // A configuration that did not run to the end (unstable, or rejected by the modules,
        // e.g. dfsph with air) saves nothing: no cost, no saving.
        const bool ok = r.verdict == Verdict::Stable;
        const std::string verdict = r.reason.rfind("rejected", 0) == 0 ? "rejected" : verdictName(r.verdict);
        const double cost = ok ? r.costPerSimSecond : NAN;
        t.addRow({var.name, var.spec.solver, var.spec.spacing, var.spec.dtFactor, var.spec.air ? 1.0 : 0.0,
                  var.spec.bubbles ? 1.0 : 0.0, var.spec.subgrid ? 1.0 : 0.0, var.spec.surface ? 1.0 : 0.0,
                  double(r.particles), verdict, cost, 1.0 - cost / fullCost, r.bubblesMs / frames, r.surfaceMs / frames, double(r.bubbleCount),
                  r.meanBubbleRadius, double(r.subgridSpawned), double(r.surfaceTriangles)});
        if (o.log) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "  knobs %-40s %.3g s wall / s sim (%s)", var.name.c_str(), r.costPerSimSecond,
                          r.reason.c_str());
            o.log(buf);
        }
    }
    return t;
}

}  // namespace mn::bench
