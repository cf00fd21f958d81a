#include "minnaert/sph/twophase/AirLifecycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/Simulation.h"

namespace mn::sph::twophase {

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

HandoverColumns registerHandoverColumns(Table& table) {
    return {table.addColumn<Vec3f>("position"), table.addColumn<Vec3f>("velocity"), table.addColumn<float>("volume"),
            table.addColumn<double>("time"), table.addColumn<std::uint8_t>("born")};
}

std::size_t AirLifecycle::seed(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& cols) {
    if (config_.blocks.empty()) return 0;
    std::size_t made = 0;
    const float s = sim.config().spacing;
    const float V0 = sim.phases()[kLiquid].particleMass / sim.phases()[kLiquid].restDensity;
    for (const AirBlock& block : config_.blocks) {
        ParticleView P = sim.view();
        for (std::size_t i = 0; i < P.count; ++i) {
            if (P.phase[i] == kLiquid && block.contains(P.position[i])) {
                P.phase[i] = kAir;
                P.density[i] = sim.phases()[kAir].restDensity;
                cols.trapped[i] = 1;
                cols.volume[i] = V0;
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
            for (std::size_t k = first; k < first + empty.size(); ++k) {
                cols.trapped[k] = 0;
                cols.volume[k] = V0;
            }
            made += empty.size();
        }
    }
    return made;
}

void AirLifecycle::update(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& cols, float /*dt*/,
                          TwoPhaseDiagnostics& diag) {
    diag.createdThisStep = diag.escapedThisStep = diag.handedOverThisStep = 0;
    const EntrainmentConfig& E = config_.entrainment;
    if (!E.enabled && !config_.escape.enabled && !config_.handover.enabled) return;
    if (calls_++ % std::uint64_t(E.every) != 0) return;
    MN_TRACE_ZONE(nullptr, "twophase.lifecycle");
    const float s = sim.config().spacing;
    const PhaseParams& liquid = sim.phases()[kLiquid];
    const float V0 = liquid.particleMass / liquid.restDensity;
    ParticleView P = sim.view();
    const std::size_t n = P.count;
    voids_.build(jobs, sim.container(), std::span<const Vec3f>(P.position, n), std::span<const std::uint8_t>(P.phase, n), s);

    // Every air particle's component: open (its bubble broke at the surface: escaped) or
    // closed (trapped); a closed component's air volume decides whether the particles
    // still resolve it.
    const std::size_t comps = voids_.componentCount();
    hasAir_.assign(comps, 0);
    std::vector<double> airVolume(comps, 0.0);
    component_.assign(n, AirVoids::kNone);
    std::vector<std::uint32_t> escaped, handed;
    for (std::size_t i = 0; i < n; ++i) {
        if (P.phase[i] != kAir) continue;
        const std::int32_t c = voids_.componentAt(P.position[i]);
        component_[i] = c;
        if (c == AirVoids::kNone) continue;  // outside the grid (cannot happen inside the container)
        hasAir_[std::size_t(c)] = 1;
        airVolume[std::size_t(c)] += cols.volume[i] > 0 ? cols.volume[i] : V0;
    }
    const double resolvable = double(config_.handover.minVolume) * V0;
    for (std::size_t i = 0; i < n; ++i) {
        if (P.phase[i] != kAir) continue;
        const std::int32_t c = component_[i];
        if (c != AirVoids::kNone && voids_.open(c)) {
            cols.trapped[i] = 0;
            if (config_.escape.enabled) escaped.push_back(std::uint32_t(i));
            continue;
        }
        cols.trapped[i] = 1;
        const bool small = c == AirVoids::kNone || airVolume[std::size_t(c)] < resolvable;
        if (!small) {
            cols.covered[i] = 0;
        } else if (config_.handover.enabled && ++cols.covered[i] >= config_.handover.after) {
            handed.push_back(std::uint32_t(i));
        }
    }
    // Entrainment: closed voids without air, measured (continuous volume) before any row
    // changes (the measure reads the step's grid, built on these rows). A void the
    // particles would not resolve goes to the bubbles module at once.
    struct NewAir {
        std::vector<Vec3f> at;
        Vec3f velocity;
        float volume;
    };
    std::vector<NewAir> made;
    struct Direct {
        Vec3f at, velocity;
        float volume;
    };
    std::vector<Direct> direct;
    std::size_t airCount = 0, closed = 0;
    for (std::size_t i = 0; i < n; ++i) airCount += P.phase[i] == kAir;
    for (std::size_t c = 0; c < comps; ++c) {
        if (voids_.open(std::int32_t(c))) continue;
        ++closed;
        if (!E.enabled || hasAir_[c]) continue;
        if (double(voids_.cellCount(std::int32_t(c))) * s * s * s < 0.5 * E.minVolume * V0) continue;  // far too small
        AirVoids::Measure m = voids_.measure(std::int32_t(c), sim.kernels(), sim.grid(),
                                             std::span<const Vec3f>(P.position, n), std::span<const Vec3f>(P.velocity, n),
                                             std::span<const std::uint8_t>(P.phase, n), V0);
        if (m.volume < E.minVolume * V0) continue;
        if (m.volume < resolvable) {
            if (config_.handover.enabled) direct.push_back({m.emptiest.front(), m.velocity, m.volume});
            continue;
        }
        const std::size_t N = std::clamp<std::size_t>(std::size_t(std::lround(m.volume / V0)), 1, m.emptiest.size());
        if (airCount + N > std::size_t(E.maxAirParticles)) break;
        airCount += N;
        m.emptiest.resize(N);
        made.push_back({std::move(m.emptiest), m.velocity, m.volume / float(N)});
    }
    diag.voids = closed;

    // Removals (escape, hand-over) from the highest row down: a swap-remove moves the last
    // row into the hole, and the rows below stay where they are.
    Table& table = sim.table();
    if (!handed.empty() || !direct.empty()) {
        Table& out = sim.world().addTable(kHandoverTable);
        const HandoverColumns h = registerHandoverColumns(out);
        auto hand = [&](Vec3f x, Vec3f v, float volume, bool born) {
            const std::size_t k = out.add(1);
            h.position[k] = x;
            h.velocity[k] = v;
            h.volume[k] = volume;
            h.time[k] = sim.time();
            h.born[k] = born ? 1 : 0;
        };
        for (const std::uint32_t i : handed)
            hand(P.position[i], P.velocity[i], cols.volume[i] > 0 ? cols.volume[i] : V0, false);
        for (const Direct& d : direct) hand(d.at, d.velocity, d.volume, true);
        diag.entrainedSubgrid += direct.size();
    }
    std::vector<std::uint32_t> gone(escaped);
    gone.insert(gone.end(), handed.begin(), handed.end());
    std::sort(gone.begin(), gone.end(), std::greater<>());
    const float mAir = sim.phases()[kAir].particleMass;
    for (const std::uint32_t i : gone) table.removeRow(i);
    diag.airEscaped += escaped.size();
    diag.escapedThisStep = escaped.size();
    diag.airMassEscaped += double(escaped.size()) * mAir;
    diag.airHandedOver += handed.size();
    diag.handedOverThisStep = handed.size();

    // Creation.
    for (const NewAir& a : made) {
        const std::size_t first = sim.addParticles(a.at, a.velocity, kAir);
        for (std::size_t k = first; k < first + a.at.size(); ++k) {
            cols.trapped[k] = 1;
            cols.covered[k] = 0;
            cols.volume[k] = a.volume;
        }
        diag.airCreated += a.at.size();
        diag.createdThisStep += a.at.size();
        diag.airMassCreated += double(a.at.size()) * mAir;
    }
}

}  // namespace mn::sph::twophase
