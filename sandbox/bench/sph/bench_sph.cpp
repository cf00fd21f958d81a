// bench_sph: neighbour search alone and full steps of the dam break, both solvers,
// 1 and 2 threads. Prints a table and writes CSV (default out/bench/sph.csv).
//
//   bench_sph [--csv PATH] [--large] [--steps N] [--only-search] [--sim-seconds S] [--sim-spacing M]
//             [--reference-seconds S] [--simd-target NAME]
//   --large        also 200k particles
//   --sim-seconds  run the dam break this long per solver at 50k (time per simulated second)
//   --sim-spacing  particle spacing of that run [m] (default 0.0117, ~48.5k; 0.0111 ~59k)
//   --reference-seconds  run scenes/dam_break_reference.json (the reference library's own
//                  dam break at 59k, its settings) this long with DFSPH on 2 threads, each
//                  step as long as the limits allow (no 60 Hz frame ends), as that library steps
//   --steps 0      no step benchmark
// The simulated-time rows average the density error over every step (the state's, and the
// solver's final predicted one, which the solve's tolerance bounds).
// The neighbour search runs once on each SIMD target the module compiled and this CPU
// runs (Highway; the `solver` column names it, best first). The steps run on the best
// target, or on the one --simd-target names.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/SimdTargets.h"

using namespace mn;
using namespace mn::sph;
using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Row {
    std::string bench, solver;
    std::size_t particles = 0;
    unsigned threads = 0;
    double msPerStep = 0, particleStepsPerSecond = 0, wallPerSimSecond = 0, avgDensityError = 0, neighbours = 0;
    // Simulated-time rows: the solver's final predicted average density error, averaged
    // over the steps (what the solve's tolerance bounds; avgDensityError is the state's).
    double solverDensityError = -1;  // < 0: not measured (the step rows)
    // Median of the single repetitions' or steps' times: a burst of load from other
    // processes moves it less than the mean (msPerStep). 0 where not measured.
    double medianMsPerStep = 0;
    int steps = 0;
};

// Cube lattice of about n points, spacing s; radius for ~28 neighbours (4/3 pi (h/s)^3 = 28).
// On SIMD target `target` (one of simdTargets()).
Row searchBench(std::size_t n, unsigned threads, int reps, const std::string& target) {
    setSimdTarget(target);
    const float s = 0.01f;
    const int side = int(std::lround(std::cbrt(double(n))));
    std::vector<Vec3f> p;
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) p.push_back({i * s, j * s, k * s});
    const float h = s * float(std::cbrt(28.0 * 3.0 / (4.0 * std::numbers::pi)));
    auto jobs = makeJobSystem(threads);
    NeighbourGrid g;
    NeighbourLists l;
    PhaseTable phases;
    g.build(*jobs, p, h);
    buildFluidNeighbours(*jobs, g, nullptr, phases, h, l);  // warm-up
    std::vector<double> each;
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) {
        const auto a = Clock::now();
        g.build(*jobs, p, h);
        buildFluidNeighbours(*jobs, g, nullptr, phases, h, l);
        each.push_back(ms(a, Clock::now()));
    }
    const auto t1 = Clock::now();
    Row row;
    row.bench = "neighbour_search";
    row.solver = simdTarget();  // the SIMD target the list tests ran on
    row.particles = p.size();
    row.threads = threads;
    row.steps = reps;
    row.msPerStep = ms(t0, t1) / reps;
    row.medianMsPerStep = median(each);
    row.particleStepsPerSecond = double(p.size()) / (row.msPerStep * 1e-3);
    row.neighbours = double(l.totalPairs()) / double(p.size());
    return row;
}

SceneConfig sceneFile(const char* name) {
    const std::filesystem::path file = std::filesystem::path(MN_SOURCE_DIR) / "scenes" / name;
    ConfigReader r = ConfigReader::fromFile(file.string());
    return readSphConfig(r);
}

SceneConfig damBreak(float spacing, const std::string& solver) {
    SceneConfig c = sceneFile("dam_break.json");
    c.spacing = spacing;
    c.solver.method = solver;
    return c;
}

// Steps of the dam break after `warm` seconds of simulated time.
Row stepBench(float spacing, const std::string& solver, unsigned threads, int steps, double warm) {
    auto jobs = makeJobSystem(threads);
    Simulation sim(damBreak(spacing, solver));
    sim.initialize(*jobs);
    if (warm > 0) sim.advance(*jobs, warm);
    sim.resetStageTimes();
    double err = 0, simTime = 0;
    std::vector<double> each;
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
        const auto a = Clock::now();
        simTime += sim.stepAdaptive(*jobs, 1.0f);
        each.push_back(ms(a, Clock::now()));
        err += sim.diagnostics().avgDensityError;
    }
    const auto t1 = Clock::now();
    Row row;
    row.bench = "dam_break_step";
    row.solver = solver;
    row.particles = sim.particleCount();
    row.threads = threads;
    row.steps = steps;
    row.msPerStep = ms(t0, t1) / steps;
    row.medianMsPerStep = median(each);
    row.particleStepsPerSecond = double(row.particles) / (row.msPerStep * 1e-3);
    row.wallPerSimSecond = ms(t0, t1) * 1e-3 / simTime;
    row.avgDensityError = err / steps;
    const StageTimes& st = sim.stageTimes();
    std::printf("    stages [ms/step]: grid %.2f density %.2f divergence %.2f forces %.2f pressure %.2f integrate %.2f\n",
                st.grid / steps, st.density / steps, st.divergence / steps, st.forces / steps, st.pressure / steps,
                st.integrate / steps);
    return row;
}

// Simulated seconds of a scene: wall time per simulated second and the density errors
// averaged over every step. `frames`: in 60 Hz frames, substeps as Simulation::advance takes
// them (the last two of a frame share what is left of it); else each step as long as the
// limits allow, as the reference library steps.
Row simBench(const SceneConfig& scene, const char* bench, unsigned threads, double seconds, bool frames) {
    auto jobs = makeJobSystem(threads);
    Simulation sim(scene);
    sim.initialize(*jobs);
    double err = 0, solverErr = 0;
    long steps = 0;
    const auto t0 = Clock::now();
    double frameEnd = 1.0 / 60;
    while (seconds - sim.time() > 1e-9) {
        if (frames && frameEnd - sim.time() <= 1e-9) frameEnd += 1.0 / 60;
        sim.stepAdaptive(*jobs, frames ? float(frameEnd - sim.time()) : 1.0f);
        err += sim.diagnostics().avgDensityError;
        solverErr += sim.solver().stats().densityError;
        ++steps;
    }
    const auto t1 = Clock::now();
    Row row;
    row.bench = bench;
    row.solver = scene.solver.method;
    row.particles = sim.particleCount();
    row.threads = threads;
    row.steps = int(sim.stepCount());
    row.msPerStep = ms(t0, t1) / double(sim.stepCount());
    row.particleStepsPerSecond = double(row.particles) / (row.msPerStep * 1e-3);
    row.wallPerSimSecond = ms(t0, t1) * 1e-3 / sim.time();
    row.avgDensityError = err / double(steps);
    row.solverDensityError = solverErr / double(steps);
    return row;
}

void print(const Row& r) {
    std::printf("%-17s %-8s %8zu particles %u thr: %8.2f ms/step", r.bench.c_str(), r.solver.c_str(), r.particles,
                r.threads, r.msPerStep);
    if (r.medianMsPerStep > 0) std::printf(" (median %.2f)", r.medianMsPerStep);
    std::printf("  %10.3g particle-steps/s", r.particleStepsPerSecond);
    if (r.neighbours > 0) std::printf("  %.1f neighbours", r.neighbours);
    if (r.wallPerSimSecond > 0) {
        std::printf("  %.1f s wall/sim s  avg density err %.4f %%", r.wallPerSimSecond, 100 * r.avgDensityError);
        if (r.solver == "dfsph" && r.solverDensityError >= 0)
            std::printf(" (solver's predicted %.4f %%)", 100 * r.solverDensityError);
    }
    std::printf("\n");
    std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
    std::string csv = "out/bench/sph.csv";
    bool large = false, onlySearch = false;
    int steps = 20;
    double simSeconds = 0.5, referenceSeconds = 0;
    float simSpacing = 0.0117f;
    CLI::App app{"bench_sph: neighbour search and full dam-break steps, both solvers, 1 and 2 threads"};
    app.add_option("--csv", csv, "CSV output");
    app.add_flag("--large", large, "also 200k particles");
    app.add_option("--steps", steps, "steps per step benchmark (0: none)")->check(CLI::Number)->check(CLI::Range(0.0, 1e9));
    app.add_flag("--only-search", onlySearch, "the neighbour search only");
    app.add_option("--sim-seconds", simSeconds, "run the dam break this long per solver at 50k [s]")
        ->check(CLI::Number)->check(CLI::Range(0.0, 1e9));
    app.add_option("--sim-spacing", simSpacing, "particle spacing of that run [m]")->check(CLI::Number)->check(CLI::Range(0.003f, 0.05f));
    app.add_option("--reference-seconds", referenceSeconds,
                   "run scenes/dam_break_reference.json this long with DFSPH on 2 threads [s]")
        ->check(CLI::Number)->check(CLI::Range(0.0, 1e9));
    std::string simdTargetName;
    app.add_option("--simd-target", simdTargetName, "run the steps on this SIMD target (default: the best)");
    CLI11_PARSE(app, argc, argv);
    try {
        setSimdTarget(simdTargetName);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "bench_sph: %s\n", e.what());
        return 2;
    }
    std::vector<Row> rows;
    std::vector<std::size_t> sizes{50000};
    if (large) sizes.push_back(200000);
    for (std::size_t n : sizes)
        for (const std::string& target : simdTargets())
            for (unsigned t : {1u, 2u}) print(rows.emplace_back(searchBench(n, t, n > 100000 ? 5 : 20, target)));
    setSimdTarget(simdTargetName);
    if (!onlySearch) {
        // Dam break spacing for ~50k / ~200k particles (fluid block 0.4 x 0.5 x 0.4 m, walls excluded).
        std::vector<float> spacings{0.0117f};
        if (large) spacings.push_back(0.0074f);
        if (steps > 0)
            for (float s : spacings)
                for (const char* solver : {"wcsph", "dfsph"})
                    for (unsigned t : {1u, 2u}) print(rows.emplace_back(stepBench(s, solver, t, steps, 0.1)));
        // --sim-spacing 0.0111: about 59k particles, the size of the reference figure in docs/SPH.md.
        if (simSeconds > 0)
            for (const char* solver : {"wcsph", "dfsph"})
                print(rows.emplace_back(simBench(damBreak(simSpacing, solver), "dam_break_sim", 2, simSeconds, true)));
        // The reference library's dam break with its settings, stepped as it steps (no frame
        // ends): the figure to set against its 41 s per simulated second (shared/anchors.csv).
        if (referenceSeconds > 0)
            print(rows.emplace_back(simBench(sceneFile("dam_break_reference.json"), "reference_dam_break_sim", 2,
                                             referenceSeconds, false)));
    }
    std::filesystem::path path(csv);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(csv);
    out << "bench,solver,particles,threads,steps,ms_per_step,median_ms_per_step,particle_steps_per_s,wall_s_per_sim_s,"
           "avg_density_error,solver_density_error,neighbours\n";
    for (const Row& r : rows)
        out << r.bench << ',' << r.solver << ',' << r.particles << ',' << r.threads << ',' << r.steps << ','
            << r.msPerStep << ',' << r.medianMsPerStep << ',' << r.particleStepsPerSecond << ',' << r.wallPerSimSecond << ','
            << r.avgDensityError << ',' << std::max(r.solverDensityError, 0.0) << ',' << r.neighbours << '\n';
    std::printf("wrote %s\n", csv.c_str());
    return 0;
}
