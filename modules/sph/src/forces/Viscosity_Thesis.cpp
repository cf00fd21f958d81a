// Viscosity by the thesis's equation 3.13 with the physical sign (damps
// relative motion), per-particle masses and the two phases' viscosities averaged:
//   f_i^v = sum_j (mu_i + mu_j)/2 * m_j (v_j - v_i)/rho_j * lap W_visc(r_ij)
//   a_i  += f_i^v / rho_i                                      (3.11)
// with the viscosity Laplacian of Mueller et al. 2003 (positive on [0, h)).
// Walls (parameter "boundaryViscosity" mu_b, 0 = free slip): boundary particle b
// acts as mass psi_b = rho0_i V_b (Akinci 2012) with density rho0_i moving at
// the container's velocity:
//   a_i += mu_b / rho_i * sum_b V_b (v_b - v_i) lap W(r_ib)
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "minnaert/sph/Force.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "forces/Viscosity_Thesis.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "PairLanes.h"

HWY_BEFORE_NAMESPACE();
namespace mn::sph {
namespace HWY_NAMESPACE {
namespace {
class ViscosityThesis final : public Force {
public:
    explicit ViscosityThesis(float boundaryViscosity) : boundaryViscosity_(boundaryViscosity) {}
    const char* name() const override { return "viscosity"; }
    void apply(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        float mass[kPhaseCount], mu[kPhaseCount], scale[kPhaseCount];
        for (std::size_t p = 0; p < kPhaseCount; ++p) {
            mass[p] = ctx.phases.phase[p].particleMass;
            mu[p] = ctx.phases.phase[p].viscosity;
            scale[p] = inertiaScale(ctx.phases.phase[p]);  // m / inertia (air: added mass)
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
            // Per pair w = c_j / rho_j * lap W(r_ij), c_j = (mu_i + mu_j)/2 m_j, and the sum of
            // (v_j - v_i) w in 4 lanes (PairLanes.h), with r_ij from the lists' |x_i - x_j|^2
            // (this step's positions).
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const Vec3f xi = P.position[i], vi = P.velocity[i];
                const float mui = mu[P.phase[i]];
                const auto list = ctx.neighbours.of(i);
                const float* r2 = ctx.neighbours.distances2Of(i).data();
                auto coef = [&](std::uint32_t j) {
                    if constexpr (kUniform) return cUniform;
                    else return 0.5f * (mui + mu[P.phase[j]]) * mass[P.phase[j]];
                };
                Vec3f sum;
                {
                    const D4 d;
                    const V4 vix = hn::Set(d, vi.x), viy = hn::Set(d, vi.y), viz = hn::Set(d, vi.z);
                    const V4 h4 = hn::Set(d, K.h), visc4 = hn::Set(d, K.visc);
                    V4 ax = hn::Zero(d), ay = hn::Zero(d), az = hn::Zero(d);
                    forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                        alignas(16) float d2[4];
                        for (std::size_t l = 0; l < 4; ++l) d2[l] = r2[t + std::min(l, lanes - 1)];
                        V4 X, Y, Z;
                        gather3(P.velocity, j, X, Y, Z);
                        const V4 rho = set4(P.density[j[0]], P.density[j[1]], P.density[j[2]], P.density[j[3]]);
                        const V4 c = set4(coef(j[0]), coef(j[1]), coef(j[2]), coef(j[3]));
                        const V4 rr = hn::Sqrt(hn::Load(d, d2));
                        // lap W = visc (h - r) for r < h, else 0 (MuellerKernel::viscosityLaplacian).
                        const V4 lap = hn::IfThenElseZero(hn::Lt(rr, h4), hn::Mul(visc4, hn::Sub(h4, rr)));
                        const V4 w = keepLanes(hn::Mul(hn::Div(c, rho), lap), lanes);
                        ax = hn::Add(ax, hn::Mul(hn::Sub(X, vix), w));
                        ay = hn::Add(ay, hn::Mul(hn::Sub(Y, viy), w));
                        az = hn::Add(az, hn::Mul(hn::Sub(Z, viz), w));
                    });
                    sum = {sumLanes(ax), sumLanes(ay), sumLanes(az)};
                }
                if (muB > 0) {
                    for (const std::uint32_t b : ctx.boundaryNeighbours.of(i)) {
                        const Vec3f d = xi - B.position[b];
                        const float rr = std::sqrt(dot(d, d));
                        sum += (B.velocity[b] - vi) * (muB * B.volume[b] * K.viscosityLaplacian(rr));
                    }
                }
                P.acceleration[i] += sum * (scale[P.phase[i]] / P.density[i]);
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

// The force compiled for this target (HWY_DYNAMIC_DISPATCH picks one per force made).
Force* MakeViscosityThesis(float boundaryViscosity) { return new ViscosityThesis(boundaryViscosity); }

}  // namespace HWY_NAMESPACE
}  // namespace mn::sph
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace mn::sph {

HWY_EXPORT(MakeViscosityThesis);

std::unique_ptr<Force> makeViscosityThesis(const ForceParameters& p) {
    return std::unique_ptr<Force>(HWY_DYNAMIC_DISPATCH(MakeViscosityThesis)(float(p.number("boundaryViscosity", 0.0))));
}

}  // namespace mn::sph
#endif
