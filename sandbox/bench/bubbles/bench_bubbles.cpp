// bench_bubbles: cost of the per-frame bubble work against the air particle count.
//
//   bench_bubbles [--csv out/bench/bubbles.csv] [--frames 10] [--sizes 1000,10000,100000] [--threads 1,2]
//                 [--sph wcsph]   (also time one SPH step of that solver, when built with the sph module)
//
// Scene: a cube of particles on a lattice (spacing 1 cm); air balls (radius 1.5-3
// spacings) centred on a coarse lattice of 8 spacings make ~10 % of them air, so
// N air particles come with ~9 N liquid ones (the thesis's scene: 13 % air). Each frame the air moves up by a
// third of a spacing (the tracker has matching to do). Reported: median ms per
// frame (wall clock) of clustering (grid included), tracking, sub-grid, and the
// whole frame; the process CPU time of clustering + tracking (all threads: the
// work itself, not inflated when other programs load the machine); and with
// --sph <solver> (when built with the sph module) one SPH step of a liquid block
// of the same total particle count, wall and CPU, and the CPU ratio (the goal:
// clustering + tracking under a tenth of an SPH step).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "minnaert/bubbles/BubblePipeline.h"
#include "minnaert/engine/JobSystem.h"

#if MN_BENCH_WITH_SPH
#include "minnaert/engine/Config.h"
#include "minnaert/sph/PressureSolver.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"
#endif

using namespace mn;
using namespace mn::bubbles;
using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
// CPU time of the whole process (all threads) [ms]: the work, whatever else loads the machine.
double cpuNowMs() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}
double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
struct Scene {
    std::vector<Vec3f> position, velocity;
    std::vector<std::uint8_t> phase;
    std::vector<Entity> id;
    std::size_t air = 0;
};

Scene makeScene(std::size_t airTarget, float dx) {
    // ~10 % of lattice points are air with these ball sizes.
    const double total = double(airTarget) / 0.10;
    const int n = std::max(16, int(std::cbrt(total)));
    const int coarse = 8;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int nc = (n - 1 + coarse / 2) / coarse + 1;  // coarse nodes 0 .. (n-1+coarse/2)/coarse
    std::vector<float> radius(std::size_t(nc) * nc * nc);
    for (float& r : radius) r = (1.5f + 1.5f * u(rng)) * dx;
    Scene s;
    s.position.reserve(std::size_t(n) * n * n);
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const Vec3f p{(x + 0.5f) * dx, (y + 0.5f) * dx, (z + 0.5f) * dx};
                const int cx = (x + coarse / 2) / coarse, cy = (y + coarse / 2) / coarse, cz = (z + coarse / 2) / coarse;
                const Vec3f c{cx * coarse * dx, cy * coarse * dx, cz * coarse * dx};
                const float r = radius[(std::size_t(cz) * nc + cy) * nc + cx];
                const bool air = lengthSquared(p - c) <= r * r;
                s.position.push_back(p);
                s.velocity.push_back(air ? Vec3f{0, 0.2f, 0} : Vec3f{});
                s.phase.push_back(air ? 1 : 0);
                s.id.push_back(Entity{std::uint32_t(s.id.size()), 0});
                s.air += air;
            }
    return s;
}

#if MN_BENCH_WITH_SPH
// One SPH step of a liquid block of about `count` particles (median of a few steps).
double sphStepMs(std::size_t count, JobSystem& jobs, float dx, const std::string& solver, double* cpu) {
    const int n = std::max(8, int(std::cbrt(double(count))));
    const float side = n * dx;
    char text[1024];
    // Container box: x, z in [-size/2, size/2], y in [0, size.y]; the block fills its lower part.
    const double hs = 0.5 * side;
    std::snprintf(text, sizeof(text),
                  R"({"spacing": %g, "solver": {"method": "%s"}, "container": {"shape": "box", "size": [%g, %g, %g]},
                      "fluid": [{"shape": "box", "min": [%g, 0, %g], "max": [%g, %g, %g]}]})",
                  double(dx), solver.c_str(), 2.0 * hs + 4.0 * dx, 1.5 * side, 2.0 * hs + 4.0 * dx, -hs, -hs, hs, double(side), hs);
    try {
        ConfigReader scene = ConfigReader::fromString(text, "bench");
        sph::SceneConfig config = sph::readSphConfig(scene);
        sph::Simulation sim(config);
        sim.initialize(jobs);
        sim.stepAdaptive(jobs, 0.002f);  // warm-up (first grid, boundary volumes)
        std::vector<double> t, c;
        for (int k = 0; k < 3; ++k) {
            const auto t0 = Clock::now();
            const double c0 = cpuNowMs();
            sim.stepAdaptive(jobs, 0.002f);
            c.push_back(cpuNowMs() - c0);
            t.push_back(ms(Clock::now() - t0));
        }
        *cpu = median(c);
        std::printf("    (sph block: %zu particles)\n", sim.particleCount());
        return median(t);
    } catch (const std::exception& e) {
        std::printf("    (sph step not measured: %s)\n", e.what());
        return 0;
    }
}
#endif
}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
    std::string csv = "out/bench/bubbles.csv";
    int frames = 10;
    std::vector<long> sizes = {1000, 10000, 100000};
    std::vector<long> threads = {1, 2};
    std::string sphSolver;  // empty: no SPH comparison
    CLI::App app{"bench_bubbles: cost of the per-frame bubble work against the air particle count"};
    app.add_option("--csv", csv, "CSV output");
    app.add_option("--frames", frames, "frames timed per case")->check(CLI::Number)->check(CLI::Range(1, 100000));
    app.add_option("--sizes", sizes, "air particle counts, comma-separated")
        ->delimiter(',')->check(CLI::Number)->check(CLI::Range(1L, 100000000L));
    app.add_option("--threads", threads, "thread counts, comma-separated")->delimiter(',')->check(CLI::Number)->check(CLI::Range(1L, 1024L));
    CLI::Option* sphOpt = app.add_option("--sph", sphSolver, "also time one SPH step of this solver (wcsph, dfsph, ...)");
#if MN_BENCH_WITH_SPH
    sphOpt->check(CLI::IsMember(mn::sph::pressureSolverNames()));
#else
    (void)sphOpt;
#endif
    CLI11_PARSE(app, argc, argv);
    const float dx = 0.01f;
    std::vector<std::string> rows;
    std::printf("%8s %9s %8s %7s %10s %9s %10s %9s %9s %9s %9s %7s\n", "threads", "air", "total", "bubbles",
                "cluster_ms", "track_ms", "subgrid_ms", "frame_ms", "ct_cpu_ms", "sph_ms", "sph_cpu", "ratio");
    for (long th : threads) {
        auto jobs = makeJobSystem(unsigned(th));
        for (long n : sizes) {
            Scene s = makeScene(std::size_t(n), dx);
            BubblesConfig config;
            config.cluster.cellSize = 2 * dx;
            config.cluster.airParticleVolume = dx * dx * dx;
            config.subgrid.liquidParticleVolume = dx * dx * dx;
            BubblePipeline pipe(config);
            std::vector<double> tc, tt, ts, tf, cpuCT;
            for (int f = 0; f < frames + 1; ++f) {
                for (std::size_t i = 0; i < s.position.size(); ++i)
                    if (s.phase[i] == 1) s.position[i].y += dx / 3;
                const ClusterInput in{s.position, s.phase, s.velocity, {}};
                const auto t0 = Clock::now();
                const double c0 = cpuNowMs();
                pipe.cluster(*jobs, in);
                const auto t1 = Clock::now();
                pipe.track(f / 60.0, s.id);
                const double c2 = cpuNowMs();
                const auto t2 = Clock::now();
                pipe.subgrid(*jobs, f / 60.0, 1 / 60.0, s.position, s.id);
                pipe.emit();
                const auto t3 = Clock::now();
                if (f == 0) continue;  // warm-up (first allocation, all bubbles created)
                tc.push_back(ms(t1 - t0));
                tt.push_back(ms(t2 - t1));
                ts.push_back(ms(t3 - t2));
                tf.push_back(ms(t3 - t0));
                cpuCT.push_back(c2 - c0);
            }
            double sph = 0, sphCpu = 0;
#if MN_BENCH_WITH_SPH
            if (!sphSolver.empty()) sph = sphStepMs(s.position.size(), *jobs, dx, sphSolver, &sphCpu);
#endif
            const double ctCpu = median(cpuCT);
            const double ratio = sphCpu > 0 ? ctCpu / sphCpu : 0;  // CPU work: immune to other load
            std::printf("%8ld %9zu %8zu %7zu %10.3f %9.3f %10.3f %9.3f %9.3f %9.3f %9.3f %7.4f\n", th, s.air,
                        s.position.size(), pipe.bubbles().bubbles.size(), median(tc), median(tt), median(ts),
                        median(tf), ctCpu, sph, sphCpu, ratio);
            char row[512];
            std::snprintf(row, sizeof(row), "%ld,%zu,%zu,%zu,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f", th, s.air,
                          s.position.size(), pipe.bubbles().bubbles.size(), median(tc), median(tt), median(ts),
                          median(tf), ctCpu, sph, sphCpu, ratio);
            rows.push_back(row);
        }
    }
    std::error_code ec;
    const std::filesystem::path path(csv);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(csv);
    if (!out) {
        std::fprintf(stderr, "bench_bubbles: cannot write %s\n", csv.c_str());
        return 1;
    }
    out << "threads,air_particles,total_particles,bubbles,cluster_ms,track_ms,subgrid_ms,frame_ms,"
           "cluster_track_cpu_ms,sph_step_ms,sph_step_cpu_ms,cluster_track_over_sph_cpu\n";
    for (auto& r : rows) out << r << "\n";
    std::printf("wrote %s\n", csv.c_str());
    return 0;
}
