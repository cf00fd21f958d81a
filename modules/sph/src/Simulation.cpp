#include "minnaert/sph/Simulation.h"

#include "BoundaryListCache.h"

#include "minnaert/engine/Module.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <type_traits>

namespace mn::sph {

namespace {
bool finite3(Vec3f v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
const char* phaseName(std::uint8_t p) { return p == kLiquid ? "liquid" : (p == kAir ? "air" : "unknown"); }
}  // namespace

float latticeVolume(const Kernels& kernels, float spacing) {
    const int n = int(std::ceil(kernels.supportRadius / spacing)) + 1;
    double sum = 0;
    kernels.dispatch([&](const auto& K) {
        for (int k = -n; k <= n; ++k)
            for (int j = -n; j <= n; ++j)
                for (int i = -n; i <= n; ++i)
                    sum += K.W(float(i * i + j * j + k * k) * spacing * spacing);
        return 0;
    });
    return sum > 0 ? float(1.0 / sum) : spacing * spacing * spacing;
}

Simulation::Simulation(World& world, const SceneConfig& config) : world_(&world), config_(config) { setup(); }

Simulation::Simulation(const SceneConfig& config)
    : ownedWorld_(std::make_unique<World>()), world_(ownedWorld_.get()), config_(config) {
    setup();
}

void Simulation::setup() {
    table_ = &world_->addTable(kParticleTable);
    cols_ = registerParticleColumns(*table_);
    kernels_ = Kernels(config_.kernel, config_.supportRadius());
    // Fluid lists hold 8 rest neighbourhoods (4/3 pi (h/s)^3 each) at most: more means the
    // particles have collapsed onto each other, and the lists would take n^2 memory (a
    // diverged DFSPH dam break took 24 GB before the kernel stopped it); stageGrid reports it.
    const float rest = 4.0f / 3.0f * std::numbers::pi_v<float> * std::pow(kernels_.supportRadius / config_.spacing, 3.0f);
    fluidNb_.limit = std::uint32_t(8.0f * rest) + 64;
    solver_ = makePressureSolver(config_.solver);
    systems_ = stepSystems();
    for (const ForceSpec& f : config_.forces) addForce(makeForce(f));
}

Simulation::~Simulation() = default;

void Simulation::initialize(JobSystem& jobs) {
    if (initialized_) return;
    const float s = config_.spacing;
    // Fluid height for the default WCSPH speed of sound: c = 10 sqrt(2 g H) (Monaghan 1994).
    float top = 0.1f;
    const float floorY = config_.container.position.y;
    for (const FluidBlock& b : config_.fluid) {
        const float y = b.shape == BlockShape::Box ? b.max.y
                                                   : (b.shape == BlockShape::Sphere ? b.center.y + b.radius
                                                                                    : b.center.y + b.height);
        top = std::max(top, y - floorY);
    }
    for (const Drop& d : config_.drops) top = std::max(top, d.center.y + d.radius - floorY);
    const float g = std::max(length(config_.gravity), 1.0f);
    float c = config_.solver.speedOfSound > 0 ? config_.solver.speedOfSound : 10.0f * std::sqrt(2.0f * g * top);
    // Lattice volume V0 = 1 / sum_lattice W: a cubic lattice of spacing s at rest has
    // density exactly rho0 with m = rho0 V0 (instead of rho0 s^3, off by the kernel's
    // lattice-sum error, 1.6 % for poly6 at h = 2 s).
    const float V0 = latticeVolume(kernels_, s);
    for (PhaseParams& p : config_.phases.phase) {
        if (p.particleMass <= 0) p.particleMass = p.restDensity * V0;
        if (p.stiffness <= 0) p.stiffness = c * c;  // p = k (rho - rho0): speed of sound sqrt(k)
    }
    container_.init(jobs, config_.container, s, kernels_, V0);
    for (const FluidBlock& b : config_.fluid) {
        const std::vector<Vec3f> pts = blockPoints(b, s, container_);
        addParticles(pts, b.velocity, b.phase);
    }
    dropDone_.assign(config_.drops.size(), false);
    initialized_ = true;
    gridFresh_ = false;
}

std::size_t Simulation::addParticles(std::span<const Vec3f> positions, Vec3f velocity, std::uint8_t phase) {
    std::vector<Vec3f> v(positions.size(), velocity);
    return addParticles(positions, v, phase);
}

std::size_t Simulation::addParticles(std::span<const Vec3f> positions, std::span<const Vec3f> velocities,
                                     std::uint8_t phase) {
    if (positions.size() != velocities.size())
        throw std::invalid_argument("sph: addParticles needs one velocity per position");
    if (phase >= kPhaseCount) throw std::invalid_argument("sph: addParticles: unknown phase");
    const std::size_t first = table_->add(positions.size());
    const float rho0 = config_.phases[phase].restDensity;
    for (std::size_t k = 0; k < positions.size(); ++k) {
        cols_.position[first + k] = positions[k];
        cols_.velocity[first + k] = velocities[k];
        cols_.density[first + k] = rho0;
        cols_.phase[first + k] = phase;
    }
    gridFresh_ = false;
    return first;
}

void Simulation::addForce(std::unique_ptr<Force> force) {
    std::vector<std::string> writes;
    force->declare(*table_, writes);
    // The declarations reach sph.forces (and, through declaredStepSystems, an engine that
    // registers the step later); after the first step the graph is fixed.
    if (!writes.empty()) extendStepSystem("sph.forces", {}, writes);
    forces_.push_back(std::move(force));
}

void Simulation::addTimeStepLimit(std::string name, std::function<float(const ForceContext&)> limit) {
    extraLimits_.emplace_back(std::move(name), std::move(limit));
}

ForceContext Simulation::context(JobSystem& jobs, float dt) {
    return ForceContext{jobs,     trace_,     *table_,         view(),    config_.phases,
                        kernels_, grid_,      fluidNb_,        boundaryNb_, container_,
                        config_.gravity, config_.spacing, dt, time_,     steps_};
}

// ---------------------------------------------------------------- time step

float Simulation::nextTimeStep(JobSystem& jobs, float maxDt) {
    if (!initialized_) initialize(jobs);
    const ParticleView P = view();
    struct VA {
        float v2 = 0, a2 = 0;
    };
    std::vector<VA> partials;
    const VA m = parallelReduce(
        jobs, "sph.timestep.max", P.count, 8192, VA{}, partials,
        [&](IndexRange r) {
            VA l;
            for (std::size_t i = r.begin; i < r.end; ++i) {
                l.v2 = std::max(l.v2, lengthSquared(P.velocity[i]));
                l.a2 = std::max(l.a2, lengthSquared(P.acceleration[i]));
            }
            return l;
        },
        [](VA a, VA b) { return VA{std::max(a.v2, b.v2), std::max(a.a2, b.a2)}; });
    const TimeStepConfig& T = config_.timeStep;
    const float h = kernels_.supportRadius, s = config_.spacing;
    // Speeds include the container's walls (a shaken container pushes fluid).
    const float vmax = std::max(std::sqrt(m.v2), length(container_.linearVelocity()));
    const float amax = std::max(std::sqrt(m.a2), length(config_.gravity));
    float dt = std::numeric_limits<float>::infinity();
    std::string which = "none";
    auto limit = [&](float v, const std::string& name) {
        if (v < dt) {
            dt = v;
            which = name;
        }
    };
    if (vmax > 0) limit(T.cfl * s / vmax, "cfl");                      // CFL on the particle spacing
    if (amax > 0) limit(T.forceFactor * std::sqrt(h / amax), "force");  // Monaghan 1992
    if (T.gravityFactor > 0 && length(config_.gravity) > 0)
        limit(T.gravityFactor * std::sqrt(s / length(config_.gravity)), "gravity");  // TimeStep.h
    for (std::size_t p = 0; p < kPhaseCount; ++p) {
        const PhaseParams& ph = config_.phases.phase[p];
        if (ph.viscosity > 0 && (p == kLiquid || diag_.phaseCount[p] > 0))
            limit(T.viscosityFactor * h * h * ph.restDensity / ph.viscosity, "viscosity");  // explicit diffusion
    }
    ForceContext ctx = context(jobs, dt);
    limit(solver_->maxTimeStep(ctx, vmax), std::string("solver:") + solver_->name());
    for (const auto& f : forces_) limit(f->maxTimeStep(ctx), std::string("force:") + f->name());
    for (const auto& [name, fn] : extraLimits_) limit(fn(ctx), name);
    if (!T.adaptive) {
        if (T.trustFixed || T.fixedStep < dt) {
            dt = T.fixedStep;
            which = "fixed";
        }
    }
    if (dt > T.maxStep) {
        dt = T.maxStep;
        which = "max";
    }
    if (dt < T.minStep) {
        dt = T.minStep;
        which = "min (limits wanted less)";
    }
    if (maxDt > 0 && dt >= maxDt) {
        dt = maxDt;
        which = "frame end";
    } else if (maxDt > 0 && maxDt < 2 * dt) {
        // No sliver before the frame end: the last two steps share it evenly. A sliver
        // kicks an incompressible solver, which removes the density error in one step
        // whatever its length (v ~ error h / dt: a dam break gained 2x its kinetic
        // energy in one 0.08 ms step and ran away in bench_sweep).
        dt = 0.5f * maxDt;
        which = "frame end (split)";
    }
    diag_.dtLimit = which;
    return dt;
}

void Simulation::step(JobSystem& jobs, float dt) {
    if (!(dt > 0) || !std::isfinite(dt)) {
        std::ostringstream s;
        s << "sph: step " << steps_ << ": time step must be positive and finite, got " << dt;
        throw SimulationError(s.str());
    }
    if (!initialized_) initialize(jobs);
    SystemContext ctx{jobs, *world_, trace_, timings_, time_, dt, steps_, 0};
    if (!graph_) {
        graph_ = std::make_unique<JobGraph>();
        for (const SystemDesc& d : systems_) {
            for (const auto* list : {&d.reads, &d.writes})
                for (const std::string& r : *list) graph_->declareResource(r);
            graph_->add(d);
        }
        graph_->setContext(&ctx);
        graph_->build();
    }
    graph_->setContext(&ctx);
    // Declaration order is a valid serial order (JobGraph.h); the stages are a chain.
    for (std::size_t i = 0; i < graph_->size(); ++i) graph_->runNode(i);
    graph_->setContext(nullptr);
}

float Simulation::stepAdaptive(JobSystem& jobs, float maxDt) {
    const float dt = nextTimeStep(jobs, maxDt);
    step(jobs, dt);
    return dt;
}

int Simulation::advance(JobSystem& jobs, double duration) {
    const double end = time_ + duration;
    int n = 0;
    while (end - time_ > 1e-9) {
        const double remaining = end - time_;
        const float dt = nextTimeStep(jobs, float(remaining));  // no sliver at the end
        step(jobs, dt);
        if (++n > config_.timeStep.maxSubsteps) {
            std::ostringstream s;
            s << "sph: step " << steps_ << ": more than " << config_.timeStep.maxSubsteps
              << " substeps for one advance of " << duration << " s (last dt " << dt << " s, limited by "
              << diag_.dtLimit << ")";
            throw SimulationError(s.str());
        }
    }
    return n;
}

// ---------------------------------------------------------------- systems

namespace {
// Column resources of the "particles" table (Particles.h) and the module's own.
constexpr const char* kTable = "particles";
const char *const kPos = "particles.position", *const kVel = "particles.velocity",
                  *const kAcc = "particles.acceleration", *const kRho = "particles.density",
                  *const kP = "particles.pressure", *const kPhase = "particles.phase",
                  *const kKappa = "particles.sph.kappa", *const kKappaV = "particles.sph.kappaV";
}  // namespace

const std::vector<std::string>& Simulation::stepResources() {
    static const std::vector<std::string> r = {kTable, kPos,   kVel,       kAcc,           kRho,
                                               kP,     kPhase, kKappa,     kKappaV,        "sph.grid",
                                               "sph.container", "sph.diagnostics"};
    return r;
}

std::vector<SystemDesc> Simulation::stepSystems() {
    Simulation* sim = this;
    // The stages before sph.integrate take a ParticleView or a ForceContext (pointers to
    // every SPH column), so each declares all six; which are writes follows the code
    // (the solvers' passes: WCSPH.cpp, DFSPH.cpp).
    return {
        // Drops due now, the reorder by cell: adds and permutes rows.
        {"sph.emit", {}, {kTable}, [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stageEmit(c.jobs);
         }},
        {"sph.grid", {kTable, kPos, kPhase}, {"sph.grid", "sph.container"},
         [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stageGrid(c.jobs);
         }},
        // Density, then the solver's per-step factors (DFSPH alpha, WCSPH pressure).
        {"sph.density", {kTable, kPos, kVel, kAcc, kPhase, "sph.grid", "sph.container"}, {kRho, kP, kKappa, kKappaV},
         [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stageDensity(c.jobs);
         }},
        {"sph.forces", {kTable, kPos, kVel, kRho, kP, kPhase, "sph.grid", "sph.container"}, {kAcc},
         [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stageForces(c.jobs, float(c.dt));
         }},
        // v += dt a, then the divergence solve.
        {"sph.divergence", {kTable, kPos, kAcc, kRho, kPhase, "sph.grid", "sph.container"}, {kVel, kP, kKappaV},
         [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stageDivergence(c.jobs, float(c.dt));
         }},
        {"sph.pressure", {kTable, kPos, kRho, kPhase, "sph.grid", "sph.container"}, {kVel, kAcc, kP, kKappa},
         [sim](SystemContext& c) {
             if (!sim->coasts(float(c.dt))) sim->stagePressure(c.jobs, float(c.dt));
         }},
        {"sph.integrate", {kTable, kAcc, kRho, kP, kPhase}, {kPos, kVel, "sph.container", "sph.diagnostics"},
         [sim](SystemContext& c) { sim->stageIntegrate(c.jobs, float(c.dt)); }},
    };
}

void Simulation::addStepSystem(SystemDesc system) {
    if (graph_) throw SimulationError("sph: step system '" + system.name + "' added after the first step");
    systems_.push_back(std::move(system));
}

void Simulation::extendStepSystem(const std::string& name, const std::vector<std::string>& reads,
                                  const std::vector<std::string>& writes) {
    if (graph_) throw SimulationError("sph: step system '" + name + "' extended after the first step");
    for (SystemDesc& d : systems_)
        if (d.name == name) return extendAccess(d, reads, writes);
    throw SimulationError("sph: no step system '" + name + "' to extend");
}

StageTimes Simulation::stageTimes() const {
    StageTimes t;
    for (const StepTimings::Entry& e : timings_.entries()) {
        if (e.name == "sph.emit") t.emit = e.totalMs;
        else if (e.name == "sph.grid") t.grid = e.totalMs;
        else if (e.name == "sph.density") t.density = e.totalMs;
        else if (e.name == "sph.forces") t.forces = e.totalMs;
        else if (e.name == "sph.divergence") t.divergence = e.totalMs;
        else if (e.name == "sph.pressure") t.pressure = e.totalMs;
        else if (e.name == "sph.integrate") {
            t.integrate = e.totalMs;
            t.steps = e.runs;
        }
    }
    return t;
}

// ---------------------------------------------------------------- stages

void Simulation::reorder(JobSystem& jobs) {
    grid_.build(jobs, cols_.position.span(), kernels_.supportRadius);
    table_->permute(grid_.sortedIndices());
    grid_.renumberAfterPermute();
    gridFresh_ = true;
}

void Simulation::stageEmit(JobSystem& jobs) {
    if (!initialized_) initialize(jobs);
    for (std::size_t d = 0; d < config_.drops.size(); ++d) {
        if (dropDone_[d] || config_.drops[d].time > time_ + 1e-9) continue;
        const Drop& drop = config_.drops[d];
        FluidBlock b;
        b.shape = BlockShape::Sphere;
        b.center = drop.center;
        b.radius = drop.radius;
        const std::vector<Vec3f> pts = blockPoints(b, config_.spacing, container_);
        addParticles(pts, drop.velocity, kLiquid);
        diag_.spawned += pts.size();
        dropDone_[d] = true;
    }
    const int every = config_.solver.reorderInterval;
    if (every > 0 && steps_ % std::uint64_t(every) == 0 && table_->size() > 0) reorder(jobs);
}

void Simulation::stageGrid(JobSystem& jobs) {
    container_.update(jobs, time_);
    struct {
        std::size_t count;
        const Vec3f* position;
        const std::uint8_t* phase;
    } const P{cols_.position.size(), cols_.position.data(), cols_.phase.data()};  // what sph.grid reads
    if (!gridFresh_) grid_.build(jobs, std::span<const Vec3f>(P.position, P.count), kernels_.supportRadius);
    gridFresh_ = false;
    if (published_) {
        PointGridView& v = *published_;
        v.table = table_;
        v.cellSize = grid_.cellSize();
        v.origin = grid_.origin();
        v.dims = {grid_.dims().x, grid_.dims().y, grid_.dims().z};
        v.cellBegin = grid_.cellOffsets();
        v.sortedRows = grid_.sortedIndices();
        v.builtPositions = grid_.sortedPositions();
        v.rowsVersion = table_->rowsVersion();
        v.step = steps_;
    }
    buildFluidNeighbours(jobs, grid_, P.phase, config_.phases, kernels_.supportRadius, fluidNb_);
    if (fluidNb_.overflow > 0) {
        std::ostringstream s;
        s << "sph: step " << steps_ << " (t = " << time_ << " s, time step chosen by " << diag_.dtLimit
          << "): a particle has " << fluidNb_.overflow << " neighbours within h = "
          << kernels_.supportRadius << " m, more than 8 rest neighbourhoods (" << fluidNb_.limit
          << "): the particles have collapsed onto each other, the run has blown up (solver "
          << solver_->name() << "; a smaller timeStep.max or solver.relaxation may hold it)";
        throw SimulationError(s.str());
    }
    localScratch_.resize(P.count);
    const RigidTransform& T = container_.transform();
    jobs.parallelFor("sph.grid.toLocal", P.count, 8192, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) localScratch_[i] = T.applyInverse(P.position[i]);
    });
    // The same lists as buildBoundaryNeighbours' fresh search (BoundaryListCache.h), with
    // candidates kept per row while it moves less than h / 8 (the fastest skin measured).
    if (!boundaryCache_) boundaryCache_ = std::make_unique<BoundaryListCache>();
    boundaryCache_->build(jobs, container_.boundaryGrid(), container_.boundary().local, localScratch_, *table_,
                          kernels_.supportRadius, 0.125f * kernels_.supportRadius, boundaryNb_);
}

void Simulation::computeDensity(JobSystem& jobs) {
    const ParticleView P = view();
    float mass[kPhaseCount], rho0[kPhaseCount];
    for (std::size_t p = 0; p < kPhaseCount; ++p) {
        mass[p] = config_.phases.phase[p].particleMass;
        rho0[p] = config_.phases.phase[p].restDensity;
    }
    const BoundaryParticles& B = container_.boundary();
    const bool number = config_.solver.densityEstimate == DensityEstimate::Number;
    std::uint8_t only = kLiquid;
    const bool uniform = singlePhase(P, &only);
    kernels_.dispatch([&](const auto& K) {
        const float W0 = K.W0();
        auto body = [&](IndexRange r, auto uniformTag) {
            constexpr bool kUniform = decltype(uniformTag)::value;
            const float mOnly = mass[only];
            // Kernel values in a separate loop the compiler vectorises, summed in list
            // order (the same operations in the same order as one loop over j).
            PairScratch S(fluidNb_.stride);
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const Vec3f xi = P.position[i];
                const std::uint8_t pi = P.phase[i];
                const auto list = fluidNb_.of(i);
                const std::size_t m = list.size();
                {
                    // |x_i - x_j|^2 as the list build computed it (this step's positions).
                    const float* __restrict r2 = fluidNb_.distances2Of(i).data();
                    float* __restrict w = S.b;
                    for (std::size_t t = 0; t < m; ++t) w[t] = K.W(r2[t]);
                }
                float rho;
                if (number) {
                    // Solenthaler & Pajarola 2008, eq. 4: rho_i = m_i sum_j W_ij.
                    float sum = W0;
                    for (std::size_t t = 0; t < m; ++t) sum += S.b[t];
                    rho = mass[pi] * sum;
                } else {
                    // Thesis 3.3: rho_i = sum_j m_j W_ij (self included).
                    rho = mass[pi] * W0;
                    for (std::size_t t = 0; t < m; ++t) rho += (kUniform ? mOnly : mass[P.phase[list[t]]]) * S.b[t];
                }
                // Walls: Akinci 2012, eq. 6: + sum_b rho0_i V_b W_ib.
                float wall = 0;
                for (const std::uint32_t b : boundaryNb_.of(i)) wall += B.volume[b] * K.W(lengthSquared(xi - B.position[b]));
                P.density[i] = rho + rho0[pi] * wall;
            }
        };
        jobs.parallelFor("sph.density", P.count, 512, [&](IndexRange r, unsigned) {
            if (uniform) body(r, std::true_type{});
            else body(r, std::false_type{});
        });
        return 0;
    });
}

void Simulation::stageDensity(JobSystem& jobs) {
    computeDensity(jobs);
    ForceContext ctx = context(jobs, 0);
    solver_->prepare(ctx);
}

void Simulation::stageForces(JobSystem& jobs, float dt) {
    ForceContext ctx = context(jobs, dt);
    Vec3f* a = ctx.particles.acceleration;
    jobs.parallelFor("sph.forces.clear", ctx.particles.count, 16384, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) a[i] = Vec3f{};
    });
    for (const auto& f : forces_) f->apply(ctx);
}

void Simulation::stageDivergence(JobSystem& jobs, float dt) {
    ForceContext ctx = context(jobs, dt);
    const ParticleView P = ctx.particles;
    jobs.parallelFor("sph.predictVelocity", P.count, 16384, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) P.velocity[i] += P.acceleration[i] * dt;
    });
    solver_->divergenceSolve(ctx);
}

void Simulation::stagePressure(JobSystem& jobs, float dt) {
    ForceContext ctx = context(jobs, dt);
    solver_->pressureSolve(ctx);
}

void Simulation::stageIntegrate(JobSystem& jobs, float dt) {
    container_.update(jobs, time_ + dt);
    const ParticleView P = view();
    const RigidTransform& T = container_.transform();
    const float margin = 0.25f * config_.spacing;
    float mass[kPhaseCount], rho0[kPhaseCount];
    for (std::size_t p = 0; p < kPhaseCount; ++p) {
        mass[p] = config_.phases.phase[p].particleMass;
        rho0[p] = config_.phases.phase[p].restDensity;
    }
    struct Acc {
        double kinetic = 0, mass = 0, errSum = 0;
        float maxSpeed = 0, maxErr = 0;
        std::size_t projected = 0, lost = 0, liquid = 0;
        std::array<std::size_t, kPhaseCount> phaseCount{};
        std::size_t bad = std::numeric_limits<std::size_t>::max();
    };
    std::vector<Acc> partials;
    const Acc acc = parallelReduce(
        jobs, "sph.integrate", P.count, 4096, Acc{}, partials,
        [&](IndexRange r) {
            Acc l;
            for (std::size_t i = r.begin; i < r.end; ++i) {
                Vec3f v = P.velocity[i];
                Vec3f x = P.position[i] + v * dt;  // symplectic Euler
                if (!finite3(x) || !finite3(v) || !std::isfinite(P.density[i])) {
                    l.bad = std::min(l.bad, i);
                    continue;
                }
                if (container_.keepInside(x, v, margin)) ++l.projected;
                if (!container_.insideLocal(T.applyInverse(x), -1e-4f * config_.spacing)) ++l.lost;
                P.position[i] = x;
                P.velocity[i] = v;
                const std::uint8_t ph = P.phase[i];
                const float m = mass[ph];
                const float v2 = lengthSquared(v);
                l.kinetic += 0.5 * double(m) * double(v2);
                l.mass += m;
                l.maxSpeed = std::max(l.maxSpeed, v2);
                if (ph < kPhaseCount) ++l.phaseCount[ph];
                if (ph == kLiquid) {
                    const float e = std::max(P.density[i] / rho0[ph] - 1.0f, 0.0f);
                    l.errSum += e;
                    l.maxErr = std::max(l.maxErr, e);
                    ++l.liquid;
                }
            }
            return l;
        },
        [](Acc a, const Acc& b) {
            a.kinetic += b.kinetic;
            a.mass += b.mass;
            a.errSum += b.errSum;
            a.maxSpeed = std::max(a.maxSpeed, b.maxSpeed);
            a.maxErr = std::max(a.maxErr, b.maxErr);
            a.projected += b.projected;
            a.lost += b.lost;
            a.liquid += b.liquid;
            for (std::size_t p = 0; p < kPhaseCount; ++p) a.phaseCount[p] += b.phaseCount[p];
            a.bad = std::min(a.bad, b.bad);
            return a;
        });
    if (acc.bad != std::numeric_limits<std::size_t>::max()) {
        const std::size_t i = acc.bad;
        std::ostringstream s;
        s << "sph: step " << steps_ << " (t = " << time_ << " s, dt = " << dt << " s): particle row " << i
          << " (entity " << table_->entityAt(i).index << ", " << phaseName(P.phase[i])
          << ") became non-finite: position (" << P.position[i].x << ", " << P.position[i].y << ", "
          << P.position[i].z << "), velocity (" << P.velocity[i].x << ", " << P.velocity[i].y << ", "
          << P.velocity[i].z << "), density " << P.density[i] << " (solver " << solver_->name() << ")";
        throw SimulationError(s.str());
    }
    time_ += dt;
    ++steps_;
    diag_.step = steps_;
    diag_.time = time_;
    diag_.dt = dt;
    diag_.kineticEnergy = acc.kinetic;
    diag_.totalMass = acc.mass;
    diag_.maxSpeed = std::sqrt(acc.maxSpeed);
    diag_.avgDensityError = acc.liquid ? float(acc.errSum / double(acc.liquid)) : 0.0f;
    diag_.maxDensityError = acc.maxErr;
    diag_.count = P.count;
    diag_.phaseCount = acc.phaseCount;
    diag_.projected = acc.projected;
    diag_.lost = acc.lost;
    diag_.solverIterations = solver_->stats().iterations;
    diag_.divergenceIterations = solver_->stats().divergenceIterations;
    diag_.solverIterationsTotal += std::uint64_t(std::max(diag_.solverIterations, 0));
    diag_.divergenceIterationsTotal += std::uint64_t(std::max(diag_.divergenceIterations, 0));
    diag_.solverDensityError = solver_->stats().densityError;
}

}  // namespace mn::sph
