#pragma once
// The runtime's entry point: one running scene. It owns the job system, the
// engine with every module the scene switches on (sph, two-phase air, bubbles,
// audio.voices, surface, and render.prepare when frames are asked for), the
// sound pipeline, and what a host reads after each frame (particle snapshot,
// bubble events, counts). Thin glue: the physics lives in the modules.
//
//   mn::runtime::Scene scene = mn::runtime::loadScene("scenes/default.json");
//   mn::runtime::SceneRunner runner(scene, {.audio = mn::runtime::AudioPipeline::Mode::Offline});
//   for (int f = 0; f < 10; ++f) runner.advanceFrame();
//
// One frame: adaptive SPH steps through Engine::step until the frame's end
// time (dt from SphModule::nextTimeStep), then Engine::frame: the frame
// systems, bubbles (cluster -> track -> sub-grid -> acoustics -> events),
// audio.voices (the events' voices into the audio stream's ring), surface.*
// and render.prepare. The audio pipeline's thread (the offline renderer or the
// live callback) records its lane "audio" into the engine's trace when the
// scene traces.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <minnaert/engine/Engine.h>
#include <minnaert/engine/JobSystem.h>

#include "minnaert/runtime/AudioPipeline.h"
#include "minnaert/runtime/Plausibility.h"
#include "minnaert/runtime/Scene.h"
#include "minnaert/runtime/Snapshot.h"
#include "minnaert/runtime/BubblePipeline.h"

#if MN_HAVE_SPH
namespace mn::sph {
class SphModule;
class Simulation;
namespace twophase {
class TwoPhaseModule;
}
}  // namespace mn::sph
#endif
namespace mn::bubbles {
class BubblePipeline;
struct BubbleEvent;
}
namespace mn::surface {
class SurfaceModule;
}

namespace mn::runtime {

class RenderPrepModule;

// The simulation failed (NaN/Inf, a particle lost, a module error): exit 3.
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RunnerOptions {
    AudioPipeline::Mode audio = AudioPipeline::Mode::Offline;
    // Register render.prepare (RenderPrepModule): the host draws pictures of the run.
    bool frames = false;
};

class SceneRunner {
public:
    // Builds the engine and modules for the scene (ConfigError for settings
    // the modules reject, SimulationError for a set-up that fails).
    SceneRunner(const Scene& scene, const RunnerOptions& options);
    SceneRunner(const Scene& scene, AudioPipeline::Mode audio) : SceneRunner(scene, RunnerOptions{.audio = audio}) {}
    // The same, with the voices going to a pipeline of the caller's that outlives the
    // runner's resets (the loaded audio benchmark's live output).
    SceneRunner(const Scene& scene, AudioPipeline& sound, bool frames = false);
    ~SceneRunner();
    SceneRunner(const SceneRunner&) = delete;
    SceneRunner& operator=(const SceneRunner&) = delete;

    // Simulates one frame. Throws SimulationError naming what failed.
    void advanceFrame();
    // Called after every step of advanceFrame (headless: the trace drained to its
    // file, so no lane fills however many events a frame records). Must not throw.
    void setStepHook(std::function<void()> hook) { stepHook_ = std::move(hook); }
    // One simulation step only (window mode's single step).
    void singleStep();
    // Back to the scene's initial state (with the scene's current settings).
    void reset();
    // Replaces the scene's settings (window: solver, air, ...) and resets.
    void reset(const Scene& scene);

    double time() const { return engine_->time(); }
    std::uint64_t frameIndex() const { return engine_->frameCount(); }
    double frameDt() const { return scene_.run.frameDt(); }
    const Scene& scene() const { return scene_; }
    Engine& engine() { return *engine_; }
    JobSystem& jobs() { return *jobs_; }
    unsigned threadCount() const { return jobs_->threadCount(); }
    AudioPipeline& audio() { return *sound_; }

    // Outputs.
    void snapshot(ParticleSnapshot& out) const;
    // Bubble events of the last frame.
    const std::vector<BubbleEventRow>& frameEvents() const { return frameEvents_; }
    std::uint64_t totalEvents() const { return totalEvents_; }
    nlohmann::json statsJson() const;
    // Energy, speeds and density error against the plausible range (headless runs).
    Plausibility& plausibility() { return *plausibility_; }
    std::size_t particleCount() const;
    std::size_t airParticleCount() const;
    std::size_t bubbleCount() const;
    std::size_t subgridBubbleCount() const;
    const BubblePipeline* bubbles() const { return bubbles_.get(); }

    // Live interaction (window mode), between frames.
    void dropDrop(const float center[3], float radius, const float velocity[3]);
    void setContainerOffset(const float offset[3], const float velocity[3]);
    void setLiquidViscosity(float viscosity);

#if MN_HAVE_SPH
    sph::Simulation* simulation() { return sim_; }
    const sph::Simulation* simulation() const { return sim_; }
#endif
    // The surface module's frame systems (surface.extract, surface.spray), null when the
    // scene has no surface; a host that draws asks it for the mesh and the spray.
    surface::SurfaceModule* surface() { return surface_; }
    // The frame system render.prepare (the CPU side of a picture), null unless frames were
    // asked for (RunnerOptions::frames) and the render module is built.
    RenderPrepModule* frames() { return frames_; }

private:
    void build();
    void addSurface();
    void afterFrame();
    void stepOnce(float dt);  // one engine step (SPH systems, then twophase.afterStep)
    Scene scene_;
    AudioPipeline::Mode audioMode_;
    bool wantFrames_ = false;
    std::unique_ptr<JobSystem> jobs_;
    std::unique_ptr<Engine> engine_;
    std::unique_ptr<AudioPipeline> audio_;  // owned (null with an external pipeline)
    AudioPipeline* sound_ = nullptr;         // audio_ or the external one
    std::unique_ptr<BubblePipeline> bubbles_;
#if MN_HAVE_SPH
    sph::SphModule* sphModule_ = nullptr;
    sph::Simulation* sim_ = nullptr;
    sph::twophase::TwoPhaseModule* twoPhaseModule_ = nullptr;
#endif
    surface::SurfaceModule* surface_ = nullptr;
    RenderPrepModule* frames_ = nullptr;
    std::unique_ptr<Plausibility> plausibility_;
    std::function<void()> stepHook_;
    std::vector<BubbleEventRow> frameEvents_;
    std::uint64_t totalEvents_ = 0;
    // Density error over the run (liquid): mean of per-step averages, maximum.
    double densityErrorSum_ = 0, densityErrorMax_ = 0;
    std::uint64_t densitySamples_ = 0;
};

}  // namespace mn::runtime
