#include "minnaert/sph/twophase/TwoPhase.h"

#include "minnaert/engine/Module.h"

#include <algorithm>
#include <cmath>

#include "minnaert/sph/twophase/Buoyancy_Thesis.h"
#include "minnaert/sph/twophase/SurfaceTension_Thesis.h"

namespace mn::sph::twophase {

void configurePhases(AirConfig& air, SceneConfig& sph) {
    const bool dfsph = sph.solver.method == "dfsph";
    // The air's motion: in the DFSPH projection (number densities, added-mass inertia), or
    // the weakly compressible solvers' drag / thesis coupling (AirCoupling.h).
    if (!air.coupling.modelGiven) air.coupling.model = dfsph ? CouplingModel::Projection : CouplingModel::Drag;
    if (air.enabled && dfsph && air.coupling.model != CouplingModel::Projection)
        throw ConfigError(std::string("air.coupling.model \"") + couplingModelName(air.coupling.model) +
                          "\" is for the weakly compressible solvers (\"wcsph\", \"tait\"); with \"dfsph\" the air "
                          "moves in the projection: use \"projection\" (docs/TWOPHASE.md)");
    if (air.enabled && !dfsph && air.coupling.model == CouplingModel::Projection)
        throw ConfigError("air.coupling.model \"projection\" needs solver.method \"dfsph\" (the air moves in its "
                          "projection); \"wcsph\" and \"tait\" take \"drag\" or \"thesis\" (docs/TWOPHASE.md)");
    if (air.enabled)
        for (const ForceSpec& f : sph.forces)
            if (f.method == "surfaceTension")
                throw ConfigError("liquid.surfaceTension is the tension of a scene without air; with an \"air\" "
                                  "section set air.surfaceTension (docs/TWOPHASE.md)");
    PhaseParams& a = sph.phases[kAir];
    a.restDensity = air.restDensity;
    a.viscosity = air.viscosity;
    a.particleMass = air.particleMass;  // 0: rho0 V0 (Simulation::initialize)
    a.stiffness = air.stiffness;        // 0: matched in TwoPhase::initialize
    a.colour = 0.0f;                    // 3.15
    sph.phases[kLiquid].colour = 1.0f;
    // Density at the interface from the number density (Solenthaler & Pajarola
    // 2008): an air particle among liquid gets rho ~ rho0_air instead of the
    // liquid's density (the thesis's "overestimated density"), and liquid next to
    // air no density deficit. Required with real air: the mass estimate would
    // give an air particle in water ~829 times its rest density.
    if (air.enabled) sph.solver.densityEstimate = DensityEstimate::Number;
    // Air-air pairs in the neighbour lists: the number density of an air particle counts
    // the air around it, so the air of a bubble holds the bubble's volume (the projection,
    // and the drag coupling's gas pressure). Table 3.1 (air-air: no force) still holds for
    // the thesis model, which keeps them out.
    if (air.enabled && air.coupling.model != CouplingModel::Thesis) sph.phases.interacts[kAir][kAir] = true;
}

TwoPhase::TwoPhase(Simulation& sim, const AirConfig& config)
    : sim_(sim), config_(config), coupling_(config_), lifecycle_(config_) {
    sim_.addStepSystem(stepSystem());
    if (!config_.enabled) return;
    // Forces after the scene's own (gravity, viscosity): colour field + 3.18, 3.21, and (drag,
    // thesis) the record of the step's start state for the coupling. Added here, before an
    // engine registers the step, so that their Force::declare reaches sph.forces.
    sim_.addForce(std::make_unique<SurfaceTension_Thesis>(config_.surfaceTension, config_.surfaceThreshold,
                                                         config_.wallColour,
                                                         config_.curvatureDivergence ? Curvature::Divergence
                                                                                     : Curvature::Laplacian));
    if (config_.buoyancy > 0) sim_.addForce(std::make_unique<Buoyancy_Thesis>(config_.buoyancy));
    if (config_.coupling.model != CouplingModel::Projection) sim_.addForce(std::make_unique<AirStepStart>(config_));
}

const std::vector<std::string>& TwoPhase::resources() {
    static const std::vector<std::string> r = {
        "particles.twophase.colour",        "particles.twophase.colourNormal",  "particles.twophase.colourLaplacian",
        "particles.twophase.startPosition", "particles.twophase.startVelocity", "twophase.diagnostics",
        "air.handovers"};
    return r;
}

SystemDesc TwoPhase::stepSystem() {
    TwoPhase* tp = this;
    // Moves, adds and removes air rows, hands voids over to the bubbles.
    return {"twophase.afterStep", {}, {"particles", "twophase.diagnostics", "air.handovers"},
            [tp](SystemContext& c) { tp->afterStep(c.jobs, float(c.dt)); }};
}

void TwoPhase::initialize(JobSystem& jobs) {
    if (initialized_) return;
    initialized_ = true;
    const float givenStiffness = sim_.phases()[kAir].stiffness;
    sim_.initialize(jobs);
    if (!config_.enabled) {
        updateCounts();
        return;
    }
    cols_ = registerTwoPhaseColumns(sim_.table());
    PhaseTable& ph = sim_.phases();
    // Pressure continuity across the interface: p = k (rho - rho0) gives the same
    // pressure for the same relative compression when k_air rho0_air = k_liq rho0_liq.
    if (givenStiffness <= 0)
        ph[kAir].stiffness = ph[kLiquid].stiffness * ph[kLiquid].restDensity / ph[kAir].restDensity;
    const bool projection = config_.coupling.model == CouplingModel::Projection;
    // In the projection an air particle accelerates with its own mass plus the added mass
    // of the liquid it displaces, C_m rho_liquid V0 (C_m = 1/2 for a sphere; Lamb 1932):
    // the potential flow around a bubble a few particles wide is not resolved, and with its
    // mass alone (1/829 of a liquid particle's) the same pressure gradient would throw it
    // 829 times as far (the thesis's instability, 5.4.4). Released in still water it
    // accelerates at (rho_l - rho_a) g / (rho_a + C_m rho_l) = 2 g, as a real bubble.
    if (projection)
        ph[kAir].inertia = ph[kAir].particleMass + config_.coupling.addedMass * ph[kLiquid].particleMass;
    diag_.airSeeded = lifecycle_.seed(jobs, sim_, cols_);
    updateCounts();
}

void TwoPhase::afterStep(JobSystem& jobs, float dt) {
    if (!config_.enabled) return;
    if (!initialized_) initialize(jobs);
    if (config_.coupling.model != CouplingModel::Projection) coupling_.apply(jobs, sim_, cols_, dt, diag_);
    else airMotion(jobs);
    lifecycle_.update(jobs, sim_, cols_, dt, diag_);
    diag_.step = sim_.stepCount();
    updateCounts();
}

float TwoPhase::stepAdaptive(JobSystem& jobs, float maxDt) {
    if (!initialized_) initialize(jobs);
    return sim_.stepAdaptive(jobs, maxDt);
}

int TwoPhase::advance(JobSystem& jobs, double duration) {
    if (!initialized_) initialize(jobs);
    return sim_.advance(jobs, duration);
}

void TwoPhase::airMotion(JobSystem&) {
    const ParticleView P = sim_.view();
    const float h = sim_.supportRadius(), dt = sim_.diagnostics().dt;
    float vmax = 0;
    for (std::size_t i = 0; i < P.count; ++i)
        if (P.phase[i] == kAir) vmax = std::max(vmax, length(P.velocity[i]));
    diag_.maxAirSpeed = vmax;
    diag_.maxAirDisplacement = h > 0 ? vmax * dt / h : 0.0f;
}

void TwoPhase::updateCounts() {
    const ParticleView P = sim_.view();
    std::size_t liquid = 0, air = 0, trapped = 0;
    const std::uint8_t* t = config_.enabled ? cols_.trapped.data() : nullptr;
    for (std::size_t i = 0; i < P.count; ++i) {
        if (P.phase[i] == kLiquid) {
            ++liquid;
        } else if (P.phase[i] == kAir) {
            ++air;
            if (t && t[i]) ++trapped;
        }
    }
    diag_.liquidCount = liquid;
    diag_.airCount = air;
    diag_.airTrapped = trapped;
    diag_.airFree = air - trapped;
    diag_.liquidMass = double(liquid) * double(sim_.phases()[kLiquid].particleMass);
    diag_.airMass = double(air) * double(sim_.phases()[kAir].particleMass);
}

}  // namespace mn::sph::twophase
