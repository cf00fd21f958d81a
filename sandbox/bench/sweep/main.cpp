// bench_sweep: speed against accuracy for the Minnaert modules (docs/BENCHMARKS.md, docs/VALIDATION.md).
//   bench_sweep [--out DIR] [--quick] [--only sweep,stability,scaling,sound,knobs,validation]
//               [--max-particles N] [--scenes tank,dambreak,...] [--solvers dfsph,...]
//               [--scene-dir scenes] [--list]
// Writes DIR/{sweep_runs,sweep,stability,scaling,sound_oscillator,sound_radius,knobs}.csv
// and DIR/validation*.csv (only those of the validation cases that ran), and where and
// how in DIR/machine.csv (DIR/machine_<cases>.csv for a run of some --scenes)
// (default DIR out/bench; --csv PATH sets the main sweep table's path).
#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>
#include <cstdio>
#include <exception>
#include <iostream>
#include <set>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>

#include "CaseRunner.h"
#include "Sections.h"
#include "ValidationCases.h"

namespace {
std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}
// Where and how the numbers were taken.
mn::bench::CsvTable machineTable(const mn::bench::SweepOptions& o, const std::string& parts, double seconds) {
    std::string cpu = "unknown";
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    mn::bench::CsvTable t({"key", "value"});
    t.addRow({std::string("cpu"), cpu});
    t.addRow({std::string("hardware threads"), double(std::thread::hardware_concurrency())});
    t.addRow({std::string("configuration"), std::string(o.quick ? "--quick" : "default")});
    t.addRow({std::string("parts"), parts});
    t.addRow({std::string("scaling up to particles"), double(o.quick ? 10000 : o.maxParticles)});
    t.addRow({std::string("run time [s]"), seconds});
    return t;
}

// A run of some validation cases (--scenes) rewrites only those cases' rows of a table that
// every case shares (validation.csv, validation_order.csv): the rows of the cases it did not
// run are kept from the file at `path`, when it has the same columns.
mn::bench::CsvTable keepOtherCases(const mn::bench::CsvTable& fresh, const std::string& path,
                                   const std::vector<std::string>& ran) {
    std::ifstream in(path);
    if (ran.empty() || !in) return fresh;
    std::stringstream text;
    text << in.rdbuf();
    const mn::bench::CsvData old = mn::bench::parseCsv(text.str());
    if (old.header != fresh.header()) return fresh;
    const std::size_t kase = fresh.column("case");
    mn::bench::CsvTable merged(fresh.header());
    for (const auto& row : old.rows)
        if (std::find(ran.begin(), ran.end(), row[kase]) == ran.end())
            merged.addRow(std::vector<mn::bench::CsvCell>(row.begin(), row.end()));
    for (const auto& row : fresh.rows()) merged.addRow(row);
    return merged;
}

// One line with every field of a run's CaseSpec but a scene given whole (`--list`).
std::string specLine(const mn::bench::CaseSpec& c) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "scene=%s file=%s object=%d hydrostatic=%d solver=%s spacing=%.17g dt_factor=%.17g "
                  "fixed_step=%.17g density_ratio=%.17g duration=%.17g threads=%u air=%d bubbles=%d subgrid=%d "
                  "surface=%d frame=%.17g wall_limit=%.17g settle=%.17g calm=%.17g",
                  c.scene.c_str(), c.sceneFile.c_str(), int(!c.sceneObject.is_null()), int(c.hydrostatic),
                  c.solver.c_str(), c.spacing, c.dtFactor, c.fixedStep, c.densityRatio, c.duration, c.threads,
                  int(c.air), int(c.bubbles), int(c.subgrid), int(c.surface), c.frame, c.wallLimit, c.settleTime,
                  c.calmSpeed);
    return buf;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"bench_sweep: error against cost, stability map, scaling, sound accuracy, knob savings"};
    std::string out = "out/bench", csv, only = "sweep,stability,scaling,sound,knobs", scenes, solvers;
    mn::bench::SweepOptions options;
    bool noOneThread = false, list = false;
    std::string oneCase;
    app.add_option("--out", out, "directory for the CSV files");
    app.add_option("--csv", csv, "path of the main sweep table (default DIR/sweep.csv)");
    app.add_flag("--quick", options.quick, "tiny configuration (seconds; used by the tests)");
    app.add_option("--only", only, "comma-separated parts: sweep,stability,scaling,sound,knobs,validation");
    app.add_option("--scene-dir", options.sceneDir, "validation: the scenes folder (default scenes)");
    app.add_option("--max-particles", options.maxParticles,
                   "scaling: largest particle count (10000..1000000; default 1000000)")
        ->check(CLI::Range(std::size_t(10000), std::size_t(1000000)));
    app.add_option("--scenes", scenes, "sweep: comma-separated cases (tank,dambreak,bubble,drop); validation: hydrostatic,dambreak,laplace,drop,anchor,voices,rise,impact");
    app.add_option("--solvers", solvers, "comma-separated pressure solvers (default: all)");
    app.add_flag("--no-one-thread", noOneThread, "sweep: skip the 1-thread timing runs");
    app.add_option("--case", oneCase,
                   "run one case and print its result: scene:solver:spacing:dtFactor[:threads[:duration[:densityRatio]]]"
                   " (scene: a built-in case or a scene file, e.g. scenes/validation/hydrostatic_tank.json)");
    app.add_flag("--list", list,
                 "with --only validation: print the runs of the cases that sweep solver x spacing x factor "
                 "(hydrostatic, dambreak, laplace, drop, rise; --scenes, --solvers and --quick apply) "
                 "without running them");
    CLI11_PARSE(app, argc, argv);
    if (!oneCase.empty()) {
        std::vector<std::string> f;
        std::stringstream in(oneCase);
        for (std::string item; std::getline(in, item, ':');) f.push_back(item);
        try {
            if (f.size() < 4) throw std::invalid_argument("--case needs scene:solver:spacing:dtFactor");
            mn::bench::CaseSpec spec;
            spec.scene = f[0];
            spec.solver = f[1];
            spec.spacing = std::stod(f[2]);
            spec.dtFactor = std::stod(f[3]);
            if (f.size() > 4) spec.threads = unsigned(std::stoul(f[4]));
            if (f.size() > 5) spec.duration = std::stod(f[5]);
            if (f.size() > 6) spec.densityRatio = std::stod(f[6]);
            if (spec.scene.size() > 5 && spec.scene.ends_with(".json")) {  // a scene file
                spec.sceneFile = spec.scene;
                spec.hydrostatic = true;
            }
            spec.bubbles = spec.scene == "bubble" || spec.scene == "drop";
            if (spec.scene == "rest") spec.settleTime = mn::bench::kRestSettleTime * spec.duration / mn::bench::kRestDuration;
            const mn::bench::CaseResult r = mn::bench::runCase(spec);
            if (spec.settleTime > 0) std::cout << "rest check from " << spec.settleTime << " s\n";
            std::cout << "particles " << r.particles << " (air " << r.air << "), steps " << r.steps << ", mean dt "
                      << r.meanDt << " s, simulated " << r.simulatedSeconds << " s, cost " << r.costPerSimSecond
                      << " s/s, " << r.usPerParticleStep << " us/particle-step, iterations a step "
                      << r.meanDivergenceIterations << " divergence + " << r.meanSolverIterations << "\n"
                      << "verdict: " << r.reason << "\n"
                      << "density error avg " << r.avgDensityError << " max " << r.maxDensityError
                      << ", hydrostatic error " << r.hydroError << ", energy " << r.energyStart << " -> " << r.energyEnd << " J (drift " << r.energyDrift << ")" << ", front "
                      << r.frontX << " m, air centroid " << r.airCentroidY << " m, bubbles " << r.bubbleCount
                      << " (mean radius " << r.meanBubbleRadius << " m, events " << r.bubbleEvents << ")\n";
            return r.verdict == mn::bench::Verdict::Stable ? 0 : 3;
        } catch (const std::exception& e) {
            std::cerr << "bench_sweep: " << e.what() << "\n";
            return 1;
        }
    }
    options.oneThread = !noOneThread;
    options.scenes = splitList(scenes);
    options.solvers = splitList(solvers);
    options.log = [](const std::string& s) { std::cout << s << std::endl; };
    const std::vector<std::string> parts = splitList(only);
    const std::set<std::string> known{"sweep", "stability", "scaling", "sound", "knobs", "validation"};
    for (const auto& p : parts)
        if (!known.count(p)) {
            std::cerr << "bench_sweep: unknown part '" << p
                      << "' in --only (valid: sweep,stability,scaling,sound,knobs,validation)\n";
            return 2;
        }
    auto wants = [&](const char* p) { return std::find(parts.begin(), parts.end(), p) != parts.end(); };
    if (list) {
        if (parts != std::vector<std::string>{"validation"}) {
            std::cerr << "bench_sweep: --list prints the validation runs: use it with --only validation\n";
            return 2;
        }
        for (const auto& [name, runs] : mn::bench::validationRunLists(options))
            for (const mn::bench::CaseSpec& c : runs)
                if (mn::bench::solverWanted(options, c.solver)) std::cout << name << ": " << specLine(c) << "\n";
        return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
        std::cout << "bench_sweep: " << (options.quick ? "quick" : "default") << " run, results in " << out << std::endl;
        if (wants("sweep")) {
            const mn::bench::SweepTables t = mn::bench::runSweep(options);
            t.runs.write(out + "/sweep_runs.csv");
            t.front.write(csv.empty() ? out + "/sweep.csv" : csv);
        }
        if (wants("stability")) {
            std::cout << "stability map" << std::endl;
            mn::bench::runStabilityMap(options).write(out + "/stability.csv");
        }
        if (wants("scaling")) {
            std::cout << "scaling" << std::endl;
            mn::bench::runScaling(options).write(out + "/scaling.csv");
        }
        if (wants("sound")) {
            std::cout << "sound accuracy" << std::endl;
            mn::bench::runOscillatorAccuracy(options).write(out + "/sound_oscillator.csv");
            mn::bench::runRadiusAccuracy(options).write(out + "/sound_radius.csv");
        }
        if (wants("knobs")) {
            std::cout << "knobs" << std::endl;
            mn::bench::runKnobs(options).write(out + "/knobs.csv");
        }
        if (wants("validation")) {
            std::cout << "validation" << std::endl;
            const mn::bench::ValidationTables v = mn::bench::runValidation(options);
            // Only the tables of the cases that ran: a run of some cases (--scenes) leaves
            // the other cases' files in DIR as they are, and their rows of the shared tables.
            const std::pair<const mn::bench::CsvTable*, const char*> tables[] = {
                {&v.runs, "validation"},          {&v.profile, "validation_profile"},
                {&v.front, "validation_front"},   {&v.reference, "validation_reference"},
                {&v.order, "validation_order"},   {&v.anchor, "validation_anchor"},
                {&v.voices, "validation_voices"},    {&v.laplace, "validation_laplace"},
                {&v.drop, "validation_drop"},        {&v.dropSeries, "validation_drop_series"},
                {&v.rise, "validation_rise"},        {&v.riseTrack, "validation_rise_track"},
                {&v.riseOrder, "validation_rise_order"}, {&v.impact, "validation_impact"}};
            for (const auto& [table, name] : tables) {
                if (table->rows().empty()) continue;
                const std::string path = out + "/" + name + ".csv";
                const bool shared = table == &v.runs || table == &v.order;
                (shared ? keepOtherCases(*table, path, options.scenes) : *table).write(path);
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "bench_sweep: " << e.what() << "\n";
        return 1;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    try {
        // A run of some cases (--scenes) keeps the full run's record: machine_<cases>.csv.
        std::string machine = "machine";
        for (const std::string& c : options.scenes) machine += "_" + c;
        machineTable(options, only, s).write(out + "/" + machine + ".csv");
    } catch (const std::exception& e) {
        std::cerr << "bench_sweep: " << e.what() << "\n";
        return 1;
    }
    std::cout << "bench_sweep: done in " << s << " s" << std::endl;
    return 0;
}
