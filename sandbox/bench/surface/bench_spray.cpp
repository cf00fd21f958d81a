// Diffuse spray/foam/bubble step time (surface::DiffuseParticles) against the number of
// diffuse particles, with a 50k-particle pool (1 cm spacing, 50 x 20 x 50) on 1 and 2
// threads. Rows: "advect" (existing particles moved and classed, nothing fast in the
// liquid, so no spawning) and "splash" (also 2,000 liquid particles thrown up at 2.5 m/s
// and spreading, so potentials are evaluated and particles spawned). Median of the
// repetitions, one step of 1/30 s (two advection substeps). Prints a table, writes CSV.
//   bench_spray [--csv PATH] [--reps N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/surface/DiffuseParticles.h"

using namespace mn;
using namespace mn::surface;

namespace {

constexpr float kSpacing = 0.01f;
constexpr int kNx = 50, kNy = 20, kNz = 50;

struct Pool {
    std::vector<Vec3f> x, v;
};

Pool pool(bool splash) {
    Pool p;
    for (int k = 0; k < kNz; ++k)
        for (int j = 0; j < kNy; ++j)
            for (int i = 0; i < kNx; ++i) {
                const Vec3f x{(i + 0.5f) * kSpacing, (j + 0.5f) * kSpacing, (k + 0.5f) * kSpacing};
                p.x.push_back(x);
                p.v.push_back({0.01f * std::sin(float(i + 3 * j)), 0, 0.01f * std::cos(float(k + j))});
            }
    if (splash) {
        // A crown: 20 x 5 x 20 particles above the middle, up at 2.5 m/s, spreading.
        const Vec3f c{0.25f, kNy * kSpacing, 0.25f};
        for (int k = 0; k < 20; ++k)
            for (int j = 0; j < 5; ++j)
                for (int i = 0; i < 20; ++i) {
                    const Vec3f x = c + Vec3f{(i - 9.5f) * kSpacing, (j + 0.5f) * kSpacing, (k - 9.5f) * kSpacing};
                    p.x.push_back(x);
                    p.v.push_back(Vec3f{0, 2.5f, 0} + (x - c) * 8.0f);
                }
    }
    return p;
}

// count diffuse particles: a third spray above the pool, a third foam on it, a third bubbles in it.
DiffuseParticles seeded(const DiffuseSettings& s, std::size_t count) {
    DiffuseParticles d(s);
    const float top = kNy * kSpacing;
    for (std::size_t i = 0; i < count; ++i) {
        const float u = float((i * 7919) % 1000) / 1000.0f, w = float((i * 104729) % 997) / 997.0f;
        const Vec3f xz{0.02f + 0.46f * u, 0, 0.02f + 0.46f * w};
        const int kind = int(i % 3);
        const float y = kind == 0 ? top + 0.05f + 0.1f * w : kind == 1 ? top - 0.5f * kSpacing : 0.5f * top;
        d.add(xz + Vec3f{0, y, 0}, {0.3f, kind == 0 ? 1.0f : 0.0f, 0}, DiffuseKind(kind), 1.0f);
    }
    return d;
}

}  // namespace

int main(int argc, char** argv) {
    std::string csvPath = "out/bench/spray.csv";
    int reps = 7;
    CLI::App app{"bench_spray: diffuse spray/foam/bubble step time against their count and threads"};
    app.add_option("--csv", csvPath, "CSV output");
    app.add_option("--reps", reps, "repetitions per row (median)")->check(CLI::Range(1, 1000));
    CLI11_PARSE(app, argc, argv);

    DiffuseSettings s;
    s.spacing = kSpacing;
    s.maxParticles = 100000;
    const Pool rest = pool(false), splash = pool(true);
    std::vector<std::string> rows;
    std::printf("%-8s %9s %8s %8s %10s %9s\n", "case", "liquid", "diffuse", "threads", "step [ms]", "spawned");
    for (const char* kase : {"advect", "splash"}) {
        const Pool& p = std::string(kase) == "splash" ? splash : rest;
        for (std::size_t count : {std::size_t(0), std::size_t(1000), std::size_t(10000), std::size_t(20000)})
            for (unsigned threads : {1u, 2u}) {
                const std::unique_ptr<JobSystem> jobs = makeJobSystem(threads);
                const DiffuseParticles start = seeded(s, count);
                std::vector<double> ms;
                std::size_t spawned = 0;
                for (int r = 0; r < reps; ++r) {
                    DiffuseParticles d = start;
                    const auto t0 = std::chrono::steady_clock::now();
                    d.step(*jobs, DiffuseInput{p.x, p.v}, 1.0f / 30);
                    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                    spawned = d.stats().spawned;
                }
                std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
                const double med = ms[ms.size() / 2];
                std::printf("%-8s %9zu %8zu %8u %10.2f %9zu\n", kase, p.x.size(), count, threads, med, spawned);
                char line[160];
                std::snprintf(line, sizeof line, "%s,%zu,%zu,%u,%.3f,%zu", kase, p.x.size(), count, threads, med, spawned);
                rows.push_back(line);
            }
    }
    const std::filesystem::path csv(csvPath);
    if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
    std::ofstream out(csv);
    if (!out) {
        std::fprintf(stderr, "bench_spray: cannot write %s\n", csvPath.c_str());
        return 1;
    }
    out << "case,liquid,diffuse,threads,step_ms,spawned\n";
    for (const std::string& r : rows) out << r << '\n';
    std::printf("wrote %s\n", csvPath.c_str());
    return 0;
}
