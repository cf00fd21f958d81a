// bench_scene: a scene's real-time factor as the app runs it (SceneRunner: the engine with the
// scene's modules), with only the work asked for: the simulation (and the scene's per-frame
// bubble systems), or also the sound (the offline mix of every frame) and the liquid surface
// (surface extraction, no rendering). Prints a row per run and writes CSV.
//
//   bench_scene [--scene FILE]... [--seconds S] [--threads N] [--solver dfsph|wcsph|scene]...
//               [--liquid-only] [--full] [--csv PATH]
//
//   --solver      run each scene with this pressure solver (repeat for side by side); "scene"
//                 keeps the scene's (default). With air, wcsph takes the drag coupling.
//   --liquid-only the scene without its air
//   --full        with sound and surface extraction (the figure the two-phase issue asks)
// Columns: real-time factor (simulated s / wall s of the loop), steps per simulated second, ms
// per step (the loop's wall time over its steps), the pressure solver's mean updates per step
// (density solve + divergence solve), each step system's mean ms, and per frame the bubbles,
// sound and surface ms.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "AppOptions.h"
#include "FrameBuilder.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#include <minnaert/sph/Simulation.h>

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

struct Row {
    std::string scene, solver, config;
    std::size_t liquid = 0, airMax = 0, boundary = 0;
    std::uint64_t steps = 0;
    double densityIt = 0, divergenceIt = 0;  // mean solver updates per step
    double simulated = 0, wall = 0;
    double soundMs = 0, surfaceMs = 0, bubblesMs = 0;  // per frame
    std::map<std::string, double> stageMs;              // mean per step
};

const char* kStages[] = {"sph.emit", "sph.grid", "sph.density", "sph.forces", "sph.divergence",
                         "sph.pressure", "sph.integrate", "twophase.afterStep"};

Row run(const std::string& file, const std::string& solver, bool liquidOnly, bool full, double duration,
        int threads) {
    AppOptions o;
    o.scene = file;
    o.noAudio = !full;
    Scene scene = loadScene(file, &o);
    scene.run.threads = threads;
    scene.run.output.trace = false;
    if (solver != "scene") scene.modules.sph.solver.method = solver;
    if (liquidOnly) scene.modules.air.enabled = false;
    Row r;
    r.scene = std::filesystem::path(file).stem().string() + (liquidOnly ? " (liquid only)" : "");
    r.solver = scene.modules.sph.solver.method;
    r.config = full ? "bubbles+sound+surface" : "simulation";
    // The picture's preparation (with the surface) runs after each frame, on this thread, timed as
    // "surf ms": render.prepare is registered but never asked for a frame.
    SceneRunner runner(scene, {.audio = full ? AudioPipeline::Mode::Offline : AudioPipeline::Mode::None, .frames = full});
    std::unique_ptr<FrameBuilder> frame;
    if (full) frame = std::make_unique<FrameBuilder>(scene);
    std::vector<float> sound;
    double soundWall = 0, surfaceWall = 0, simWall = 0;
    std::uint64_t frames = 0;
    const auto t0 = Clock::now();
    while (runner.time() < duration - 1e-9) {
        const auto a = Clock::now();
        runner.advanceFrame();
        const auto b = Clock::now();
        simWall += seconds(b - a);
        if (full) {
            runner.audio().renderTo(runner.time(), sound);
            const auto c = Clock::now();
            soundWall += seconds(c - b);
#if MN_HAVE_RENDER
            frame->build(runner, render::ViewMode::Surface, render::ParticleColoring::Phase, true);
#endif
            surfaceWall += seconds(Clock::now() - c);
        }
        r.airMax = std::max(r.airMax, runner.airParticleCount());
        ++frames;
    }
    r.wall = seconds(Clock::now() - t0);
    r.simulated = runner.time();
    r.steps = runner.engine().stepCount();
    sph::Simulation& sim = *runner.simulation();
    r.liquid = sim.diagnostics().phaseCount[sph::kLiquid];
    r.boundary = sim.container().boundary().size();
    const std::uint64_t simSteps = std::max<std::uint64_t>(sim.diagnostics().step, 1);
    r.densityIt = double(sim.diagnostics().solverIterationsTotal) / double(simSteps);
    r.divergenceIt = double(sim.diagnostics().divergenceIterationsTotal) / double(simSteps);
    double bubbles = 0;
    for (const auto& e : runner.engine().timings().entries()) {
        r.stageMs[e.name] = e.meanMs();
        if (e.name.rfind("bubbles.", 0) == 0) bubbles += e.totalMs;
    }
    r.bubblesMs = frames ? bubbles / double(frames) : 0;
    r.soundMs = frames ? 1e3 * soundWall / double(frames) : 0;
    r.surfaceMs = frames ? 1e3 * surfaceWall / double(frames) : 0;
    (void)simWall;
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"bench_scene: a scene's real-time factor as the app runs it"};
    std::vector<std::string> scenes, solvers;
    double duration = 2.0;
    int threads = 2;
    bool liquidOnly = false, full = false;
    std::string csv = "out/bench/scene.csv";
    app.add_option("--scene", scenes, "scene file (repeatable; default scenes/drop_into_pool.json)");
    app.add_option("--seconds", duration, "simulated seconds per run")->check(CLI::Range(0.01, 1e4));
    app.add_option("--threads", threads, "worker threads")->check(CLI::Range(1, 1024));
    app.add_option("--solver", solvers, "pressure solver per run (dfsph, wcsph, tait or scene; repeatable)")
        ->check(CLI::IsMember({"dfsph", "wcsph", "tait", "scene"}));
    app.add_flag("--liquid-only", liquidOnly, "the scenes without their air");
    app.add_flag("--full", full, "with sound (offline mix) and surface extraction, no rendering");
    app.add_option("--csv", csv, "CSV output");
    CLI11_PARSE(app, argc, argv);
    if (scenes.empty()) scenes.push_back(std::string(MN_SANDBOX_SOURCE_DIR) + "/scenes/drop_into_pool.json");
    if (solvers.empty()) solvers.push_back("scene");

    std::vector<Row> rows;
    std::printf("%-34s %-6s %-22s %6s %5s %6s %6s %7s %7s %7s %8s  %s\n", "scene", "solver", "config", "liquid", "air",
                "bound.", "rtf", "steps/s", "ms/step", "it/step", "surf ms", "stage ms per step (grid density forces divergence pressure integrate air)");
    for (const std::string& s : scenes)
        for (const std::string& solver : solvers) {
            try {
                const Row r = run(s, solver, liquidOnly, full, duration, threads);
                rows.push_back(r);
                auto st = [&](const char* k) { auto it = r.stageMs.find(k); return it == r.stageMs.end() ? 0.0 : it->second; };
                std::printf("%-34s %-6s %-22s %6zu %5zu %6zu %6.3f %7.0f %7.2f %3.1f+%3.1f %8.2f  %.2f %.2f %.2f %.2f %.2f %.2f %.2f\n",
                            r.scene.c_str(), r.solver.c_str(), r.config.c_str(), r.liquid, r.airMax, r.boundary,
                            r.simulated / r.wall, double(r.steps) / r.simulated, 1e3 * r.wall / double(r.steps),
                            r.densityIt, r.divergenceIt, r.surfaceMs, st("sph.grid"), st("sph.density"), st("sph.forces"), st("sph.divergence"),
                            st("sph.pressure"), st("sph.integrate"), st("twophase.afterStep"));
                std::fflush(stdout);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "bench_scene: %s with %s: %s\n", s.c_str(), solver.c_str(), e.what());
                return 3;
            }
        }
    std::filesystem::create_directories(std::filesystem::path(csv).parent_path().empty()
                                            ? std::filesystem::path(".")
                                            : std::filesystem::path(csv).parent_path());
    std::ofstream out(csv);
    out << "scene,solver,config,threads,liquid,air_max,boundary,steps,simulated_s,wall_s,real_time_factor,"
           "steps_per_simulated_s,ms_per_step,density_iterations_per_step,divergence_iterations_per_step";
    for (const char* k : kStages) out << "," << k << "_ms";
    out << ",bubbles_ms_per_frame,sound_ms_per_frame,surface_ms_per_frame\n";
    for (const Row& r : rows) {
        out << '"' << r.scene << "\"," << r.solver << "," << r.config << "," << threads << "," << r.liquid << ","
            << r.airMax << "," << r.boundary << "," << r.steps << "," << r.simulated << "," << r.wall << ","
            << r.simulated / r.wall << "," << double(r.steps) / r.simulated << "," << 1e3 * r.wall / double(r.steps) << "," << r.densityIt << "," << r.divergenceIt;
        for (const char* k : kStages) {
            auto it = r.stageMs.find(k);
            out << "," << (it == r.stageMs.end() ? 0.0 : it->second);
        }
        out << "," << r.bubblesMs << "," << r.soundMs << "," << r.surfaceMs << "\n";
    }
    std::printf("wrote %s\n", csv.c_str());
    return 0;
}
