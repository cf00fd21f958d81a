// Surface extraction time against particle count, grid resolution and
// threads. Particles fill spheres (a drop) and slabs (a pool) on a lattice of
// spacing 1 cm with a small jitter. Prints a table and writes CSV.
//   bench_surface [--csv PATH] [--quick] [--ply PATH] [--shape sphere|slab] [--particles N] [--res R] [--smoothing N]
// (--help describes them; CLI11.)
// Wall time (median of the repetitions) and process CPU time per extraction
// are both given: on a loaded machine the CPU time is the steadier figure.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include <CLI/CLI.hpp>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/surface/MeshExport.h"
#include "minnaert/surface/SurfaceExtractor.h"

using namespace mn;
using namespace mn::surface;

namespace {

constexpr float kSpacing = 0.01f;

std::vector<Vec3f> sphere(std::size_t count, std::mt19937& rng) {
    const float radius = kSpacing * std::cbrt(3.0f * float(count) / (4.0f * std::numbers::pi_v<float>));
    std::uniform_real_distribution<float> jitter(-0.1f * kSpacing, 0.1f * kSpacing);
    std::vector<Vec3f> p;
    const int n = int(std::ceil(radius / kSpacing)) + 1;
    for (int k = -n; k <= n; ++k)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                const Vec3f o{(i + 0.5f) * kSpacing, (j + 0.5f) * kSpacing, (k + 0.5f) * kSpacing};
                if (length(o) <= radius) p.push_back(o + Vec3f{jitter(rng), jitter(rng), jitter(rng)});
            }
    return p;
}

// A pool 8 particles deep with a square top.
std::vector<Vec3f> slab(std::size_t count, std::mt19937& rng) {
    const int depth = 8;
    const int side = int(std::lround(std::sqrt(double(count) / depth)));
    std::uniform_real_distribution<float> jitter(-0.1f * kSpacing, 0.1f * kSpacing);
    std::vector<Vec3f> p;
    for (int k = 0; k < depth; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
                p.push_back(Vec3f{(i + 0.5f) * kSpacing, (j + 0.5f) * kSpacing, (k + 0.5f) * kSpacing} +
                            Vec3f{jitter(rng), jitter(rng), jitter(rng)});
    return p;
}

struct Row {
    std::string shape;
    std::size_t particles;
    float cellsPerSpacing;
    unsigned threads;
    double medianMs, minMs, cpuMs;
    ExtractionStats stats;
    std::size_t vertices, triangles;
};

}  // namespace

int main(int argc, char** argv) {
    std::string csvPath = "out/bench/surface.csv", plyPath;
    bool quick = false;
    std::string onlyShape;
    std::size_t onlyCount = 0;
    float onlyRes = 0;
    int smoothing = 16;  // the scenes' default (surface.smoothing)
    CLI::App app{"bench_surface: surface extraction time against particle count, resolution and threads"};
    app.add_option("--csv", csvPath, "CSV output");
    app.add_flag("--quick", quick, "10k and 50k particles, 1 cell per spacing, 3 repetitions");
    app.add_option("--ply", plyPath, "also write the mesh of the 50k-particle sphere (1 cell per spacing)");
    app.add_option("--shape", onlyShape, "run only this shape")->check(CLI::IsMember({"sphere", "slab"}));
    app.add_option("--particles", onlyCount, "run only this particle count")->check(CLI::Range(std::size_t(100), std::size_t(50000000)));
    app.add_option("--res", onlyRes, "run only this many cells per spacing")->check(CLI::Range(0.1f, 16.0f));
    app.add_option("--smoothing", smoothing, "Taubin iterations on the mesh (the scenes' default; 0: off)")
        ->check(CLI::Range(0, 100));
    CLI11_PARSE(app, argc, argv);

    std::vector<std::size_t> counts = quick ? std::vector<std::size_t>{10000, 50000}
                                                  : std::vector<std::size_t>{10000, 50000, 200000};
    std::vector<float> resolutions = quick ? std::vector<float>{1.0f} : std::vector<float>{1.0f, 2.0f};
    if (onlyCount) counts = {onlyCount};
    if (onlyRes > 0) resolutions = {onlyRes};
    const std::vector<unsigned> threadCounts = {1, 2};
    const int baseReps = quick ? 3 : 7;

    std::vector<Row> rows;
    std::printf("surface extraction, spacing %.0f mm, kernel radius 2 spacings, iso 0.45, smoothing %d, up to %d reps (median)\n",
                kSpacing * 1000, smoothing, baseReps);
    std::printf("%-6s %9s %5s %3s %9s %9s %8s %8s %8s %8s %8s %8s %8s %9s %9s\n", "shape", "particles", "c/h", "thr",
                "median ms", "min ms", "cpu ms", "bin ms", "field ms", "merge ms", "smooth ms", "sampled", "surface",
                "vertices", "triangles");
    for (const char* shape : {"sphere", "slab"}) {
        if (!onlyShape.empty() && onlyShape != shape) continue;
        for (std::size_t count : counts) {
            std::mt19937 rng(2007);
            const std::vector<Vec3f> particles = std::strcmp(shape, "sphere") == 0 ? sphere(count, rng) : slab(count, rng);
            for (float res : resolutions) {
                for (unsigned threads : threadCounts) {
                    std::unique_ptr<JobSystem> jobs = makeJobSystem(threads);
                    Settings s;
                    s.particleSpacing = kSpacing;
                    s.supportRadius = 2.0f * kSpacing;
                    s.cellSize = kSpacing / res;
                    s.smoothing = smoothing;
                    SurfaceExtractor extractor(s);
                    Mesh mesh;
                    extractor.extract(*jobs, {particles}, mesh);  // warm-up (scratch sizes settle)
                    // fewer repetitions for the big cases keep a default run short
                    const int reps = count * res * res * res > 4e5 ? std::min(baseReps, 3) : baseReps;
                    std::vector<double> ms;
                    ExtractionStats last{};
                    const std::clock_t cpu0 = std::clock();
                    for (int r = 0; r < reps; ++r) {
                        const auto t0 = std::chrono::steady_clock::now();
                        extractor.extract(*jobs, {particles}, mesh);
                        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                        last = extractor.stats();
                    }
                    const double cpuMs = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / reps;
                    std::sort(ms.begin(), ms.end());
                    Row row{shape, particles.size(), res, threads, ms[ms.size() / 2], ms.front(), cpuMs, last,
                            mesh.vertexCount(), mesh.triangleCount()};
                    std::printf("%-6s %9zu %5.1f %3u %9.2f %9.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8zu %8zu %9zu %9zu\n",
                                shape, row.particles, res, threads, row.medianMs, row.minMs, cpuMs, last.binMs,
                                last.fieldMeshMs,
                                last.mergeMs, last.smoothMs, last.sampledBlocks, last.surfaceBlocks, row.vertices, row.triangles);
                    std::fflush(stdout);
                    if (!plyPath.empty() && count == 50000 && res == 1.0f && threads == 1 &&
                        std::strcmp(shape, "sphere") == 0) {
                        writeMesh(mesh, plyPath);
                        std::printf("  wrote %s\n", plyPath.c_str());
                    }
                    rows.push_back(row);
                }
            }
        }
    }

    const std::filesystem::path csv(csvPath);
    if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
    std::ofstream out(csv);
    if (!out) {
        std::fprintf(stderr, "bench_surface: cannot write %s\n", csvPath.c_str());
        return 1;
    }
    out << "shape,particles,cells_per_spacing,cell_size_m,threads,median_ms,min_ms,cpu_ms,bin_ms,field_mesh_ms,merge_ms,smooth_ms,"
           "occupied_blocks,sampled_blocks,surface_blocks,surface_cells,sampled_points,vertices,triangles\n";
    for (const Row& r : rows)
        out << r.shape << ',' << r.particles << ',' << r.cellsPerSpacing << ',' << kSpacing / r.cellsPerSpacing << ','
            << r.threads << ',' << r.medianMs << ',' << r.minMs << ',' << r.cpuMs << ',' << r.stats.binMs << ','
            << r.stats.fieldMeshMs << ',' << r.stats.mergeMs << ',' << r.stats.smoothMs << ',' << r.stats.occupiedBlocks << ','
            << r.stats.sampledBlocks << ',' << r.stats.surfaceBlocks << ',' << r.stats.surfaceCells << ','
            << r.stats.sampledPoints << ',' << r.vertices << ',' << r.triangles << '\n';
    std::printf("wrote %s\n", csvPath.c_str());
    return 0;
}
