// bench_render: frame time of the renderer, headless (SDL offscreen + Mesa
// llvmpipe), at 1280x720 by default, on a synthetic pool scene of realistic
// size (rippled surface of ~200k triangles, bubbles, particles).
//
//   bench_render [--frames N] [--width W] [--height H] [--samples S]
//                [--csv out/bench/render.csv] [--png out/bench/render_frame.png]
//                [--picture-only]   (first run only: quick picture)
//
// Frame time = Renderer::render + glFinish (wall clock), so it includes the
// upload of the frame's mesh and the GPU (here: CPU rasteriser) work. The
// PNG capture (readback + encode) is timed separately.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <time.h>

#include "PoolScene.h"
#include "minnaert/render/Render.h"

using namespace mn;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
    int frames = 5, width = 1280, height = 720, samples = 4;
    std::string csv = "out/bench/render.csv";
    std::string png = "out/bench/render_frame.png";
    bool pictureOnly = false;
};

struct Run {
    std::string name;
    int grid, bubbles, particles, samples;
    render::ViewMode view;
};

struct Result {
    Run run;
    std::size_t triangles = 0;
    double meanMs = 0, medianMs = 0, minMs = 0, uploadMs = 0, submitMs = 0, cpuMs = 0;
};

// CPU time of the whole process (llvmpipe rasterises on this process's
// threads), a figure that depends less on other load than wall time.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

render::OrbitCamera benchCamera() {
    return render::OrbitCamera({.target = {0.0f, 0.11f, 0.0f}, .yaw = 0.62f, .pitch = 0.36f, .distance = 0.85f,
                                .fovY = 0.80f, .nearPlane = 0.02f, .farPlane = 50.0f});
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"bench_render: headless frame time of the renderer on a synthetic pool scene"};
    app.add_option("--frames", o.frames, "frames timed per run")->check(CLI::Number)->check(CLI::Range(1, 100000));
    app.add_option("--width", o.width, "frame width [px]")->check(CLI::Number)->check(CLI::Range(16, 16384));
    app.add_option("--height", o.height, "frame height [px]")->check(CLI::Number)->check(CLI::Range(16, 16384));
    app.add_option("--samples", o.samples, "MSAA samples")->check(CLI::Number)->check(CLI::Range(1, 64));
    app.add_option("--csv", o.csv, "CSV output");
    app.add_option("--png", o.png, "the first run's frame as PNG");
    app.add_flag("--picture-only", o.pictureOnly, "first run only: quick picture");
    CLI11_PARSE(app, argc, argv);

    const std::vector<Run> runs = {
        {"surface+bubbles", 300, 400, 0, o.samples, render::ViewMode::Surface},
        {"surface+bubbles", 300, 400, 0, 1, render::ViewMode::Surface},
        {"surface", 300, 0, 0, o.samples, render::ViewMode::Surface},
        {"surface+bubbles", 150, 400, 0, o.samples, render::ViewMode::Surface},
        {"surface+bubbles", 500, 400, 0, o.samples, render::ViewMode::Surface},
        {"particles", 300, 400, 50000, o.samples, render::ViewMode::Particles},
        {"both", 300, 400, 50000, o.samples, render::ViewMode::Both},
    };

    std::vector<Result> results;
    double captureMs = 0, pngMs = 0;
    try {
        std::unique_ptr<render::HeadlessContext> ctx;
        for (const Run& run : runs) {
            if (!ctx || ctx->samples() != std::max(1, run.samples)) {
                ctx.reset();
                ctx = std::make_unique<render::HeadlessContext>(o.width, o.height, run.samples);
                if (results.empty()) std::printf("OpenGL: %s\n", ctx->glDescription().c_str());
            }
            const bench::PoolScene scene = bench::makePoolScene(run.grid, run.bubbles, run.particles);
            render::RenderConfig config;
            config.view = run.view;
            render::Renderer renderer(config);
            const render::OrbitCamera camera = benchCamera();
            const render::FrameInput frame = scene.frame(run.particles > 0);
            for (int w = 0; w < 1; ++w) renderer.render(ctx->target(), camera, frame);  // warm-up
            ctx->finish();
            std::vector<double> times;
            double upload = 0, submit = 0;
            const double cpu0 = processCpuMs();
            for (int f = 0; f < o.frames; ++f) {
                const auto t0 = Clock::now();
                renderer.render(ctx->target(), camera, frame);
                ctx->finish();
                times.push_back(ms(Clock::now() - t0));
                upload += renderer.stats().uploadMs;
                submit += renderer.stats().submitMs;
            }
            Result r{run};
            r.cpuMs = (processCpuMs() - cpu0) / o.frames;
            r.triangles = scene.indices.size() / 3;
            std::vector<double> sorted = times;
            std::sort(sorted.begin(), sorted.end());
            for (double t : times) r.meanMs += t / double(times.size());
            r.medianMs = sorted[sorted.size() / 2];
            r.minMs = sorted.front();
            r.uploadMs = upload / o.frames;
            r.submitMs = submit / o.frames;
            std::printf("%-16s %4dx%-4d msaa %d  %7zu tris %4d bubbles %6d particles: frame %7.1f ms (median %.1f, "
                        "min %.1f; cpu %.1f; upload %.2f, submit %.2f)\n",
                        run.name.c_str(), o.width, o.height, run.samples, r.triangles, run.bubbles, run.particles,
                        r.meanMs, r.medianMs, r.minMs, r.cpuMs, r.uploadMs, r.submitMs);
            std::fflush(stdout);
            if (results.empty()) {
                const auto c0 = Clock::now();
                const render::Image img = ctx->capture();
                captureMs = ms(Clock::now() - c0);
                const auto p0 = Clock::now();
                render::writePng(o.png, img);
                pngMs = ms(Clock::now() - p0);
                std::printf("frame written to %s (readback %.1f ms, PNG encode %.1f ms)\n", o.png.c_str(), captureMs,
                            pngMs);
            }
            if (run.view != render::ViewMode::Surface && !o.pictureOnly) {
                // One picture of each debug view next to the main one.
                std::string path = o.png;
                const std::size_t dot = path.rfind(".png");
                path = (dot == std::string::npos ? path : path.substr(0, dot)) + "_" + run.name + ".png";
                render::writePng(path, ctx->capture());
                std::printf("frame written to %s\n", path.c_str());
            }
            results.push_back(r);
            if (o.pictureOnly) break;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_render: %s\n", e.what());
        return 1;
    }

    const std::filesystem::path csvPath(o.csv);
    if (csvPath.has_parent_path()) std::filesystem::create_directories(csvPath.parent_path());
    std::ofstream csv(o.csv);
    if (!csv) {
        std::fprintf(stderr, "bench_render: cannot write %s\n", o.csv.c_str());
        return 1;
    }
    csv << "run,width,height,samples,triangles,bubbles,particles,frames,mean_ms,median_ms,min_ms,process_cpu_ms,upload_ms,submit_ms\n";
    for (const Result& r : results)
        csv << r.run.name << ',' << o.width << ',' << o.height << ',' << r.run.samples << ',' << r.triangles << ','
            << r.run.bubbles << ',' << r.run.particles << ',' << o.frames << ',' << r.meanMs << ',' << r.medianMs
            << ',' << r.minMs << ',' << r.cpuMs << ',' << r.uploadMs << ',' << r.submitMs << '\n';
    std::printf("CSV written to %s (capture %.1f ms, png %.1f ms not included in frame times)\n", o.csv.c_str(),
                captureMs, pngMs);
    return 0;
}
