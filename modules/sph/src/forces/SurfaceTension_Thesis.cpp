#include "minnaert/sph/twophase/SurfaceTension_Thesis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mn::sph::twophase {

void SurfaceTension_Thesis::apply(ForceContext& ctx) {
    MN_TRACE_ZONE(ctx.trace, "twophase.surfaceTension");
    // No air particle, no water-air interface inside the liquid: at these spacings the free
    // surface's own tension is about 1 % of gravity, and the colour field (the air coupling's
    // and the life cycle's input otherwise) is not needed.
    std::uint8_t only = kLiquid;
    if (singlePhase(ctx.particles, &only) && only == kLiquid) return;
    const ColourColumns cols = registerColourColumns(ctx.table);
    computeColourField(ctx, cols);
    lastStep_ = ctx.step;
    if (sigma_ <= 0.0f) return;
    const ParticleView& p = ctx.particles;
    const float h = ctx.kernels.supportRadius;
    const Vec3f* normal = cols.normal.data();
    const float* lap = cols.laplacian.data();
    const float rho0[kPhaseCount] = {ctx.phases[kLiquid].restDensity, ctx.phases[kAir].restDensity};
    const float scale[kPhaseCount] = {inertiaScale(ctx.phases[kLiquid]), inertiaScale(ctx.phases[kAir])};
    ctx.jobs.parallelFor("twophase.surfaceTension", p.count, 1024, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const Vec3f f = surfaceForceDensity(sigma_, threshold_, h, normal[i], lap[i]);
            // 3.11: a = f / rho_i (density guarded against an empty neighbourhood), times
            // m / inertia (air: added mass).
            const float rho = std::max(p.density[i], 0.5f * rho0[p.phase[i]]);
            p.acceleration[i] += f * (scale[p.phase[i]] / rho);
        }
    });
}

float SurfaceTension_Thesis::maxTimeStep(const ForceContext& ctx) const {
    if (sigma_ <= 0.0f) return std::numeric_limits<float>::infinity();
    const float h = ctx.kernels.supportRadius;
    const float rho = ctx.phases[kLiquid].restDensity;
    // Brackbill, Kothe, Zemach 1992: capillary wave limit.
    return 0.5f * std::sqrt(rho * h * h * h / (2.0f * std::numbers::pi_v<float> * sigma_));
}

std::unique_ptr<Force> makeSurfaceTensionThesis(const ForceParameters& parameters) {
    return std::make_unique<SurfaceTension_Thesis>(float(parameters.number("surfaceTension", 0.0728)),
                                                   float(parameters.number("threshold", 0.1)));
}

}  // namespace mn::sph::twophase
