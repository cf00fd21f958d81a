// Weakly compressible SPH, the thesis's solver (ch. 3.1):
//   state equation "wcsph"  p_i = k (rho_i - rho0)                       (3.10, 3.19, 3.20)
//   state equation "tait"   p_i = B ((rho_i/rho0)^gamma - 1), B = rho0 k / gamma
//                           (Becker & Teschner 2007; k = c^2, the same speed of sound)
//   pressure force          f_i = - sum_j m_j (p_i + p_j) / rho_j grad W_ij,  a_i = f_i / rho_i
//                           (3.12 without its 1/2: sum_j V_j p_i grad W_ij ~ p_i grad 1 = 0 in
//                           a full neighbourhood, so 3.12 gives grad p / 2 and a resting column
//                           stood at twice rho g d; antisymmetric pair by pair as 3.12)
//   walls (Akinci 2012, eq. 10, with the pressure mirrored, p_b = p_i, rho_b = rho_i, as a
//   fluid pair would read it):
//                           a_i += - sum_b psi_b 2 p_i / rho_i^2 grad W_ib,  psi_b = rho0_i V_b
// Negative pressures are clamped to 0 unless configured otherwise (no tensile clumping
// at the free surface). Time step: acoustic CFL dt <= 0.4 (h/2) / (c + v_max).
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "minnaert/sph/PressureSolver.h"

namespace mn::sph {

namespace {
class WeaklyCompressible final : public PressureSolver {
public:
    WeaklyCompressible(const SolverConfig& c, bool tait) : config_(c), tait_(tait) {}
    const char* name() const override { return tait_ ? "tait" : "wcsph"; }

    void pressureSolve(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        float mass[kPhaseCount], rho0[kPhaseCount], k[kPhaseCount];
        for (std::size_t p = 0; p < kPhaseCount; ++p) {
            mass[p] = ctx.phases.phase[p].particleMass;
            rho0[p] = ctx.phases.phase[p].restDensity;
            k[p] = ctx.phases.phase[p].stiffness;
        }
        const float gamma = config_.taitExponent;
        const bool clamp = config_.clampNegativePressure;
        const bool tait = tait_;
        ctx.jobs.parallelFor("sph.wcsph.state", P.count, 4096, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const std::uint8_t ph = P.phase[i];
                float p = tait ? rho0[ph] * k[ph] / gamma * (std::pow(P.density[i] / rho0[ph], gamma) - 1.0f)
                               : k[ph] * (P.density[i] - rho0[ph]);
                if (clamp) p = std::max(p, 0.0f);
                P.pressure[i] = p;
            }
        });
        const BoundaryParticles& B = ctx.container.boundary();
        const float dt = ctx.dt;
        std::uint8_t only = kLiquid;
        const bool uniform = singlePhase(P, &only);
        ctx.kernels.dispatch([&](const auto& K) {
          auto body = [&](IndexRange r, auto uniformTag) {
                constexpr bool kUniform = decltype(uniformTag)::value;
                const float mOnly = mass[only];
                // Per pair in three passes so that the square roots and divisions run
                // 4 (or 8) at a time: gather (j order), vectorised factors, then the
                // sum in j order (the same operations in the same order as one loop).
                PairScratch S(ctx.neighbours.stride);
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f xi = P.position[i];
                    const float pi = P.pressure[i], rhoi = P.density[i];
                    const auto list = ctx.neighbours.of(i);
                    const std::size_t m = list.size();
                    for (std::size_t t = 0; t < m; ++t) {
                        const std::uint32_t j = list[t];
                        const Vec3f d = xi - P.position[j];
                        S.dx[t] = d.x;
                        S.dy[t] = d.y;
                        S.dz[t] = d.z;
                        S.a[t] = (kUniform ? mOnly : mass[P.phase[j]]) * (pi + P.pressure[j]);
                        S.b[t] = P.density[j];
                    }
                    // s_ij grad factor: m_j (p_i + p_j) / rho_j * g(r_ij).
                    {
                        // |x_i - x_j|^2 as the list build computed it (this step's positions).
                        const float* __restrict r2 = ctx.neighbours.distances2Of(i).data();
                        const float* __restrict den = S.b;
                        float* __restrict s = S.a;
                        for (std::size_t t = 0; t < m; ++t) s[t] = s[t] / den[t] * K.gradFactor(std::sqrt(r2[t]));
                    }
                    Vec3f f{};
                    for (std::size_t t = 0; t < m; ++t) {
                        f.x -= S.dx[t] * S.a[t];
                        f.y -= S.dy[t] * S.a[t];
                        f.z -= S.dz[t] * S.a[t];
                    }
                    Vec3f a = f / rhoi;
                    if (pi != 0) {
                        const float psiScale = 2.0f * rho0[P.phase[i]] * pi / (rhoi * rhoi);
                        for (const std::uint32_t b : ctx.boundaryNeighbours.of(i)) {
                            const Vec3f d = xi - B.position[b];
                            const float rr = std::sqrt(dot(d, d));
                            a -= d * (psiScale * B.volume[b] * K.gradFactor(rr));
                        }
                    }
                    P.acceleration[i] += a;
                    P.velocity[i] += a * dt;
                }
          };
            ctx.jobs.parallelFor("sph.wcsph.pressureForce", P.count, 512, [&](IndexRange r, unsigned) {
                if (uniform) body(r, std::true_type{});
                else body(r, std::false_type{});
            });
            return 0;
        });
        stats_ = {};
    }

    float maxTimeStep(const ForceContext& ctx, float maxSpeed) const override {
        float c = 0;
        // Pressure waves move the liquid's inertia: c_p^2 = k_p rho0_p / rho0_liquid (= k for the
        // liquid; air coupled by added mass and drag, docs/TWOPHASE.md). [two-phase edit]
        const float rhoL = ctx.phases.phase[kLiquid].restDensity;
        for (std::size_t p = 0; p < kPhaseCount; ++p)
            c = std::max(c, std::sqrt(ctx.phases.phase[p].stiffness * ctx.phases.phase[p].restDensity / rhoL));
        return 0.4f * (0.5f * ctx.kernels.supportRadius) / (c + maxSpeed);
    }

private:
    SolverConfig config_;
    bool tait_;
};
}  // namespace

std::unique_ptr<PressureSolver> makeWcsph(const SolverConfig& c) {
    return std::make_unique<WeaklyCompressible>(c, false);
}
std::unique_ptr<PressureSolver> makeTait(const SolverConfig& c) {
    return std::make_unique<WeaklyCompressible>(c, true);
}

}  // namespace mn::sph
