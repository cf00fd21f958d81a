#include "minnaert/runtime/SceneRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <minnaert/engine/Config.h>

#include "minnaert/runtime/BubblePipeline.h"

#if MN_HAVE_SPH
#include <minnaert/sph/Diagnostics.h>
#include <minnaert/sph/SphModule.h>
#include <minnaert/sph/twophase/TwoPhase.h>
#include <minnaert/sph/twophase/TwoPhaseModule.h>
#endif
#if MN_HAVE_BUBBLES && MN_HAVE_SPH
#include <minnaert/bubbles/BubblesModule.h>
#endif
#if MN_HAVE_AUDIO && MN_HAVE_BUBBLES && MN_HAVE_SPH
#include <minnaert/audio/VoiceModule.h>
#endif
#if MN_HAVE_SURFACE && MN_HAVE_SPH
#include <minnaert/surface/SurfaceModule.h>
#endif
#if MN_HAVE_RENDER && MN_HAVE_SPH
#include "minnaert/runtime/RenderPrep.h"
#endif

namespace mn::runtime {

SceneRunner::SceneRunner(const Scene& scene, const RunnerOptions& options)
    : scene_(scene), audioMode_(options.audio), wantFrames_(options.frames) {
    // Live sound: one core left to the audio thread where it cannot have real-time priority.
    jobs_ = makeJobSystem(liveWorkerPolicy(scene_, options.audio == AudioPipeline::Mode::Live).workers);
    build();
}

SceneRunner::SceneRunner(const Scene& scene, AudioPipeline& sound, bool frames)
    : scene_(scene), audioMode_(sound.mode()), wantFrames_(frames), sound_(&sound) {
    jobs_ = makeJobSystem(liveWorkerPolicy(scene_, sound.mode() == AudioPipeline::Mode::Live).workers);
    build();
}

SceneRunner::~SceneRunner() = default;

void SceneRunner::build() {
    // The audio thread records into the engine's trace: stop it before that goes.
    if (audio_) audio_->stop();
    if (sound_) sound_->attach(nullptr);  // its voice module goes with the engine
    bubbles_.reset();
    surface_ = nullptr;
    frames_ = nullptr;
#if MN_HAVE_SPH
    twoPhaseModule_ = nullptr;
    sphModule_ = nullptr;
    sim_ = nullptr;
#endif
    engine_.reset();
    EngineConfig ec;
    ec.trace.enabled = scene_.run.output.trace;
    engine_ = std::make_unique<Engine>(*jobs_, ec);
    jobs_->setTrace(engine_->trace().enabled() ? &engine_->trace() : nullptr);
    // The sound first: the voice module pushes into its stream (a new one each reset).
    Trace* trace = engine_->trace().enabled() ? &engine_->trace() : nullptr;
    if (!sound_ || audio_) {
        if (!audio_)
            audio_ = std::make_unique<AudioPipeline>(scene_, audioMode_, trace);
        else
            audio_->reset(trace);
        sound_ = audio_.get();
    }
    bubbles::BubblePipeline* bubbleModule = nullptr;
    audio::VoiceModule* voices = nullptr;
    try {
#if MN_HAVE_SPH
        // Liquid (and air): the SPH module's systems run each step; the
        // two-phase update runs between steps (it adds and removes rows).
        sph::SceneConfig sphConfig = scene_.modules.sph;
        sph::twophase::configurePhases(scene_.modules.air, sphConfig);
        sphModule_ = &engine_->emplaceModule<sph::SphModule>(sphConfig);
        sim_ = &sphModule_->simulation();
        sim_->setTrace(jobs_->trace());
        // Air after the SPH step (system twophase.afterStep, after sph.integrate).
        twoPhaseModule_ = &engine_->emplaceModule<sph::twophase::TwoPhaseModule>(scene_.modules.air);
#endif
#if MN_HAVE_BUBBLES && MN_HAVE_SPH
        if (scene_.modules.bubbles.enabled)
            bubbleModule = &engine_->emplaceModule<bubbles::BubblesModule>(scene_.modules.bubbles).pipeline();
#endif
#if MN_HAVE_AUDIO && MN_HAVE_BUBBLES && MN_HAVE_SPH
        // Frame system audio.voices: the bubble events' voices into the stream's ring.
        if (bubbleModule && sound_->stream()) voices = &engine_->emplaceModule<audio::VoiceModule>(*sound_->stream());
#endif
#if MN_HAVE_SURFACE && MN_HAVE_SPH
        if (scene_.modules.surface.enabled) addSurface();
#endif
#if MN_HAVE_RENDER && MN_HAVE_SPH
        // Frame system render.prepare, after the surface and the bubbles (what it draws).
        if (wantFrames_) frames_ = &engine_->emplaceModule<RenderPrepModule>(scene_, *sim_, surface_, bubbleModule);
#endif
        engine_->build();
#if MN_HAVE_SPH
        twoPhaseModule_->initialize(*jobs_);  // container, fluid blocks, air seeding, forces
#endif
    } catch (const ConfigError&) {
        throw;
    } catch (const std::exception& e) {
        throw SimulationError(std::string("setting up the scene: ") + e.what());
    }
    sound_->attach(voices);
    bubbles_ = std::make_unique<BubblePipeline>(bubbleModule);
#if MN_HAVE_SPH
    plausibility_ = std::make_unique<Plausibility>(*sim_);
#else
    plausibility_ = std::make_unique<Plausibility>();
#endif
    frameEvents_.clear();
    totalEvents_ = 0;
    densityErrorSum_ = densityErrorMax_ = 0;
    densitySamples_ = 0;
}

#if MN_HAVE_SURFACE && MN_HAVE_SPH
// Frame systems surface.extract and surface.spray, with the container as the sph module has it.
void SceneRunner::addSurface() {
    const float spacing = scene_.modules.sph.spacing;
    std::optional<surface::DiffuseSettings> spray;
    if (scene_.modules.surface.spray.enabled)
        spray = surface::makeDiffuseSettings(scene_.modules.surface.spray, spacing, scene_.modules.sph.gravity);
    surface_ = &engine_->emplaceModule<surface::SurfaceModule>(surface::makeSettings(scene_.modules.surface, spacing),
                                                               spray);
    const sph::ContainerConfig* cc = &sim_->config().container;
    sph::Simulation* sim = sim_;
    // The free surface is not smoothed within one surface support radius of the container's
    // walls (fully from two on), where smoothing would round the liquid's rim away from the
    // glass; the liquid's face against a wall (normal towards it) is.
    const float R = float(scene_.modules.surface.kernelRadius) * spacing;
    surface_->setSmoothingScale([cc, sim, R](Vec3f x, Vec3f n) {
        const sph::RigidTransform& pose = sim->container().transform();
        const Vec3f l = pose.applyInverse(x), ln = pose.rotateInverse(n);
        float side;
        Vec3f out;  // the nearest side wall's outward normal
        if (cc->shape == sph::ContainerShape::Box) {
            const float dx = 0.5f * cc->size.x - std::abs(l.x), dz = 0.5f * cc->size.z - std::abs(l.z);
            side = std::min(dx, dz);
            out = dx < dz ? Vec3f{l.x < 0 ? -1.0f : 1.0f, 0, 0} : Vec3f{0, 0, l.z < 0 ? -1.0f : 1.0f};
        } else {
            const float r = std::sqrt(l.x * l.x + l.z * l.z);
            side = cc->radius - r;
            out = r > 0 ? Vec3f{l.x / r, 0, l.z / r} : Vec3f{1, 0, 0};
        }
        const float facing = std::max(dot(ln, out), 0.0f);
        return std::max(std::clamp((side - R) / R, 0.0f, 1.0f), facing * facing);
    });
    // Spray lives inside the container's walls, above its floor, below twice its height.
    surface_->setInside([cc, sim](Vec3f x) {
        const Vec3f l = sim->container().transform().applyInverse(x);
        const float top = 2.0f * (cc->shape == sph::ContainerShape::Box ? cc->size.y : cc->height);
        if (l.y < 0 || l.y > top) return false;
        if (cc->shape == sph::ContainerShape::Box)
            return std::abs(l.x) < 0.5f * cc->size.x && std::abs(l.z) < 0.5f * cc->size.z;
        return l.x * l.x + l.z * l.z < cc->radius * cc->radius;
    });
}
#endif

void SceneRunner::reset() { build(); }

void SceneRunner::reset(const Scene& scene) {
    scene_ = scene;
    if (audio_) {
        audio_.reset();  // voices, sample rate or output may have changed
        sound_ = nullptr;
    }
    build();
}

void SceneRunner::singleStep() {
    try {
#if MN_HAVE_SPH
        const double frameEnd = double(engine_->frameCount() + 1) * frameDt();
        const double remaining = std::max(frameEnd - engine_->time(), 1e-6);
        stepOnce(sphModule_->nextTimeStep(*jobs_, float(remaining)));
#else
        engine_->step(frameDt());
#endif
    } catch (const std::exception& e) {
        throw SimulationError(e.what());
    }
}

void SceneRunner::advanceFrame() {
    frameEvents_.clear();
    const double frameEnd = double(engine_->frameCount() + 1) * frameDt();
    try {
        int guard = 0;
        while (frameEnd - engine_->time() > 1e-7) {
#if MN_HAVE_SPH
            const float dt = sphModule_->nextTimeStep(*jobs_, float(frameEnd - engine_->time()));
            const sph::TimeStepConfig& T = scene_.modules.sph.timeStep;
            if (sim_->diagnostics().dtLimit.rfind("min", 0) == 0) {
                // The limits want less than timeStep.min: at that step this frame alone needs
                // more steps than allowed. Say so now rather than after maxSubsteps steps.
                const double needed = guard + std::ceil((frameEnd - engine_->time()) / double(dt));
                if (needed > double(T.maxSubsteps)) {
                    std::ostringstream m;
                    m << "step " << sim_->diagnostics().step << ": the time-step limits want less than timeStep.min = "
                      << T.minStep << " s; at that step this frame needs about " << needed
                      << " steps, more than timeStep.maxSubsteps = " << T.maxSubsteps
                      << " (timeStep.cfl, forceFactor or viscosityFactor far too small, or a far too stiff liquid)";
                    throw SimulationError(m.str());
                }
            }
            stepOnce(dt);
            if (stepHook_) stepHook_();
            const sph::Diagnostics& d = sim_->diagnostics();
            plausibility_->observe(d);
            densityErrorSum_ += d.avgDensityError;
            densityErrorMax_ = std::max(densityErrorMax_, double(d.maxDensityError));
            ++densitySamples_;
            if (d.lost > 0)
                throw SimulationError("step " + std::to_string(d.step) + ": " + std::to_string(d.lost) +
                                      " particle(s) left the container");
            if (++guard > T.maxSubsteps)
                throw SimulationError("more than timeStep.maxSubsteps steps in one frame");
#else
            engine_->step(frameEnd - engine_->time());
            (void)guard;
#endif
        }
        engine_->frame(frameDt());
        afterFrame();
    } catch (const SimulationError& e) {
        plausibility_->observeError(e.what());
        throw;
    } catch (const ConfigError&) {
        throw;
    } catch (const std::exception& e) {
        plausibility_->observeError(e.what());
        throw SimulationError(e.what());
    }
}

#if MN_HAVE_SPH
void SceneRunner::stepOnce(float dt) { engine_->step(dt); }
#endif

void SceneRunner::afterFrame() {
    bubbles_->update(particleCount(), frameEvents_);
    totalEvents_ += frameEvents_.size();
}

void ParticleSnapshot::clear() {
    position.clear();
    velocity.clear();
    phase.clear();
    pressure.clear();
    density.clear();
    bubble.clear();
}

void SceneRunner::snapshot(ParticleSnapshot& out) const {
    out.clear();
#if MN_HAVE_SPH
    const sph::ParticleView v = sim_->view();
    out.position.assign(v.position, v.position + v.count);
    out.velocity.assign(v.velocity, v.velocity + v.count);
    out.phase.assign(v.phase, v.phase + v.count);
    out.pressure.assign(v.pressure, v.pressure + v.count);
    out.density.assign(v.density, v.density + v.count);
    if (bubbles_) bubbles_->particleBubbles(v.count, out.bubble);
#endif
}

std::size_t SceneRunner::particleCount() const {
#if MN_HAVE_SPH
    return sim_->particleCount();
#else
    return 0;
#endif
}

std::size_t SceneRunner::airParticleCount() const {
#if MN_HAVE_SPH
    return sim_->diagnostics().phaseCount[sph::kAir];
#else
    return 0;
#endif
}

std::size_t SceneRunner::bubbleCount() const { return bubbles_ ? bubbles_->liveBubbles() : 0; }

std::size_t SceneRunner::subgridBubbleCount() const { return bubbles_ ? bubbles_->subgridBubbles() : 0; }

nlohmann::json SceneRunner::statsJson() const {
    nlohmann::json j{{"particles", particleCount()},
                     {"bubbles", bubbleCount()},
                     {"subgridBubbles", subgridBubbleCount()},
                     {"bubbleEvents", totalEvents_},
                     {"voicesRequested", sound_->voicesRequested()},
                     {"voicesStarted", sound_->voicesStarted()},
                     {"limitedFrames", sound_->limitedFrames()}};
    if (bubbles_) j["bubbleEventsByKind"] = bubbles_->eventCounts();
#if MN_HAVE_SPH
    const sph::Diagnostics& d = sim_->diagnostics();
    j["liquidParticles"] = d.phaseCount[sph::kLiquid];
    j["airParticles"] = d.phaseCount[sph::kAir];
    j["boundaryParticles"] = sim_->container().boundary().size();
    j["particlesLost"] = d.lost;
    if (twoPhaseModule_ && twoPhaseModule_->twoPhase().enabled()) {
        const sph::twophase::TwoPhaseDiagnostics& t = twoPhaseModule_->twoPhase().diagnostics();
        j["air"] = {{"count", t.airCount},
                    {"trapped", t.airTrapped},
                    {"free", t.airFree},
                    {"seeded", t.airSeeded},
                    {"created", t.airCreated},
                    {"escaped", t.airEscaped},
                    {"maxDisplacementPerH", t.maxAirDisplacement},
                    {"maxSpeed", t.maxAirSpeed}};
    }
    j["particlesSpawned"] = d.spawned;
    j["densityError"] = {{"lastAverage", d.avgDensityError},
                         {"lastMaximum", d.maxDensityError},
                         {"runAverage", densitySamples_ ? densityErrorSum_ / double(densitySamples_) : 0.0},
                         {"runMaximum", densityErrorMax_},
                         {"solverLast", d.solverDensityError}};
    j["lastStep"] = {{"dt", d.dt},
                     {"dtLimit", d.dtLimit},
                     {"solverIterations", d.solverIterations},
                     {"divergenceIterations", d.divergenceIterations},
                     {"kineticEnergy", d.kineticEnergy},
                     {"maxSpeed", d.maxSpeed},
                     {"totalMass", d.totalMass}};
#endif
    return j;
}

void SceneRunner::dropDrop(const float center[3], float radius, const float velocity[3]) {
#if MN_HAVE_SPH
    sph::FluidBlock b;
    b.shape = sph::BlockShape::Sphere;
    b.center = {center[0], center[1], center[2]};
    b.radius = radius;
    const std::vector<Vec3f> points = sph::blockPoints(b, sim_->config().spacing, sim_->container());
    if (!points.empty())
        sim_->addParticles(points, Vec3f{velocity[0], velocity[1], velocity[2]}, sph::kLiquid);
#else
    (void)center, (void)radius, (void)velocity;
#endif
}

void SceneRunner::setContainerOffset(const float offset[3], const float velocity[3]) {
#if MN_HAVE_SPH
    const Vec3f base = sim_->config().container.position;
    sim_->container().setLivePose(base + Vec3f{offset[0], offset[1], offset[2]}, Vec3f{},
                                  Vec3f{velocity[0], velocity[1], velocity[2]}, Vec3f{});
#else
    (void)offset, (void)velocity;
#endif
}

void SceneRunner::setLiquidViscosity(float viscosity) {
#if MN_HAVE_SPH
    sim_->phases()[sph::kLiquid].viscosity = viscosity;
#else
    (void)viscosity;
#endif
}

}  // namespace mn::runtime
