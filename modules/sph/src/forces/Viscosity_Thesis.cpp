// Viscosity by the thesis's equation 3.13 with the physical sign (damps
// relative motion), per-particle masses and the two phases' viscosities averaged:
//   f_i^v = sum_j (mu_i + mu_j)/2 * m_j (v_j - v_i)/rho_j * lap W_visc(r_ij)
//   a_i  += f_i^v / rho_i                                      (3.11)
// with the viscosity Laplacian of Mueller et al. 2003 (positive on [0, h)).
// Walls (parameter "boundaryViscosity" mu_b, 0 = free slip): boundary particle b
// acts as mass psi_b = rho0_i V_b (Akinci 2012) with density rho0_i moving at
// the container's velocity:
//   a_i += mu_b / rho_i * sum_b V_b (v_b - v_i) lap W(r_ib)
#include <type_traits>

#include "minnaert/sph/Force.h"

namespace mn::sph {

namespace {
class ViscosityThesis final : public Force {
public:
    explicit ViscosityThesis(float boundaryViscosity) : boundaryViscosity_(boundaryViscosity) {}
    const char* name() const override { return "viscosity"; }
    void apply(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        float mass[kPhaseCount], mu[kPhaseCount];
        for (std::size_t p = 0; p < kPhaseCount; ++p) {
            mass[p] = ctx.phases.phase[p].particleMass;
            mu[p] = ctx.phases.phase[p].viscosity;
        }
        const auto& K = ctx.kernels.mueller;
        const BoundaryParticles& B = ctx.container.boundary();
        const float muB = boundaryViscosity_;
        std::uint8_t only = kLiquid;
        const bool uniform = singlePhase(P, &only);
        // One phase: the pair coefficient 0.5 (mu_i + mu_j) m_j is the same for every pair.
        const float cUniform = 0.5f * (mu[only] + mu[only]) * mass[only];
        auto body = [&](IndexRange r, auto uniformTag) {
            constexpr bool kUniform = decltype(uniformTag)::value;
            // Per pair in three passes (gather, vectorised square roots and divisions,
            // sum in list order): the same operations in the same order as one loop.
            PairScratch S(ctx.neighbours.stride);
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const Vec3f xi = P.position[i], vi = P.velocity[i];
                const float mui = mu[P.phase[i]];
                const auto list = ctx.neighbours.of(i);
                const std::size_t m = list.size();
                for (std::size_t t = 0; t < m; ++t) {
                    const std::uint32_t j = list[t];
                    if constexpr (kUniform) S.b[t] = cUniform;
                    else S.b[t] = 0.5f * (mui + mu[P.phase[j]]) * mass[P.phase[j]];
                    S.c[t] = P.density[j];
                    const Vec3f dv = P.velocity[j] - vi;
                    S.dx[t] = dv.x;
                    S.dy[t] = dv.y;
                    S.dz[t] = dv.z;
                }
                {
                    // |x_i - x_j|^2 as the list build computed it (this step's positions).
                    const float* __restrict r2 = ctx.neighbours.distances2Of(i).data();
                    const float* __restrict rho = S.c;
                    float* __restrict w = S.b;
                    for (std::size_t t = 0; t < m; ++t) w[t] = w[t] / rho[t] * K.viscosityLaplacian(std::sqrt(r2[t]));
                }
                Vec3f sum{};
                for (std::size_t t = 0; t < m; ++t) {
                    sum.x += S.dx[t] * S.b[t];
                    sum.y += S.dy[t] * S.b[t];
                    sum.z += S.dz[t] * S.b[t];
                }
                if (muB > 0) {
                    for (const std::uint32_t b : ctx.boundaryNeighbours.of(i)) {
                        const Vec3f d = xi - B.position[b];
                        const float rr = std::sqrt(dot(d, d));
                        sum += (B.velocity[b] - vi) * (muB * B.volume[b] * K.viscosityLaplacian(rr));
                    }
                }
                P.acceleration[i] += sum / P.density[i];
            }
        };
        ctx.jobs.parallelFor("sph.force.viscosity", P.count, 512, [&](IndexRange r, unsigned) {
            if (uniform) body(r, std::true_type{});
            else body(r, std::false_type{});
        });
    }

private:
    float boundaryViscosity_;
};
}  // namespace

std::unique_ptr<Force> makeViscosityThesis(const ForceParameters& p) {
    return std::make_unique<ViscosityThesis>(float(p.number("boundaryViscosity", 0.0)));
}

}  // namespace mn::sph
