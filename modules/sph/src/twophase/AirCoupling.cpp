#include "minnaert/sph/twophase/AirCoupling.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "minnaert/sph/Simulation.h"
#include "minnaert/sph/twophase/Buoyancy_Thesis.h"
#include "minnaert/sph/twophase/SurfaceTension_Thesis.h"

namespace mn::sph::twophase {

TwoPhaseColumns registerTwoPhaseColumns(Table& table) {
    TwoPhaseColumns c;
    c.startPosition = table.addColumn<Vec3f>("twophase.startPosition");
    c.startVelocity = table.addColumn<Vec3f>("twophase.startVelocity");
    c.trapped = table.addColumn<std::uint8_t>("twophase.trapped");
    c.volume = table.addColumn<float>("air.volume");
    c.covered = table.addColumn<std::uint8_t>("twophase.covered");
    c.colour = registerColourColumns(table);
    return c;
}

void AirStepStart::declare(Table& table, std::vector<std::string>& writes) {
    registerTwoPhaseColumns(table);
    for (const char* c : {"particles.density", "particles.twophase.startPosition", "particles.twophase.startVelocity"})
        writes.push_back(c);
}

void AirStepStart::apply(ForceContext& ctx) {
    const TwoPhaseColumns c = registerTwoPhaseColumns(ctx.table);
    const ParticleView& p = ctx.particles;
    // Number density of an air particle over BOTH phases (Solenthaler & Pajarola
    // 2008, eq. 4): the fluid lists leave air-air pairs out (table 3.1 is about
    // forces), so the step's density of air counts only the liquid around it; add
    // the air neighbours before the pressure solve so that the air inside a bubble
    // has the bubble's pressure and holds its volume against the liquid.
    const float mA = ctx.phases[kAir].particleMass;
    const float h = ctx.kernels.supportRadius;
    // With air-air pairs in the lists (drag coupling, configurePhases) the
    // density stage has counted them already.
    if (!ctx.phases.interacts[kAir][kAir]) ctx.kernels.dispatch([&](const auto& K) {
        ctx.jobs.parallelFor("twophase.airDensity", p.count, 512, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) {
                if (p.phase[i] != kAir) continue;
                float sum = 0;
                ctx.grid.forEachNeighbour(p.position[i], h, [&](std::uint32_t k, float d2) {
                    if (k != i && p.phase[k] == kAir) sum += K.W(d2);
                });
                p.density[i] += mA * sum;
            }
        });
        return 0;
    });
    Vec3f* x0 = c.startPosition.data();
    Vec3f* v0 = c.startVelocity.data();
    ctx.jobs.parallelFor("twophase.stepStart", p.count, 16384, [&](IndexRange r, unsigned) {
        std::memcpy(x0 + r.begin, p.position + r.begin, r.size() * sizeof(Vec3f));
        std::memcpy(v0 + r.begin, p.velocity + r.begin, r.size() * sizeof(Vec3f));
    });
}

float AirStepStart::maxTimeStep(const ForceContext& ctx) const {
    // Air displacement per step <= maxDisplacement * h (the thesis's failure, 5.4.4,
    // is air moving too far per step); air velocities are the coupled ones.
    const ParticleView& p = ctx.particles;
    float v2 = 0;
    for (std::size_t i = 0; i < p.count; ++i)
        if (p.phase[i] == kAir) v2 = std::max(v2, lengthSquared(p.velocity[i]));
    float limit = std::numeric_limits<float>::infinity();
    const float h = ctx.kernels.supportRadius;
    if (v2 > 0) limit = config_.coupling.maxDisplacement * h / std::sqrt(v2);
    if (config_.coupling.model == CouplingModel::Thesis) {
        // Air moved by its own pressure acceleration: the acoustic limit of the air phase.
        const float c = std::sqrt(ctx.phases[kAir].stiffness);
        limit = std::min(limit, 0.4f * 0.5f * h / (c + std::sqrt(v2)));
    }
    return limit;
}

void AirCoupling::apply(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& cols, float dt,
                        TwoPhaseDiagnostics& diag) {
    MN_TRACE_ZONE(nullptr, "twophase.coupling");
    const ParticleView P = sim.view();
    const std::size_t n = P.count;
    const PhaseTable& phases = sim.phases();
    const float h = sim.supportRadius();
    const Poly6 K(h);
    const NeighbourLists& nb = sim.neighbours();
    const NeighbourGrid& grid = sim.grid();
    const Container& container = sim.container();
    const Vec3f g = sim.config().gravity;
    const float margin = 0.25f * sim.config().spacing;
    const Vec3f* xs = cols.startPosition.data();
    const Vec3f* vs = cols.startVelocity.data();
    const float* colour = cols.colour.colour.data();
    const Vec3f* normal = cols.colour.normal.data();
    const float* lap = cols.colour.laplacian.data();

    const float rhoL = phases[kLiquid].restDensity;
    const float rhoA = phases[kAir].restDensity;
    const float mA = phases[kAir].particleMass;
    const float mL = phases[kLiquid].particleMass;
    const float V = mA / rhoA;  // air particle volume [m^3]
    const float r = std::cbrt(3.0f * V / (4.0f * std::numbers::pi_v<float>));
    const float area = std::numbers::pi_v<float> * r * r;
    const CouplingConfig& C = config_.coupling;
    const float sigma = config_.surfaceTension, stThreshold = config_.surfaceThreshold;
    const float b = config_.buoyancy;
    const bool drag = C.model == CouplingModel::Drag;
    const Vec3f up = normalized(-g);

    reaction_.assign(n, Vec3f{});
    newVelocity_.resize(n);
    newPosition_.resize(n);
    const std::size_t grain = 256;
    const bool airPressure = C.airPressure;
    const bool airListed = phases.interacts[kAir][kAir];
    const float h2 = h * h;
    const Partial total = sim.kernels().dispatch([&](const auto& KK) { return parallelReduce(
        jobs, "twophase.coupling.air", n, grain, Partial{}, partials_,
        [&](IndexRange range) {
            Partial l;
            for (std::size_t i = range.begin; i < range.end; ++i) {
                if (P.phase[i] != kAir) continue;
                const Vec3f x0 = xs[i], v0 = vs[i];
                const float phi = std::clamp(colour[i], 0.0f, 1.0f);
                Vec3f vNew;
                Vec3f uL{};
                float wL = 0;
                if (drag) {
                    // Liquid around.
                    Vec3f aL{};
                    for (const std::uint32_t j : nb.of(i)) {
                        if (P.phase[j] != kLiquid) continue;
                        const float w = K.W(lengthSquared(x0 - xs[j]));
                        wL += w;
                        uL += P.velocity[j] * w;
                        aL += (P.velocity[j] - vs[j]) * w;
                    }
                    if (wL > 0) {
                        uL = uL / wL;
                        aL = aL / (wL * dt);
                    }
                    // Air around: in the lists when air-air pairs are listed
                    // (configurePhases), otherwise the grid of this step (start positions).
                    Vec3f uA{}, fAir{};
                    float wA = 0;
                    const float pi = P.pressure[i];
                    const auto airNeighbour = [&](std::uint32_t k, float d2) {
                        if (k == i || P.phase[k] != kAir) return;
                        const float w = K.W(d2);
                        wA += w;
                        uA += vs[k] * w;
                        // The bubble's own gas pressure between its air particles (the
                        // pair force table 3.1 leaves out): keeps a bubble's volume.
                        const Vec3f d = x0 - xs[k];
                        const float len = std::sqrt(d2);
                        if (airPressure && len > 0) fAir -= d * (0.5f * (pi + P.pressure[k]) * V * V * KK.gradFactor(len));
                    };
                    if (airListed) {
                        for (const std::uint32_t k : nb.of(i)) {
                            const float d2 = lengthSquared(x0 - xs[k]);
                            if (d2 < h2) airNeighbour(k, d2);
                        }
                    } else {
                        grid.forEachNeighbour(x0, h, airNeighbour);
                    }
                    if (wA > 0) uA = uA / wA;  // alone: relax to still air (uA = 0)
                    // Inertia of a bubble's air: its added mass (the liquid it must push
                    // aside), also inside a bubble where phi ~ 0 (the bubble moves as one).
                    const float mEff = mA + C.addedMass * rhoL * V;
                    Vec3f F = (aL - g) * (phi * rhoL * V)            // Froude-Krylov
                              + aL * (C.addedMass * phi * rhoL * V)   // added mass (explicit part)
                              + g * (mA - (1.0f - phi) * rhoA * V);   // weight - ambient air buoyancy
                    F += fAir;
                    F += surfaceForceDensity(sigma, stThreshold, h, normal[i], lap[i]) * V;  // 3.18
                    F += buoyancyForceDensity(b, std::max(P.density[i], rhoA), rhoA, g) * V;  // 3.21
                    const float slip = wL > 0 ? length(v0 - uL) : 0.0f;
                    const float gammaL = wL > 0 ? 0.5f * C.dragCoefficient * rhoL * area * phi *
                                                      std::max(slip, kMinSlipSpeed)
                                                : 0.0f;
                    // Towards the air around (a bubble moves as one); a particle with no
                    // neighbour at all only settles slowly to still air.
                    const float gammaA = wA > 0 ? mEff / kAirRelaxationTime
                                                : (wL > 0 ? 0.0f : mA / kAirRelaxationTime);
                    // Implicit in v: unconditionally stable for any mass ratio.
                    vNew = (v0 * mEff + (F + uL * gammaL + uA * gammaA) * dt) /
                           (mEff + (gammaL + gammaA) * dt);
                    if (C.twoWay && wL > 0) reaction_[i] = (vNew - uL) * (gammaL / wL);
                } else {
                    vNew = P.velocity[i];  // the SPH step's own a = f / rho (3.11)
                }
                // Acceleration clamp.
                Vec3f a = (vNew - v0) / dt;
                const float am = length(a);
                l.maxAcc = std::max(l.maxAcc, am);
                if (am > C.maxAcceleration) {
                    a *= C.maxAcceleration / am;
                    vNew = v0 + a * dt;
                    ++l.clamped;
                }
                Vec3f x = x0 + vNew * dt;
                container.keepInside(x, vNew, margin);
                newVelocity_[i] = vNew;
                newPosition_[i] = x;
                P.acceleration[i] = (vNew - v0) / dt;
                l.maxDisp = std::max(l.maxDisp, length(x - x0) / h);
                l.maxSpeed = std::max(l.maxSpeed, length(vNew));
                if (phi >= kTrapColour || cols.trapped[i]) {
                    ++l.trapped;
                    l.rise += double(dot(vNew, up));
                    if (wL > 0) l.slip += double(length(vNew - uL));
                }
            }
            return l;
        },
        [](Partial a, const Partial& c) {
            a.maxDisp = std::max(a.maxDisp, c.maxDisp);
            a.maxSpeed = std::max(a.maxSpeed, c.maxSpeed);
            a.maxAcc = std::max(a.maxAcc, c.maxAcc);
            a.clamped += c.clamped;
            a.trapped += c.trapped;
            a.rise += c.rise;
            a.slip += c.slip;
            return a;
        }); });

    // Write the air's new state; the drag reaction on the liquid (gathered per
    // liquid particle from its air neighbours: deterministic, no atomics).
    const bool twoWay = drag && C.twoWay;
    jobs.parallelFor("twophase.coupling.write", n, 1024, [&](IndexRange range, unsigned) {
        for (std::size_t i = range.begin; i < range.end; ++i) {
            if (P.phase[i] == kAir) {
                P.velocity[i] = newVelocity_[i];
                P.position[i] = newPosition_[i];
            } else if (twoWay) {
                Vec3f f{};
                for (const std::uint32_t j : nb.of(i)) {
                    if (P.phase[j] != kAir) continue;
                    f += reaction_[j] * K.W(lengthSquared(xs[i] - xs[j]));
                }
                P.velocity[i] += f * (dt / mL);
            }
        }
    });
    diag.maxAirDisplacement = total.maxDisp;
    diag.maxAirSpeed = total.maxSpeed;
    diag.maxAirAcceleration = total.maxAcc;
    diag.clampedAir = total.clamped;
    diag.meanAirRiseSpeed = total.trapped ? float(total.rise / double(total.trapped)) : 0.0f;
    diag.meanAirSlip = total.trapped ? float(total.slip / double(total.trapped)) : 0.0f;
}

}  // namespace mn::sph::twophase
