// An engine embedding an installed Minnaert: the engine alone (a job system, a module, a ring),
// then the runtime library building the engine from a shipped scene file and stepping frames
// headless with the sound rendered offline (the example in docs/ARCHITECTURE.md "Embedding").
#include <cmath>
#include <cstdio>
#include <vector>

#include <minnaert/engine/Engine.h>
#include <minnaert/engine/Ring.h>
#if MN_CONSUMER_RUNTIME
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#endif

namespace {

int engineAlone() {
    mn::TbbJobSystem jobs(2);
    mn::Engine engine(jobs);
    struct Counter : mn::Module {
        int runs = 0;
        const char* name() const override { return "counter"; }
        void registerWith(mn::Registry& r) override {
            r.declareResource("count");
            r.addSystem(mn::Phase::Step, {"count", {}, {"count"}, [this](mn::SystemContext&) { ++runs; }});
        }
    };
    auto& c = engine.emplaceModule<Counter>();
    engine.build();
    for (int i = 0; i < 3; ++i) engine.step(0.01);
    mn::SpscRing<int> ring(4);
    ring.push(7);
    int v = 0;
    ring.pop(v);
    std::printf("consumer: %d steps, ring gave %d\n", c.runs, v);
    return (c.runs == 3 && v == 7) ? 0 : 1;
}

#if MN_CONSUMER_RUNTIME
// Embedding: load a scene, let the runtime wire every module it switches on, step frames.
int sceneFrames(const char* path) {
    mn::runtime::SceneOverrides overrides;
    overrides.duration = 0.1;   // [s]
    overrides.noTrace = true;
    const mn::runtime::Scene scene = mn::runtime::loadScene(path, &overrides);
    mn::runtime::SceneRunner runner(scene, {.audio = mn::runtime::AudioPipeline::Mode::Offline});
    std::vector<float> sound;  // interleaved stereo, one frame's samples
    std::size_t samples = 0, badSamples = 0, liquid = 0;
    const int frames = 3;
    for (int f = 0; f < frames; ++f) {
        runner.advanceFrame();                          // steps to the frame's end, then the frame graph
        runner.audio().renderTo(runner.time(), sound);  // offline: the frame's samples
        samples += sound.size() / 2;
        for (float s : sound) badSamples += std::isfinite(s) ? 0 : 1;
        if (f == 0) liquid = runner.statsJson()["liquidParticles"];  // the first drop is in by now
    }
    mn::runtime::ParticleSnapshot snap;
    runner.snapshot(snap);
    std::size_t bad = 0;
    for (const mn::Vec3f& x : snap.position)
        bad += std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) ? 0 : 1;
    const std::size_t liquidAfter = runner.statsJson()["liquidParticles"];
    const bool timeOk = std::abs(runner.time() - frames * runner.frameDt()) < 1e-9 && runner.frameIndex() == frames;
    const bool soundOk = samples == std::size_t(std::llround(runner.time() * runner.audio().sampleRate())) &&
                         badSamples == 0;
    std::printf("consumer: scene '%s', %d frames to t = %.4f s, %zu particles (%zu liquid, kept: %s), %zu not finite, "
                "%zu sound samples\n",
                scene.run.name.c_str(), frames, runner.time(), snap.size(), liquidAfter,
                liquidAfter == liquid ? "yes" : "no", bad, samples);
    return (timeOk && soundOk && liquidAfter == liquid && bad == 0 && snap.size() == runner.particleCount()) ? 0 : 1;
}

#endif

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer SCENE.json\n");
        return 2;
    }
    if (engineAlone() != 0) return 1;
#if MN_CONSUMER_RUNTIME
    try {
        if (sceneFrames(argv[1]) != 0) return 1;
        std::printf("consumer: all checks passed\n");
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
#else
    std::printf("consumer: all checks passed (no runtime in this package)\n");
    return 0;
#endif
}
