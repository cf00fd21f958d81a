#include "minnaert/sph/twophase/Buoyancy_Thesis.h"

#include <algorithm>

namespace mn::sph::twophase {

void Buoyancy_Thesis::apply(ForceContext& ctx) {
    if (b_ <= 0.0f) return;
    MN_TRACE_ZONE(ctx.trace, "twophase.buoyancy");
    const ParticleView& p = ctx.particles;
    const float rho0 = ctx.phases[kAir].restDensity;
    const Vec3f g = ctx.gravity;
    const float scale = inertiaScale(ctx.phases[kAir]);
    ctx.jobs.parallelFor("twophase.buoyancy", p.count, 2048, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            if (p.phase[i] != kAir) continue;
            const float rho = std::max(p.density[i], rho0);
            p.acceleration[i] += buoyancyForceDensity(b_, rho, rho0, g) * (scale / rho);  // 3.21, 3.11
        }
    });
}

std::unique_ptr<Force> makeBuoyancyThesis(const ForceParameters& parameters) {
    return std::make_unique<Buoyancy_Thesis>(float(parameters.number("buoyancy", 1.0)));
}

}  // namespace mn::sph::twophase
