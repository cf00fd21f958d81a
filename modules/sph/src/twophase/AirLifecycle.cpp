#include "minnaert/sph/twophase/AirLifecycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"

namespace mn::sph::twophase {

// Liquid neighbours that must hit an impactor at >= minImpactSpeed at once.
inline constexpr int kMinImpactHits = 3;
// How far above an impactor [h] the sky must be open (but for what hits it).
inline constexpr int kImpactSkyHeight = 3;

namespace {
FluidBlock toFluidBlock(const AirBlock& a) {
    FluidBlock b;
    b.shape = a.shape == AirShape::Box ? BlockShape::Box
                                       : (a.shape == AirShape::Sphere ? BlockShape::Sphere : BlockShape::Cylinder);
    b.min = a.min;
    b.max = a.max;
    b.center = a.center;
    b.radius = a.radius;
    b.height = a.height;
    b.phase = kAir;
    return b;
}
}  // namespace

bool impactEntrainsAir(float speed, float diameter, float gravity, float density, float sigma) {
    // Oguz & Prosperetti 1990 (JFM 219), Prosperetti & Oguz 1993: Fr = V^2 / (g d),
    // We = rho V^2 d / sigma with d the impactor's DIAMETER; air is entrained from
    // the lower edge of the band on, We >= 41.3 Fr^0.179.
    if (!(gravity > 0 && diameter > 0 && sigma > 0 && speed > 0)) return false;
    const float v2 = speed * speed;
    const float fr = v2 / (gravity * diameter);
    const float we = density * v2 * diameter / sigma;
    return we >= 41.3f * std::pow(fr, 0.179f);
}

std::size_t AirLifecycle::seed(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& cols) {
    if (config_.blocks.empty()) return 0;
    std::size_t made = 0;
    const float s = sim.config().spacing;
    for (const AirBlock& block : config_.blocks) {
        ParticleView P = sim.view();
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] == kLiquid && block.contains(P.position[i])) {
                P.phase[i] = kAir;
                P.density[i] = sim.phases()[kAir].restDensity;
                cols.trapped[i] = 1;
                ++made;
            }
        }
        if (!block.fill) continue;
        const std::vector<Vec3f> lattice = blockPoints(toFluidBlock(block), s, sim.container());
        NeighbourGrid grid;
        grid.build(jobs, std::span<const Vec3f>(P.position, P.count), sim.supportRadius());
        std::vector<Vec3f> empty;
        for (const Vec3f& q : lattice) {
            bool occupied = false;
            if (P.count > 0) grid.forEachNeighbour(q, 0.5f * s, [&](std::uint32_t, float) { occupied = true; });
            if (!occupied) empty.push_back(q);
        }
        if (!empty.empty()) {
            const std::size_t first = sim.addParticles(empty, Vec3f{}, kAir);
            for (std::size_t k = first; k < first + empty.size(); ++k) cols.trapped[k] = 0;
            made += empty.size();
        }
    }
    return made;
}

void AirLifecycle::update(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& cols, float /*dt*/,
                          TwoPhaseDiagnostics& diag) {
    MN_TRACE_ZONE(nullptr, "twophase.lifecycle");
    ParticleView P = sim.view();
    const std::size_t n = P.count;
    const float h = sim.supportRadius();
    const float s = sim.config().spacing;
    const Vec3f up = normalized(-sim.config().gravity);
    const bool hasUp = lengthSquared(up) > 0;  // without gravity there is no "surface above"
    const NeighbourGrid& grid = sim.grid();
    const NeighbourLists& nb = sim.neighbours();
    const Vec3f* xs = cols.startPosition.data();
    const float* colour = cols.colour.colour.data();
    const Vec3f* normal = cols.colour.normal.data();
    std::uint8_t* trapped = cols.trapped.data();
    const double time = sim.time();
    const EntrainmentConfig& E = config_.entrainment;
    const bool escapeOn = config_.escape.enabled;
    const float escapeColour = config_.escape.colour;
    const NeighbourLists& bnb = sim.boundaryNeighbours();
    const bool airListed = sim.phases().interacts[kAir][kAir];
    const PhaseParams& liquid = sim.phases()[kLiquid];
    const float rhoL = liquid.restDensity;
    const float liquidVolume = liquid.particleMass / liquid.restDensity;
    const float impactorDiameter = std::cbrt(6.0f * liquidVolume / std::numbers::pi_v<float>);
    const float gravity = length(sim.config().gravity);
    const float sigma = config_.surfaceTension;

    // Trapped flags and escape test (air), entrainment candidates (liquid).
    escape_.assign(n, 0);
    // The trapped flags as they were before this scan (the scan updates the air's
    // flags while liquid rows of other chunks read them: read the copy).
    trappedBefore_.assign(trapped, trapped + n);
    const std::uint8_t* wasTrapped = trappedBefore_.data();
    const std::size_t grain = 512;
    chunkCandidates_.resize(JobSystem::chunkCount(n, grain));
    const bool entrain = E.enabled && E.maxPerStep > 0;
    jobs.parallelFor("twophase.lifecycle.scan", n, grain, [&](IndexRange r, unsigned) {
        std::vector<Candidate>& out = chunkCandidates_[r.begin / grain];
        out.clear();
        for (std::size_t i = r.begin; i < r.end; ++i) {
            if (P.phase[i] == kAir) {
                if (colour[i] >= kTrapColour) trapped[i] = 1;
                if (!trapped[i] || colour[i] >= escapeColour) continue;
                // Open above: no particle within h above it (it is at the free
                // surface, not inside a bubble).
                bool covered = false;
                const Vec3f xi = xs[i];
                if (airListed) {  // both phases are in the lists of an air particle
                    for (const std::uint32_t k : nb.of(i))
                        if (k != i && dot(xs[k] - xi, up) > kEscapeCoverHeight * h &&
                            lengthSquared(xs[k] - xi) < h * h)
                            covered = true;
                } else {
                    grid.forEachNeighbour(xi, h, [&](std::uint32_t k, float) {
                        if (k != i && dot(xs[k] - xi, up) > kEscapeCoverHeight * h) covered = true;
                    });
                }
                if (hasUp && !covered) {
                    trapped[i] = 0;  // it has left the liquid
                    escape_[i] = escapeOn ? 1 : 0;
                }
            } else if (entrain && colour[i] < E.surfaceColour && float(time) >= cols.nextEntrain[i]) {
                const Vec3f xi = xs[i], vi = P.velocity[i];
                // The colour field counts liquid only: next to a wall it is low
                // although the particle is not at the free surface (the gap
                // between the liquid and the wall particles). A particle with a
                // wall in its support is not taken as an impactor.
                if (!bnb.of(i).empty()) continue;
                // Free surface, not a bubble's: the colour is also low next to air
                // inside the liquid, but there the number density (both phases and
                // the walls, Simulation's density stage) is full. Without this,
                // the flow around entrained air makes more "impacts" (a chain).
                if (!(P.density[i] < E.surfaceColour * rhoL)) continue;
                // Approach speed of i and the liquid it meets; i must be at the top
                // of the liquid: every liquid particle above it is one that hits it
                // (a drop, a falling crest). Resting liquid above means a void in
                // the bulk, not the free surface.
                float best = 0;
                bool buried = false;
                int hits = 0;
                for (const std::uint32_t j : nb.of(i)) {
                    if (P.phase[j] != kLiquid) {
                        // Next to trapped air: the surface of a bubble, not the free
                        // surface (the flow around a bubble must not entrain more).
                        if (wasTrapped[j]) buried = true;
                        continue;
                    }
                    const Vec3f d = xs[j] - xi;
                    const float len = length(d);
                    if (len <= 0) continue;
                    const float approach = dot(vi - P.velocity[j], d) / len;
                    best = std::max(best, approach);
                    hits += approach >= E.minImpactSpeed;
                    if (hasUp && dot(d, up) > kEscapeCoverHeight * h && approach < E.minImpactSpeed) buried = true;
                }
                // A sheet of liquid hits i (several neighbours at once), not one
                // particle jumping in the solver's surface noise.
                if (buried || hits < kMinImpactHits) continue;
                // Open sky: up to kImpactSkyHeight h above, no liquid but the
                // liquid that hits it (a void or a bubble's underside in the bulk
                // has resting liquid above it).
                for (int k = 1; hasUp && k <= kImpactSkyHeight && !buried; ++k) {
                    grid.forEachNeighbour(xi + up * (float(k) * h), 0.5f * h, [&](std::uint32_t j, float) {
                        if (P.phase[j] != kLiquid || j == i) return;
                        const Vec3f d = xs[j] - xi;
                        const float len = length(d);
                        if (len > 0 && dot(vi - P.velocity[j], d) / len < E.minImpactSpeed) buried = true;
                    });
                }
                if (buried) continue;
                if (!(best >= E.minImpactSpeed && length(normal[i]) * h > config_.surfaceThreshold)) continue;
                // Oguz & Prosperetti 1990: the impactor (diameter d) entrains air only
                // from the lower edge of the band on, We >= 41.3 Fr^0.179.
                if (!impactEntrainsAir(best, impactorDiameter, gravity, rhoL, sigma)) continue;
                // The site half a spacing outside i's surface must be empty (room for
                // the air) and covered by liquid above (the liquid closes over it).
                const Vec3f q = xi - normalized(normal[i]) * (0.5f * s);
                bool crowded = false, covered = !hasUp;
                grid.forEachNeighbour(q, h, [&](std::uint32_t k, float d2) {
                    if (k == i) return;
                    if (d2 < 0.36f * s * s) crowded = true;
                    if (P.phase[k] == kLiquid && dot(xs[k] - q, up) > kEscapeCoverHeight * h) covered = true;
                });
                out.push_back({best, std::uint32_t(i), !crowded && covered});
            }
        }
    });

    // Creation first (it appends rows, so the scanned rows stay valid): the
    // fastest impacts first, ties by row (deterministic).
    std::vector<Candidate> all;
    for (const auto& c : chunkCandidates_) all.insert(all.end(), c.begin(), c.end());
    std::size_t created = 0;
    const float mA = sim.phases()[kAir].particleMass;
    const float airVolume = mA / sim.phases()[kAir].restDensity;
    if (!all.empty()) {
        std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
            return a.speed != b.speed ? a.speed > b.speed : a.row < b.row;
        });
        // Every impactor counts once per cooldown and brings volumeFraction of its
        // volume of air; an air particle is made per air particle volume gathered.
        for (const Candidate& c : all) cols.nextEntrain[c.row] = float(time) + E.cooldown;
        entrainedVolume_ += double(all.size()) * double(E.volumeFraction) * double(liquidVolume);
        std::size_t airNow = 0;
        for (std::size_t i = 0; i < n; ++i) airNow += P.phase[i] == kAir;
        const std::size_t cap = std::size_t(E.maxAirParticles);
        const std::size_t room = airNow < cap ? cap - airNow : 0;
        const std::size_t due = std::size_t(entrainedVolume_ / double(airVolume));
        const std::size_t want = std::min({due, std::size_t(E.maxPerStep), room});
        std::vector<Vec3f> pos, vel;
        for (std::size_t k = 0; k < all.size() && pos.size() < want; ++k) {
            if (!all[k].site) continue;
            const std::uint32_t i = all[k].row;
            // Half a spacing outside the liquid's surface at i (n = grad c points
            // into the liquid), where the closing liquid traps the air.
            pos.push_back(xs[i] - normalized(normal[i]) * (0.5f * s));
            vel.push_back(P.velocity[i]);
        }
        entrainedVolume_ -= double(pos.size()) * double(airVolume);
        // What could not be placed (no free covered site, the cap) is carried over,
        // at most one step's worth.
        entrainedVolume_ = std::min(entrainedVolume_, double(std::max(E.maxPerStep, 1)) * double(airVolume));
        if (!pos.empty()) {
            // Keep the new particles inside the walls.
            const Container& box = sim.container();
            const RigidTransform& T = box.transform();
            for (Vec3f& q : pos) {
                Vec3f local = T.applyInverse(q), nrm;
                if (box.projectLocal(local, 0.25f * s, nrm)) q = T.apply(local);
            }
            const std::size_t first = sim.addParticles(pos, vel, kAir);
            for (std::size_t k = first; k < first + pos.size(); ++k) {
                cols.trapped[k] = 1;
                cols.startPosition[k] = pos[k - first];
                cols.startVelocity[k] = vel[k - first];
                cols.colour.colour[k] = 0.5f;
            }
            created = pos.size();
        }
    }
    diag.createdThisStep = created;
    diag.airCreated += created;
    diag.airMassCreated += double(created) * mA;

    // Removal (counted), from the highest old row down: a swap-remove moves the
    // last row into the hole, and every flagged row above has gone already.
    Table& table = sim.table();
    std::size_t escaped = 0;
    for (std::size_t i = n; i-- > 0;) {
        if (!escape_[i]) continue;
        table.removeRow(i);
        ++escaped;
    }
    diag.escapedThisStep = escaped;
    diag.airEscaped += escaped;
    diag.airMassEscaped += double(escaped) * mA;
}

}  // namespace mn::sph::twophase
