#include "AudioLoadRun.h"

#include <minnaert/engine/Config.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <vector>
#if MN_HAVE_RENDER
#include <minnaert/render/OrbitCamera.h>
#endif

#include "AppOptions.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;
namespace {

using Clock = std::chrono::steady_clock;

double load1() {
    std::ifstream f("/proc/loadavg");
    double l = 0;
    f >> l;
    return l;
}

}  // namespace

AudioLoadResult runAudioLoad(const AudioLoadOptions& opt) {
    AppOptions o;
    o.scene = opt.scene;
    Scene scene = loadScene(opt.scene, &o);
    scene.run.output.trace = false;
    if (opt.threads) scene.run.threads = *opt.threads;
    AudioLoadResult r;
    r.scene = scene.run.name;
#if MN_HAVE_AUDIO
    audio::AudioConfig& ac = scene.modules.audio;
    if (opt.device == "sdl") {
        ac.output = audio::OutputKind::Sdl;
        if (!std::getenv("SDL_AUDIODRIVER")) setenv("SDL_AUDIODRIVER", "dummy", 1);
    } else if (opt.device == "paced") {
        ac.output = audio::OutputKind::Paced;
    } else {
        throw ConfigError("device must be paced or sdl, not '" + opt.device + "'");
    }
    if (!opt.priority.empty() && !audio::threadPriorityFromName(opt.priority, ac.threadPriority))
        throw ConfigError("priority must be realtime, raised or normal, not '" + opt.priority + "'");
    if (opt.bufferFrames) ac.bufferFrames = *opt.bufferFrames;
    if (opt.latency) ac.latency = *opt.latency;
#endif
    // The worker count the window app would use with live sound (or the one asked for).
    const WorkerPolicy policy = liveWorkerPolicy(scene, true);
    scene.run.threads = int(policy.workers);
    r.policy = policy.text();
    r.hardware = policy.hardware;

    AudioPipeline live(scene, AudioPipeline::Mode::Live);
    if (!live.deviceError().empty()) throw OutputError("audio device: " + live.deviceError());
    SceneRunner runner(scene, live);  // the voices go to `live`, which outlives the restarts
    r.workers = runner.threadCount();
#if MN_HAVE_RENDER
    {
        const render::OrbitCamera cam(scene.modules.render.camera);
        const Vec3f e = cam.eye(), f = cam.forward(), u = cam.up();
        const float p[3] = {e.x, e.y, e.z}, fw[3] = {f.x, f.y, f.z}, up[3] = {u.x, u.y, u.z};
        live.setListener(p, fw, up);
    }
#endif

    const auto t0 = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    r.loadStart = r.loadMax = load1();
    double loadSum = 0, nextSample = 0, nextReport = opt.reportEvery, simBase = 0;
    int loadSamples = 0;
    for (;;) {
        const double now = elapsed();
        if (now >= nextSample) {
            const double l = load1();
            loadSum += l;
            ++loadSamples;
            r.loadMax = std::max(r.loadMax, l);
            nextSample = now + 1.0;
        }
        if (opt.report && now >= nextReport) {
            opt.report(now, live.liveFigures());
            nextReport += opt.reportEvery;
        }
        if (now >= opt.seconds) break;
        runner.advanceFrame();
        ++r.frames;
        if (runner.time() >= scene.run.duration - 1e-9) {
            simBase += runner.time();
            runner.reset();
            ++r.restarts;
        }
    }
    r.wall = elapsed();
    r.simulated = simBase + runner.time();
    // Let the last frame's voices start (due within maxLead, played latency later).
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    r.loadEnd = load1();
    r.loadMean = loadSamples ? loadSum / loadSamples : r.loadStart;
    r.audio = live.liveFigures();
    live.stop();
    return r;
}

}  // namespace mn::app
