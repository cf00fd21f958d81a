#include "solvers/WallConstraints.h"

#include <algorithm>
#include <cmath>

#include "minnaert/sph/NeighbourLists.h"

namespace mn::sph {

void WallConstraints::prepare(ForceContext& ctx, const float* mass, float rho0, std::uint32_t minNeighbours) {
    const BoundaryParticles& B = ctx.container.boundary();
    const std::size_t nb = B.size();
    const float h = ctx.kernels.supportRadius, s = ctx.spacing;
    mass_.assign(mass, mass + kPhaseCount);
    if (restWall_.size() != nb || rho0 != rho0_) {
        // The walls are rigid: their own share of rho_b is fixed in the container frame.
        NeighbourLists self;
        buildBoundaryNeighbours(ctx.jobs, ctx.container.boundaryGrid(), B.local, h, self);
        restWall_.assign(nb, 0.0f);
        wallCount_.assign(nb, 0);
        ctx.kernels.dispatch([&](const auto& K) {
            ctx.jobs.parallelFor("sph.walls.rest", nb, 1024, [&](IndexRange r, unsigned) {
                for (std::size_t b = r.begin; b < r.end; ++b) {
                    float sum = 0;
                    for (const std::uint32_t c : self.of(b)) sum += B.volume[c] * K.W(lengthSquared(B.local[b] - B.local[c]));
                    restWall_[b] = sum;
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
            diagFloor_ = float(0.5 * S) * mass[kLiquid];
            return 0;
        });
        kappa_.assign(nb, 0.0f);
        kappaV_.assign(nb, 0.0f);
        inc_.assign(nb, 0.0f);
        invD_.assign(nb, 0.0f);
        rho_.assign(nb, 0.0f);
        pressure_.assign(nb, 0.0f);
        full_.assign(nb, 0);
        active_.clear();
        rho0_ = rho0;
    }
    transposeFluidLists(ctx);
    const ParticleView P = ctx.particles;
    ctx.kernels.dispatch([&](const auto& K) {
        ctx.jobs.parallelFor("sph.walls.factor", active_.size(), 256, [&](IndexRange r, unsigned) {
            for (std::size_t a = r.begin; a < r.end; ++a) {
                const std::uint32_t b = active_[a];
                const std::size_t begin = goff_[a], end = goff_[a + 1];
                float rho = rho0 * restWall_[b], S = 0;
                for (std::size_t t = begin; t < end; ++t) {
                    const std::uint32_t f = fluid_[t];
                    const Vec3f d = B.position[b] - P.position[f];
                    const float mf = mass[P.phase[f]];
                    rho += mf * K.W(lengthSquared(d));
                    grad_[t] = K.gradW(d, length(d));
                    S += mf * dot(grad_[t], grad_[t]);
                }
                rho_[b] = rho;
                invD_[b] = 1.0f / (rho0 * B.volume[b] * std::max(S, diagFloor_));
                full_[b] = wallCount_[b] + (end - begin) >= minNeighbours;
            }
        });
        return 0;
    });
}

// The fluid's boundary lists turned round, in fluid order (deterministic, any thread
// count): active_ = the samples some fluid particle lists, fluid_ their lists. A sample
// active last step and not now gets its stiffness, increment and pressure set to 0 (the
// velocity passes read them through the fluid's lists, which no longer name it, but the
// warm start would keep them).
void WallConstraints::transposeFluidLists(const ForceContext& ctx) {
    const NeighbourLists& L = ctx.boundaryNeighbours;
    const std::size_t n = ctx.particles.count, nb = kappa_.size();
    slot_.assign(nb + 1, 0);
    for (std::size_t f = 0; f < n; ++f)
        for (const std::uint32_t b : L.of(f)) ++slot_[b];
    for (const std::uint32_t b : active_)
        if (slot_[b] == 0) kappa_[b] = kappaV_[b] = inc_[b] = pressure_[b] = 0;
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

float WallConstraints::rate(const ForceContext& ctx, std::size_t a) const {
    const ParticleView& P = ctx.particles;
    const Vec3f vb = ctx.container.boundary().velocity[active_[a]];
    float r = 0;
    for (std::size_t t = goff_[a]; t < goff_[a + 1]; ++t) {
        const std::uint32_t f = fluid_[t];
        r += mass_[P.phase[f]] * dot(vb - P.velocity[f], grad_[t]);
    }
    return r;
}

void WallConstraints::increments(ForceContext& ctx, bool density, float omega) {
    const float dt = ctx.dt, rho0 = rho0_;
    const float* kappa = stiffness(density);
    ctx.jobs.parallelFor("sph.walls.rate", active_.size(), 256, [&](IndexRange r, unsigned) {
        for (std::size_t a = r.begin; a < r.end; ++a) {
            const std::uint32_t b = active_[a];
            float inc;
            if (density) inc = omega * (rho_[b] + dt * rate(ctx, a) - rho0) * invD_[b] / (dt * dt);
            else inc = full_[b] ? omega * rate(ctx, a) * invD_[b] / dt : -kappa[b];
            inc_[b] = std::max(inc, -kappa[b]);
        }
    });
}

void WallConstraints::accumulate(bool density) {
    std::vector<float>& kappa = density ? kappa_ : kappaV_;
    for (const std::uint32_t b : active_) kappa[b] += inc_[b];
}

void WallConstraints::clear(bool density) { std::ranges::fill(density ? kappa_ : kappaV_, 0.0f); }

void WallConstraints::warmFilter(ForceContext& ctx, float scale) {
    const float dt = ctx.dt, rho0 = rho0_;
    float* kappa = kappa_.data();
    ctx.jobs.parallelFor("sph.walls.warm", active_.size(), 256, [&](IndexRange r, unsigned) {
        for (std::size_t a = r.begin; a < r.end; ++a) {
            const std::uint32_t b = active_[a];
            const bool compress = rho_[b] + dt * rate(ctx, a) > rho0;
            kappa[b] = compress ? kappa[b] * scale : 0.0f;
        }
    });
}

void WallConstraints::updatePressure() {
    for (const std::uint32_t b : active_) pressure_[b] = (kappa_[b] + kappaV_[b]) * rho0_ * rho0_;
}

}  // namespace mn::sph
