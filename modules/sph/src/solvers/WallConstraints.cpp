#include "solvers/WallConstraints.h"

#include <algorithm>
#include <cmath>

#include "minnaert/sph/NeighbourLists.h"

namespace mn::sph {

void WallConstraints::prepare(ForceContext& ctx, const float* invMass, float restNumber, std::uint32_t minNeighbours) {
    const BoundaryParticles& B = ctx.container.boundary();
    const std::size_t nb = B.size();
    const float h = ctx.kernels.supportRadius, s = ctx.spacing;
    invMass_.assign(invMass, invMass + kPhaseCount);
    if (restWall_.size() != nb || restNumber != restNumber_) {
        // The walls are rigid: their own share of delta_b is fixed in the container frame.
        NeighbourLists self;
        buildBoundaryNeighbours(ctx.jobs, ctx.container.boundaryGrid(), B.local, h, self);
        restWall_.assign(nb, 0.0f);
        wallCount_.assign(nb, 0);
        ctx.kernels.dispatch([&](const auto& K) {
            ctx.jobs.parallelFor("sph.walls.rest", nb, 1024, [&](IndexRange r, unsigned) {
                for (std::size_t b = r.begin; b < r.end; ++b) {
                    float sum = 0;
                    for (const std::uint32_t c : self.of(b)) sum += B.volume[c] * K.W(lengthSquared(B.local[b] - B.local[c]));
                    restWall_[b] = sum * restNumber;
                    wallCount_[b] = std::uint32_t(self.of(b).size());
                }
            });
            // Diagonal of a flat-wall sample under a fluid lattice (lattice offsets j >= 1).
            const int m = int(std::ceil(h / s)) + 1;
            double S = 0;
            for (int k = -m; k <= m; ++k)
                for (int j = 1; j <= m; ++j)
                    for (int i = -m; i <= m; ++i) {
                        const Vec3f d{float(i) * s, float(j) * s, float(k) * s};
                        const Vec3f g = K.gradW(d, length(d));
                        S += double(dot(g, g));
                    }
            diagFloor_ = float(0.5 * S) * invMass[kLiquid];
            return 0;
        });
        lambda_.assign(nb, 0.0f);
        lambdaV_.assign(nb, 0.0f);
        invD_.assign(nb, 0.0f);
        delta_.assign(nb, 0.0f);
        pressure_.assign(nb, 0.0f);
        full_.assign(nb, 0);
        active_.clear();
        restNumber_ = restNumber;
    }
    transposeFluidLists(ctx);
    const ParticleView P = ctx.particles;
    ctx.kernels.dispatch([&](const auto& K) {
        ctx.jobs.parallelFor("sph.walls.factor", active_.size(), 256, [&](IndexRange r, unsigned) {
            for (std::size_t a = r.begin; a < r.end; ++a) {
                const std::uint32_t b = active_[a];
                const std::size_t begin = goff_[a], end = goff_[a + 1];
                float delta = restWall_[b], S = 0;
                for (std::size_t t = begin; t < end; ++t) {
                    const std::uint32_t f = fluid_[t];
                    const Vec3f d = B.position[b] - P.position[f];
                    delta += K.W(lengthSquared(d));
                    grad_[t] = K.gradW(d, length(d));
                    S += invMass[P.phase[f]] * dot(grad_[t], grad_[t]);
                }
                delta_[b] = delta;
                invD_[b] = 1.0f / std::max(S, diagFloor_);
                full_[b] = wallCount_[b] + (end - begin) >= minNeighbours;
            }
        });
        return 0;
    });
}

// The fluid's boundary lists turned round, in fluid order (deterministic, any thread
// count): active_ = the samples some fluid particle lists, fluid_ their lists. A sample
// active last step and not now gets its multipliers and pressure set to 0 (the
// velocity passes read them through the fluid's lists, which no longer name it, but the
// warm start would keep them).
void WallConstraints::transposeFluidLists(const ForceContext& ctx) {
    const NeighbourLists& L = ctx.boundaryNeighbours;
    const std::size_t n = ctx.particles.count, nb = lambda_.size();
    slot_.assign(nb + 1, 0);
    for (std::size_t f = 0; f < n; ++f)
        for (const std::uint32_t b : L.of(f)) ++slot_[b];
    for (const std::uint32_t b : active_)
        if (slot_[b] == 0) lambda_[b] = lambdaV_[b] = pressure_[b] = 0;
    active_.clear();
    goff_.clear();
    std::size_t pairs = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        const std::uint32_t c = slot_[b];
        if (c == 0) continue;
        slot_[b] = std::uint32_t(pairs);  // now where b's next entry goes
        active_.push_back(std::uint32_t(b));
        goff_.push_back(pairs);
        pairs += c;
    }
    goff_.push_back(pairs);
    fluid_.resize(pairs);
    if (grad_.size() < pairs) grad_.resize(pairs + pairs / 8);
    for (std::size_t f = 0; f < n; ++f)
        for (const std::uint32_t b : L.of(f)) fluid_[slot_[b]++] = std::uint32_t(f);
}

void WallConstraints::updatePressure(const ForceContext& ctx) {
    const BoundaryParticles& B = ctx.container.boundary();
    for (const std::uint32_t b : active_) {
        const float phi = B.volume[b] * restNumber_;
        pressure_[b] = (lambda_[b] + lambdaV_[b]) * restNumber_ * restNumber_ / phi;
    }
}

}  // namespace mn::sph
