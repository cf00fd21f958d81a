#include "CaseRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/twophase/TwoPhase.h"

#if MN_SWEEP_HAVE_BUBBLES
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleTracker.h"
#include "minnaert/bubbles/BubblesConfig.h"
#include "minnaert/bubbles/SubgridBubbles.h"
#endif
#if MN_SWEEP_HAVE_SURFACE
#include "minnaert/surface/SurfaceExtractor.h"
#endif

namespace mn::bench {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Mechanical energy of the fluid: kinetic (from the step's diagnostics) plus
// potential m |g| (y - floor), liquid and air.
double potentialEnergy(sph::Simulation& sim) {
    const sph::ParticleView P = sim.view();
    const auto& phases = sim.config().phases;
    const double g = length(sim.config().gravity);
    const double floorY = sim.config().container.position.y;
    double e = 0;
    for (std::size_t i = 0; i < P.count; ++i) e += double(phases[P.phase[i]].particleMass) * g * (P.position[i].y - floorY);
    return e;
}

struct StateSummary {
    double kinetic = 0;
    double maxSpeed = 0;  // NaN when any velocity is not finite
    double liquidKinetic = 0, maxLiquidSpeed = 0;
};
StateSummary summarize(sph::Simulation& sim) {
    const sph::ParticleView P = sim.view();
    const auto& phases = sim.config().phases;
    StateSummary s;
    double v2max = 0, v2liquid = 0;
    bool finite = true;
    for (std::size_t i = 0; i < P.count; ++i) {
        const double v2 = lengthSquared(P.velocity[i]);
        finite = finite && std::isfinite(v2);
        const double e = 0.5 * phases[P.phase[i]].particleMass * v2;
        s.kinetic += e;
        v2max = std::max(v2max, v2);
        if (P.phase[i] == sph::kLiquid) s.liquidKinetic += e, v2liquid = std::max(v2liquid, v2);
    }
    s.maxSpeed = finite ? std::sqrt(v2max) : NAN;
    s.maxLiquidSpeed = finite ? std::sqrt(v2liquid) : NAN;
    return s;
}

double kineticEnergy(sph::Simulation& sim) {
    const sph::ParticleView P = sim.view();
    const auto& phases = sim.config().phases;
    double e = 0;
    for (std::size_t i = 0; i < P.count; ++i) e += 0.5 * phases[P.phase[i]].particleMass * lengthSquared(P.velocity[i]);
    return e;
}

// Tank: hydrostatic pressure error, time-averaged over the second half of the
// run (a tank started from a lattice at rest oscillates; its mean state is the
// hydrostatic one). Per sample, liquid particles deeper than h are binned by
// depth d below the simulated free surface (highest liquid particle + s/2) in
// bins one spacing thick; at the end, error = mean over bins of
// |<p> - rho0 g <d>| / (rho0 g <H>).
class HydroAverage {
public:
    void add(sph::Simulation& sim) {
        const sph::ParticleView P = sim.view();
        const float s = sim.config().spacing, h = sim.supportRadius();
        const float floorY = sim.config().container.position.y;
        float top = -INFINITY;
        for (std::size_t i = 0; i < P.count; ++i)
            if (P.phase[i] == sph::kLiquid) top = std::max(top, P.position[i].y);
        top += 0.5f * s;
        if (!std::isfinite(top)) return;
        heightSum_ += top - floorY;
        ++samples_;
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] != sph::kLiquid) continue;
            const double d = top - P.position[i].y;
            if (d <= h) continue;
            const std::size_t bin = std::size_t(d / s);
            if (bin >= p_.size()) p_.resize(bin + 1), d_.resize(bin + 1), n_.resize(bin + 1);
            p_[bin] += P.pressure[i];
            d_[bin] += d;
            ++n_[bin];
        }
    }
    double error(double rho0, double g) const {
        if (samples_ == 0) return NAN;
        const double H = heightSum_ / double(samples_);
        double sum = 0;
        int bins = 0;
        for (std::size_t b = 0; b < p_.size(); ++b) {
            if (n_[b] == 0) continue;
            sum += std::abs(p_[b] / double(n_[b]) - rho0 * g * d_[b] / double(n_[b]));
            ++bins;
        }
        return bins && H > 0 ? sum / (double(bins) * rho0 * g * H) : NAN;
    }
    // (mean depth, mean pressure) per bin.
    std::vector<std::pair<double, double>> profile() const {
        std::vector<std::pair<double, double>> out;
        for (std::size_t b = 0; b < p_.size(); ++b)
            if (n_[b]) out.push_back({d_[b] / double(n_[b]), p_[b] / double(n_[b])});
        return out;
    }

private:
    std::vector<double> p_, d_;
    std::vector<long> n_;
    double heightSum_ = 0;
    long samples_ = 0;
};

bool isNonFiniteMessage(const std::string& m) {
    return m.find("non-finite") != std::string::npos || m.find("nan") != std::string::npos ||
           m.find("inf") != std::string::npos;
}

}  // namespace

CaseResult runCase(const CaseSpec& spec, const StepObserver& onStep, const std::function<bool()>& done,
                   const StartHook& onStart) {
    CaseResult R;
    R.spec = spec;
    const nlohmann::json scene = sceneJson(spec);
    ConfigReader reader =
        ConfigReader::fromString(scene.dump(), spec.sceneFile.empty() ? "bench_sweep:" + spec.scene : spec.sceneFile);
    sph::SceneConfig config = sph::readSphConfig(reader);
    sph::twophase::AirConfig air = sph::twophase::readAirConfig(reader);
    // The time-step factor multiplies the step the adaptive controller chooses
    // (every limit at once: CFL, force, viscosity, the solver's and the air's),
    // applied in the loop below; 1 = the modules' defaults.
    config.timeStep.maxSubsteps = 1 << 30;  // this loop steps one at a time; the wall limit guards it
    try {
        sph::twophase::configurePhases(air, config);
    } catch (const ConfigError& e) {  // e.g. dfsph with air: the scene is rejected, nothing runs
        R.verdict = Verdict::Stalled;
        R.reason = std::string("rejected: ") + e.what();
        return R;
    }

    std::unique_ptr<JobSystem> jobs = makeJobSystem(spec.threads);
    sph::Simulation sim(config);
    sph::twophase::TwoPhase twoPhase(sim, air);
    StabilityCriteria criteria;
    if (spec.settleTime > 0) {
        // Rest check: calm when no liquid particle moves faster than calmSpeed after the
        // settle time; its energy has decayed below that of the whole liquid at 5 mm/s.
        criteria.settleTime = spec.settleTime;
        criteria.calmSpeed = spec.calmSpeed;
        criteria.calmEnergy = 0.5 * sceneBudget(spec).mass * 5e-3 * 5e-3;
    }
    StabilityClassifier classifier(sceneBudget(spec), criteria);

#if MN_SWEEP_HAVE_BUBBLES
    std::unique_ptr<bubbles::BubbleClusterer> clusterer;
    std::unique_ptr<bubbles::BubbleTracker> tracker;
    std::unique_ptr<bubbles::SubgridBubbles> subgrid;
    std::vector<bubbles::BubbleEvent> events;
    auto makeClusterer = [&] {
        bubbles::ClusterConfig cc;
        cc.cellSize = sim.supportRadius();
        cc.airParticleVolume = float(spec.spacing * spec.spacing * spec.spacing);
        return std::make_unique<bubbles::BubbleClusterer>(cc);
    };
    if (spec.bubbles || spec.subgrid) {
        clusterer = makeClusterer();
        tracker = std::make_unique<bubbles::BubbleTracker>();
        if (spec.subgrid) {
            // The scene's own bubbles and acoustics keys (medium, gravity, subgrid), as the
            // sandbox reads them; particle volumes from the spec's spacing.
            ConfigReader bubblesReader = ConfigReader::fromString(scene.dump(), reader.source());
            bubbles::BubblesConfig bc = bubbles::readBubblesConfig(bubblesReader);
            bubbles::applySpacing(bc, float(spec.spacing));
            subgrid = std::make_unique<bubbles::SubgridBubbles>(bc.subgrid);
        }
    }
    std::vector<Entity> ids;
#endif
#if MN_SWEEP_HAVE_SURFACE
    std::unique_ptr<surface::SurfaceExtractor> extractor;
    surface::Mesh mesh;
    if (spec.surface) extractor = std::make_unique<surface::SurfaceExtractor>(surface::makeSettings({}, spec.spacing));
#endif

    double densitySum = 0;
    std::uint64_t densitySteps = 0;
    double stepSeconds = 0;
    HydroAverage hydro;
    double particleSteps = 0;
    double observerSeconds = 0;  // measurement outside the cost
    const bool hydrostatic = spec.scene == "tank" || spec.hydrostatic;
    try {
        twoPhase.initialize(*jobs);
        if (onStart) onStart(sim);
        R.energyStart = kineticEnergy(sim) + potentialEnergy(sim);
        const Clock::time_point wall0 = Clock::now();
        double t = 0;
        bool finished = false;
        while (spec.duration - t > 1e-9 && classifier.stable() && !finished) {
            const double frameEnd = std::min(spec.duration, t + spec.frame);
            while (frameEnd - sim.time() > 1e-9 && classifier.stable() && !finished) {
                const Clock::time_point s0 = Clock::now();
                const std::size_t n = sim.particleCount();
                // TwoPhase::stepAdaptive with the factor: nextTimeStep, then step (with twophase.afterStep).
                const double remaining = frameEnd - sim.time();
                const double f = spec.fixedStep > 0 ? 1.0 : spec.dtFactor;
                const float dt = std::min(float(f * sim.nextTimeStep(*jobs, float(remaining / f))), float(remaining));
                sim.step(*jobs, dt);
                stepSeconds += secondsSince(s0);
                const sph::twophase::TwoPhaseDiagnostics& air2 = twoPhase.diagnostics();
                R.maxVoids = std::max(R.maxVoids, air2.voids);
                if (std::isnan(R.firstEntrainment) && (air2.airCreated > 0 || air2.entrainedSubgrid > 0))
                    R.firstEntrainment = sim.time();
                particleSteps += double(n);
                const Clock::time_point o0 = Clock::now();
                if (onStep) onStep(sim);
                if (done) finished = done();
                observerSeconds += secondsSince(o0);
                const sph::Diagnostics& d = sim.diagnostics();
                StepSample sample;
                sample.step = d.step;
                sample.time = d.time;
                sample.dt = d.dt;
                // Kinetic energy and top speed after the whole step: the SPH
                // diagnostics see air velocities before TwoPhase's coupling replaces them.
                const StateSummary st = summarize(sim);
                sample.kineticEnergy = st.kinetic;
                sample.maxSpeed = st.maxSpeed;
                sample.lost = d.lost;
                sample.liquidKineticEnergy = st.liquidKinetic;
                sample.maxLiquidSpeed = st.maxLiquidSpeed;
                classifier.observe(sample);
                if (hydrostatic && sim.time() >= 0.5 * spec.duration) {
                    const Clock::time_point h0 = Clock::now();
                    hydro.add(sim);
                    observerSeconds += secondsSince(h0);
                }
                densitySum += d.avgDensityError;
                ++densitySteps;
                R.maxDensityError = std::max(R.maxDensityError, double(d.maxDensityError));
                if (secondsSince(wall0) > spec.wallLimit) {
                    classifier.observeError("wall-time limit of " + std::to_string(int(spec.wallLimit)) +
                                                " s reached (time step too small)",
                                            false);
                }
            }
            t = sim.time();
#if MN_SWEEP_HAVE_BUBBLES
            if (clusterer && classifier.stable()) {
                const Clock::time_point b0 = Clock::now();
                const sph::ParticleColumns& c = sim.columns();
                bubbles::ClusterInput in{c.position.span(), c.phase.span(), c.velocity.span(), c.pressure.span()};
                bubbles::BubbleSet& set = const_cast<bubbles::BubbleSet&>(clusterer->cluster(*jobs, in));
                ids.resize(sim.particleCount());
                for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = sim.table().entityAt(i);
                events.clear();
                tracker->update(t, set, ids, events);
                if (subgrid) {
                    subgrid->update(*jobs, t, spec.frame, *clusterer, c.position.span(), ids, events);
                    for (const bubbles::Impact& im : subgrid->impacts())
                        R.impacts.push_back({im.time, im.speed, im.diameter, im.numbers.froude, im.numbers.weber,
                                             int(im.regime), im.spawned});
                }
                for (const auto& e : events) {
                    ++R.bubbleEvents;
                    if (e.kind == bubbles::BubbleEventKind::Created && (e.flags & bubbles::kSubgrid))
                        ++R.subgridSpawned;
                }
                R.bubblesMs += 1e3 * secondsSince(b0);
            }
#endif
#if MN_SWEEP_HAVE_SURFACE
            if (extractor && classifier.stable()) {
                const Clock::time_point s0 = Clock::now();
                const sph::ParticleColumns& c = sim.columns();
                std::vector<std::uint8_t> liquid(sim.particleCount());
                for (std::size_t i = 0; i < liquid.size(); ++i) liquid[i] = c.phase[i] == sph::kLiquid;
                surface::Particles p{c.position.span(), {}, liquid};
                extractor->extract(*jobs, p, mesh);
                R.surfaceTriangles = mesh.triangleCount();
                R.surfaceMs += 1e3 * secondsSince(s0);
            }
#endif
        }
        R.wallSeconds = secondsSince(wall0) - observerSeconds;
        if (!finished) classifier.finish();
    } catch (const sph::SimulationError& e) {
        classifier.observeError(e.what(), isNonFiniteMessage(e.what()));
    }

    R.airCreated = twoPhase.diagnostics().airCreated;
    R.voidsHandedOver = twoPhase.diagnostics().entrainedSubgrid;
    R.verdict = classifier.verdict();
    R.reason = classifier.reason();
    if (spec.settleTime > 0) R.calmMaxSpeed = classifier.calmMaxSpeed();
    R.simulatedSeconds = sim.time();
    R.steps = sim.stepCount();
    R.particles = sim.particleCount();
    const sph::ParticleView P = sim.view();
    double airY = 0;
    for (std::size_t i = 0; i < P.count; ++i) {
        if (P.phase[i] == sph::kLiquid) {
            ++R.liquid;
            if (std::isfinite(P.position[i].x)) R.frontX = std::isnan(R.frontX) ? P.position[i].x : std::max(R.frontX, double(P.position[i].x));
        } else {
            ++R.air;
            airY += P.position[i].y;
        }
    }
    if (R.air) R.airCentroidY = airY / double(R.air);
    if (spec.scene != "dambreak") R.frontX = NAN;
    if (spec.scene != "bubble") R.airCentroidY = NAN;
    R.costPerSimSecond = R.simulatedSeconds > 0 ? R.wallSeconds / R.simulatedSeconds : NAN;
    R.usPerParticleStep = particleSteps > 0 ? 1e6 * stepSeconds / particleSteps : NAN;
    R.meanDt = R.steps ? R.simulatedSeconds / double(R.steps) : NAN;
    if (R.steps) {
        R.meanSolverIterations = double(sim.diagnostics().solverIterationsTotal) / double(R.steps);
        R.meanDivergenceIterations = double(sim.diagnostics().divergenceIterationsTotal) / double(R.steps);
    }
    R.avgDensityError = densitySteps ? densitySum / double(densitySteps) : NAN;
    if (R.verdict == Verdict::Stable) {
        R.energyEnd = kineticEnergy(sim) + potentialEnergy(sim);
        const EnergyBudget b = sceneBudget(spec);
        R.energyDrift = (R.energyEnd - R.energyStart) / (b.mass * b.gravity * fluidHeight(spec));
        if (hydrostatic) {
            R.hydroError = hydro.error(sim.config().phases[sph::kLiquid].restDensity, length(sim.config().gravity));
            R.hydroProfile = hydro.profile();
        }
#if MN_SWEEP_HAVE_BUBBLES
        if (spec.scene == "bubble" || spec.scene == "drop") {
            auto c = makeClusterer();
            const sph::ParticleColumns& cols = sim.columns();
            const bubbles::BubbleSet& set =
                c->cluster(*jobs, {cols.position.span(), cols.phase.span(), cols.velocity.span(), cols.pressure.span()});
            R.bubbleCount = int(set.bubbles.size());
            double sum = 0;
            for (const auto& b : set.bubbles) {
                sum += b.radiusVolume;
                R.maxBubbleRadius = std::max(R.maxBubbleRadius, double(b.radiusVolume));
            }
            R.meanBubbleRadius = set.bubbles.empty() ? 0 : sum / double(set.bubbles.size());
        }
#endif
    } else {
        R.energyDrift = NAN;
    }
    return R;
}

}  // namespace mn::bench
