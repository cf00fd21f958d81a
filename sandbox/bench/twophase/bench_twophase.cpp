// bench_twophase: cost of the air phase and time per step at the thesis's scale.
//
//   bench_twophase [--csv out/bench/twophase.csv] [--threads 2] [--steps 100]
//                  [--validate SECONDS [--scene NAME|FILE.json]]   (stability run of the thesis scenes)
//                  [--step-log FILE.csv [--dump-step N]]   (per-step log / particles of step N)
//
// 1. The same pool (thesis scene 1, scenes/drop_into_pool.json) with the air
//    phase and with liquid only: ms per step.
// 2. Time per step at the seed's scale (about 6750 liquid + 1000 air) and at ten
//    times that (spacing / 10^(1/3)).
// 3. --validate T: simulate each thesis scene for T simulated seconds and report
//    stable (finite, nothing lost, air displacement per step < h) or the error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/twophase/TwoPhase.h"

using namespace mn;
using namespace mn::sph;

namespace {

using Clock = std::chrono::steady_clock;

struct Run {
    SceneConfig sph;
    twophase::AirConfig air;
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<twophase::TwoPhase> tp;
};

std::unique_ptr<Run> load(const std::string& path, JobSystem& jobs, bool withAir, float spacingScale = 1.0f) {
    auto run = std::make_unique<Run>();
    ConfigReader r = ConfigReader::fromFile(path);
    (void)r.string("name", ""); (void)r.string("description", ""); (void)r.number("duration", 0);
    run->sph = readSphConfig(r);
    run->air = twophase::readAirConfig(r);
    r.finish();
    run->sph.spacing *= spacingScale;
    run->air.enabled = run->air.enabled && withAir;
    run->sph.drops.clear();  // the pool itself, for a steady cost
    twophase::configurePhases(run->air, run->sph);
    if (!withAir) run->sph.solver.densityEstimate = DensityEstimate::Number;  // same density pass
    run->sim = std::make_unique<Simulation>(run->sph);
    run->tp = std::make_unique<twophase::TwoPhase>(*run->sim, run->air);
    run->tp->initialize(jobs);
    return run;
}

// Mean ms per step over `steps` steps of fixed dt (after a short warm-up).
double msPerStep(Run& run, JobSystem& jobs, int steps, float dt) {
    for (int k = 0; k < 3; ++k) run.sim->step(jobs, dt);  // with twophase.afterStep
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) run.sim->step(jobs, dt);
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / steps;
}

}  // namespace

int main(int argc, char** argv) {
    std::string csv = "out/bench/twophase.csv";
    unsigned threads = 2;
    int steps = 100;
    double validate = 0;
    std::string only;  // --scene NAME: validate this scene only
    bool bench = true;
    std::string stepLog;  // --step-log FILE: one CSV row per step of the validation run
    unsigned long long dumpStep = 0;  // --dump-step N: particles of step N to <step-log>.particles.csv
    CLI::App app{"bench_twophase: cost of the air phase and time per step at the thesis's scale"};
    app.add_option("--csv", csv, "CSV output");
    app.add_option("--threads", threads, "worker threads")->check(CLI::Number)->check(CLI::Range(1u, 1024u));
    app.add_option("--steps", steps, "steps per timed case")->check(CLI::Number)->check(CLI::Range(1, 10000000));
    CLI::Option* validateOpt = app.add_option("--validate", validate, "simulate each thesis scene this long [s]")
                                   ->check(CLI::Number)->check(CLI::Range(1e-3, 1e9));
    app.add_option("--scene", only, "--validate: this scene only (NAME or FILE.json)")->needs(validateOpt);
    app.add_flag_function("--no-bench", [&](std::int64_t) { bench = false; }, "skip the timed cases");
    CLI::Option* logOpt = app.add_option("--step-log", stepLog, "--validate: one CSV row per step to this file")
                              ->needs(validateOpt);
    app.add_option("--dump-step", dumpStep, "--step-log: the particles of step N to <step-log>.particles.csv")
        ->needs(logOpt);
    CLI11_PARSE(app, argc, argv);
    const std::string root = MN_SOURCE_DIR;
    auto jobs = makeJobSystem(threads);
    std::vector<std::string> rows;
    rows.push_back("case,liquid,air,threads,ms_per_step,particle_steps_per_s,note");
    auto record = [&](const std::string& name, const Run& run, double ms, const std::string& note) {
        const auto& d = run.tp->diagnostics();
        const double n = double(d.liquidCount + d.airCount);
        std::printf("%-28s liquid %7zu air %6zu  %8.3f ms/step  %10.0f particle-steps/s  %s\n", name.c_str(),
                    d.liquidCount, d.airCount, ms, n / (ms * 1e-3), note.c_str());
        std::ostringstream o;
        o << name << "," << d.liquidCount << "," << d.airCount << "," << threads << "," << ms << ","
          << n / (ms * 1e-3) << "," << note;
        rows.push_back(o.str());
        std::fflush(stdout);
    };
    const std::string pool = root + "/scenes/drop_into_pool.json";
    const float dt = 2.0e-4f;

    // 1 + 2: seed scale with and without air, then ten times the particles.
    if (bench) {
        auto liquid = load(pool, *jobs, false);
        record("seed_scale_liquid_only", *liquid, msPerStep(*liquid, *jobs, steps, dt), "same pool; air disabled");
        auto air = load(pool, *jobs, true);
        record("seed_scale_with_air", *air, msPerStep(*air, *jobs, steps, dt), "air column of drop_into_pool");
    }
    if (bench) {
        const float scale = 1.0f / std::cbrt(10.0f);
        auto liquid = load(pool, *jobs, false, scale);
        record("x10_liquid_only", *liquid, msPerStep(*liquid, *jobs, std::max(10, steps / 5), dt * scale),
               "spacing / 10^(1/3)");
        auto air = load(pool, *jobs, true, scale);
        record("x10_with_air", *air, msPerStep(*air, *jobs, std::max(10, steps / 5), dt * scale), "spacing / 10^(1/3)");
    }

    // 3: stability of the thesis's three scenes.
    if (validate > 0) {
        std::vector<std::string> scenes = {"drop_into_pool", "several_drops", "shaken_container"};
        const bool file = only.size() > 5 && only.substr(only.size() - 5) == ".json";  // --scene path/to/scene.json
        if (file) scenes = {only};
        for (const std::string& sceneName : scenes) {
            if (!file && !only.empty() && only != sceneName) continue;
            const std::string path = file ? sceneName : root + "/scenes/" + sceneName + ".json";
            const char* scene = sceneName.c_str();
            ConfigReader r = ConfigReader::fromFile(path);
            (void)r.string("name", ""); (void)r.string("description", ""); (void)r.number("duration", 0);
            SceneConfig sph = readSphConfig(r);
            twophase::AirConfig air = twophase::readAirConfig(r);
            r.finish();
            twophase::configurePhases(air, sph);
            Simulation sim(sph);
            twophase::TwoPhase tp(sim, air);
            std::string verdict = "stable";
            float maxDisp = 0;
            std::size_t maxLost = 0, maxTrapped = 0;
            const auto t0 = Clock::now();
            std::ofstream log;
            if (!stepLog.empty()) {
                log.open(stepLog);
                log << "step,time,dt,limit,vmax,liquid,air,trapped,created,escaped,max_disp_h,max_air_speed,wall_s\n";
            }
            try {
                tp.initialize(*jobs);
                const int frames = int(std::lround(validate * 30));
                for (int f = 0; f < frames; ++f) {
                    // tp.advance(1/30) step by step, so that each step can be logged.
                    const double end = sim.time() + 1.0 / 30;
                    while (end - sim.time() > 1e-9) {
                        const double remaining = end - sim.time();
                        const float step = sim.nextTimeStep(*jobs, float(remaining));
                        const std::string limit = sim.diagnostics().dtLimit;
                        sim.step(*jobs, step);
                        if (log.is_open() && sim.stepCount() == dumpStep) {
                            std::ofstream dump(stepLog + ".particles.csv");
                            dump << "row,phase,x,y,z,vx,vy,vz,density,pressure,colour,trapped\n";
                            const ParticleView P = sim.view();
                            const auto& c = tp.columns();
                            for (std::size_t i = 0; i < P.count; ++i)
                                dump << i << "," << int(P.phase[i]) << "," << P.position[i].x << "," << P.position[i].y
                                     << "," << P.position[i].z << "," << P.velocity[i].x << "," << P.velocity[i].y
                                     << "," << P.velocity[i].z << "," << P.density[i] << "," << P.pressure[i] << ","
                                     << (tp.enabled() ? c.colour.colour[i] : 0.0f) << ","
                                     << (tp.enabled() ? int(c.trapped[i]) : 0) << "\n";
                        }
                        if (log.is_open()) {
                            const auto& d = tp.diagnostics();
                            log << sim.stepCount() << "," << sim.time() << "," << step << "," << limit << ","
                                << sim.diagnostics().maxSpeed << "," << d.liquidCount << "," << d.airCount << ","
                                << d.airTrapped << "," << d.airCreated << "," << d.airEscaped << ","
                                << d.maxAirDisplacement << "," << d.maxAirSpeed << ","
                                << std::chrono::duration<double>(Clock::now() - t0).count() << "\n";
                        }
                    }
                    const auto& d = tp.diagnostics();
                    maxDisp = std::max(maxDisp, d.maxAirDisplacement);
                    maxLost = std::max(maxLost, sim.diagnostics().lost);
                    maxTrapped = std::max(maxTrapped, d.airTrapped);
                    if (f % 30 == 29) {
                        std::printf("  %s t %5.1f s  liquid %zu air %zu (trapped %zu)  created %zu escaped %zu  "
                                    "max disp/h %.3f  vmax %.2f m/s  dt %.2e (%s)\n",
                                    scene, sim.time(), d.liquidCount, d.airCount, d.airTrapped, d.airCreated,
                                    d.airEscaped, d.maxAirDisplacement, sim.diagnostics().maxSpeed,
                                    sim.diagnostics().dt, sim.diagnostics().dtLimit.c_str());
                        std::fflush(stdout);
                    }
                }
                if (maxLost > 0) verdict = "unstable: particles lost";
                if (maxDisp >= 1.0f) verdict = "unstable: air moved more than h in a step";
            } catch (const std::exception& e) {
                verdict = std::string("unstable: ") + e.what();
            }
            const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
            const auto& d = tp.diagnostics();
            std::printf("VALIDATE %s: %s after %.2f s simulated (%.0f s wall); steps %llu; air created %zu escaped %zu; "
                        "max air displacement %.3f h; max trapped %zu\n",
                        scene, verdict.c_str(), sim.time(), wall, (unsigned long long)sim.stepCount(), d.airCreated,
                        d.airEscaped, maxDisp, maxTrapped);
            std::ostringstream o;
            o << "validate_" << scene << "," << d.liquidCount << "," << d.airCount << "," << threads << ","
              << (sim.stepCount() ? wall * 1e3 / double(sim.stepCount()) : 0) << ",," << verdict << " t=" << sim.time();
            rows.push_back(o.str());
            std::fflush(stdout);
        }
    }

    std::filesystem::path p(csv);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream out(csv);
    for (const auto& row : rows) out << row << "\n";
    std::printf("wrote %s\n", csv.c_str());
    return 0;
}
