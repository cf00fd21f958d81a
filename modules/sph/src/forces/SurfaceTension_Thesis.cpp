#include "minnaert/sph/twophase/SurfaceTension_Thesis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mn::sph::twophase {

void SurfaceTension_Thesis::declare(Table& table, std::vector<std::string>& writes) {
    registerColourColumns(table);
    for (const char* c : {"particles.twophase.colour", "particles.twophase.colourNormal",
                          "particles.twophase.colourLaplacian"})
        writes.push_back(c);
}

void SurfaceTension_Thesis::apply(ForceContext& ctx) {
    MN_TRACE_ZONE(ctx.trace, "twophase.surfaceTension");
    // No air particle, no water-air interface inside the liquid: at these spacings the free
    // surface's own tension is about 1 % of gravity, and the colour field (the air coupling's
    // and the life cycle's input otherwise) is not needed.
    std::uint8_t only = kLiquid;
    if (!withoutAir_ && singlePhase(ctx.particles, &only) && only == kLiquid) return;
    const ColourColumns cols = registerColourColumns(ctx.table);
    computeColourField(ctx, cols, wallColour_);
    lastStep_ = ctx.step;
    if (sigma_ <= 0.0f) return;
    const ParticleView& p = ctx.particles;
    const float h = ctx.kernels.supportRadius;
    const Vec3f* normal = cols.normal.data();
    const float* lap = cols.laplacian.data();
    const float rho0[kPhaseCount] = {ctx.phases[kLiquid].restDensity, ctx.phases[kAir].restDensity};
    const float scale[kPhaseCount] = {inertiaScale(ctx.phases[kLiquid]), inertiaScale(ctx.phases[kAir])};
    if (curvature_ == Curvature::Divergence) divergenceCurvature(ctx, normal);
    // A free surface with nothing beyond it: the liquid side's half of the colour step
    // (SurfaceTension_Thesis.h).
    const float sigma = withoutAir_ && singlePhase(p, &only) && only == kLiquid ? 2.0f * sigma_ : sigma_;
    ctx.jobs.parallelFor("twophase.surfaceTension", p.count, 1024, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const Vec3f f = curvature_ == Curvature::Divergence
                                ? (unit_[i] == Vec3f{} ? Vec3f{} : normal[i] * (sigma * kappa_[i]))
                                : surfaceForceDensity(sigma, threshold_, h, normal[i], lap[i]);
            // 3.11: a = f / rho_i (density guarded against an empty neighbourhood), times
            // m / inertia (air: added mass).
            const float rho = std::max(p.density[i], 0.5f * rho0[p.phase[i]]);
            p.acceleration[i] += f * (scale[p.phase[i]] / rho);
        }
    });
}

void SurfaceTension_Thesis::divergenceCurvature(ForceContext& ctx, const Vec3f* normal) {
    const ParticleView& p = ctx.particles;
    const float h = ctx.kernels.supportRadius;
    const Poly6 k(h);
    unit_.resize(p.count);
    kappa_.resize(p.count);
    for (std::size_t i = 0; i < p.count; ++i) {
        const float len = length(normal[i]);
        unit_[i] = len * h > threshold_ && len > 0.0f ? normal[i] / len : Vec3f{};
    }
    const NeighbourLists& nb = ctx.neighbours;
    ctx.jobs.parallelFor("twophase.curvature", p.count, 512, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const Vec3f ni = unit_[i];
            if (ni == Vec3f{}) {
                kappa_[i] = 0.0f;
                continue;
            }
            // Morris 2000, eqs. 22-23: over the neighbours with a reliable normal, normalised
            // by the kernel share they cover (self included; the rest volumes V_j, equal for
            // every phase, cancel).
            float div = 0.0f, cover = k.W(0.0f);
            const Vec3f xi = p.position[i];
            for (std::uint32_t j : nb.of(i)) {
                const Vec3f nj = unit_[j];
                if (nj == Vec3f{}) continue;
                const Vec3f rij = xi - p.position[j];
                const float r2 = lengthSquared(rij);
                div += dot(nj - ni, rij) * k.gradFactor(r2);
                cover += k.W(r2);
            }
            kappa_[i] = cover > 0.0f ? -div / cover : 0.0f;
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
                                                   float(parameters.number("threshold", 0.1)),
                                                   float(parameters.number("wallColour", 0.0)),
                                                   parameters.number("curvature", 0) != 0 ? Curvature::Divergence
                                                                                          : Curvature::Laplacian,
                                                   parameters.number("withoutAir", 0) != 0);
}

}  // namespace mn::sph::twophase
