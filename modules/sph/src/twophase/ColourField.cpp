#include "minnaert/sph/twophase/ColourField.h"

#include <cmath>

namespace mn::sph::twophase {

float latticeKernelSum(float spacing, float supportRadius) {
    const Poly6 k(supportRadius);
    const int n = int(std::ceil(supportRadius / spacing)) + 1;
    const float v0 = spacing * spacing * spacing;
    double sum = 0;
    for (int z = -n; z <= n; ++z)
        for (int y = -n; y <= n; ++y)
            for (int x = -n; x <= n; ++x) {
                const float r2 = spacing * spacing * float(x * x + y * y + z * z);
                sum += double(v0 * k.W(r2));
            }
    return float(sum);
}

ColourColumns registerColourColumns(Table& table) {
    ColourColumns c;
    c.colour = table.addColumn<float>("twophase.colour");
    c.normal = table.addColumn<Vec3f>("twophase.colourNormal");
    c.laplacian = table.addColumn<float>("twophase.colourLaplacian");
    return c;
}

void computeColourField(ForceContext& ctx, const ColourColumns& columns, float wallColour) {
    MN_TRACE_ZONE(ctx.trace, "twophase.colourField");
    const ParticleView& p = ctx.particles;
    const Poly6 k(ctx.kernels.supportRadius);
    // Rest volume V0 = m / rho0 of a liquid particle (3.14), divided by the bulk sum.
    const PhaseParams& liquid = ctx.phases[kLiquid];
    const float v0 = liquid.particleMass > 0 ? liquid.particleMass / liquid.restDensity
                                             : ctx.spacing * ctx.spacing * ctx.spacing;
    const float bulk = latticeKernelSum(ctx.spacing, ctx.kernels.supportRadius) /
                       (ctx.spacing * ctx.spacing * ctx.spacing) * v0;
    const float scale = v0 / bulk;
    float* colour = columns.colour.data();
    Vec3f* normal = columns.normal.data();
    float* laplacian = columns.laplacian.data();
    const NeighbourLists& nb = ctx.neighbours;
    const NeighbourLists& bnb = ctx.boundaryNeighbours;
    const BoundaryParticles& B = ctx.container.boundary();
    const float wallPerV0 = wallColour / v0;  // a_w V_b / V0 per sample
    const float colourOf[kPhaseCount] = {ctx.phases[kLiquid].colour, ctx.phases[kAir].colour};
    ctx.jobs.parallelFor("twophase.colourField", p.count, 256, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const Vec3f xi = p.position[i];
            const float ai = colourOf[p.phase[i]];
            float c = ai * k.W(0.0f);
            float lap = ai * k.laplacian(0.0f);
            Vec3f n{};
            for (std::uint32_t j : nb.of(i)) {
                const float aj = colourOf[p.phase[j]];
                if (aj == 0.0f) continue;
                const Vec3f rij = xi - p.position[j];
                const float r2 = lengthSquared(rij);
                c += aj * k.W(r2);
                n += rij * (aj * k.gradFactor(r2));
                lap += aj * k.laplacian(r2);
            }
            if (wallColour != 0.0f)
                for (std::uint32_t b : bnb.of(i)) {
                    const Vec3f rib = xi - B.position[b];
                    const float r2 = lengthSquared(rib);
                    const float ab = wallPerV0 * B.volume[b];
                    c += ab * k.W(r2);
                    n += rib * (ab * k.gradFactor(r2));
                    lap += ab * k.laplacian(r2);
                }
            colour[i] = c * scale;
            normal[i] = n * scale;
            laplacian[i] = lap * scale;
        }
    });
}

}  // namespace mn::sph::twophase
