// XSPH velocity smoothing (Monaghan 1989, "On the problem of penetration in particle
// methods"; Macklin & Mueller 2013, eq. 17): each step moves a particle's velocity
// towards the kernel-weighted mean of its neighbours' of the same phase,
//   v_i += c sum_j V_j (v_j - v_i) W_ij,   V_j = 1 / delta_j (= m_j / rho_j),
// written as the acceleration (c / dt) sum_j V_j (v_j - v_i) W_ij. It damps the
// particle-scale velocity noise that no physical viscosity reaches at these spacings
// (water's damps a particle-scale mode in ~h^2 / nu = 600 s at h = 2.5 cm), and leaves
// flows on scales of several h nearly untouched. Momentum is conserved pair by pair for
// equal volumes; pairs of different phases are left to the pressure projection and the
// viscosity (an air-water pair would trade momentum by volume, not mass).
// Parameter "coefficient" c in [0, 1] (per step); scene key liquid.xsph.
#include <algorithm>

#include "minnaert/sph/Force.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "forces/Viscosity_XSPH.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "PairLanes.h"

HWY_BEFORE_NAMESPACE();
namespace mn::sph {
namespace HWY_NAMESPACE {
namespace {
class ViscosityXsph final : public Force {
public:
    explicit ViscosityXsph(float c) : c_(c) {}
    const char* name() const override { return "xsph"; }
    void apply(ForceContext& ctx) override {
        if (c_ <= 0 || ctx.dt <= 0) return;
        const ParticleView P = ctx.particles;
        float mass[kPhaseCount];
        for (std::size_t p = 0; p < kPhaseCount; ++p) mass[p] = ctx.phases.phase[p].particleMass;
        const float scale = c_ / ctx.dt;
        ctx.kernels.dispatch([&](const auto& K) {
            ctx.jobs.parallelFor("sph.force.xsph", P.count, 512, [&](IndexRange r, unsigned) {
                PairScratch S(ctx.neighbours.stride);
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f vi = P.velocity[i];
                    const std::uint8_t pi = P.phase[i];
                    const auto list = ctx.neighbours.of(i);
                    const std::size_t m = list.size();
                    {
                        // W_ij from the lists' |x_i - x_j|^2 in a loop the compiler vectorises.
                        const float* __restrict r2 = ctx.neighbours.distances2Of(i).data();
                        float* __restrict w = S.a;
                        for (std::size_t t = 0; t < m; ++t) w[t] = K.W(r2[t]);
                    }
                    // Summed in 4 lanes in list order (PairLanes.h), the same on every build:
                    // lane l takes the entries t = l mod 4; pairs of another phase add nothing.
                    Vec3f sum;
                    {
                        const D4 d;
                        const V4 vix = hn::Set(d, vi.x), viy = hn::Set(d, vi.y), viz = hn::Set(d, vi.z);
                        const V4 mi = hn::Set(d, mass[pi]);
                        V4 ax = hn::Zero(d), ay = hn::Zero(d), az = hn::Zero(d);
                        forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                            alignas(16) float w4[4];
                            alignas(16) std::uint32_t same[4];
                            for (std::size_t l = 0; l < 4; ++l) {
                                w4[l] = S.a[t + std::min(l, lanes - 1)];
                                same[l] = l < lanes && P.phase[j[l]] == pi ? ~0u : 0u;
                            }
                            V4 X, Y, Z;
                            gather3(P.velocity, j, X, Y, Z);
                            const V4 rho = set4(P.density[j[0]], P.density[j[1]], P.density[j[2]], P.density[j[3]]);
                            const auto keep = hn::MaskFromVec(hn::BitCast(d, hn::Load(hn::RebindToUnsigned<D4>(), same)));
                            // V_j W_ij, V_j = m / rho_j, zero where the lane is off.
                            const V4 w = hn::IfThenElseZero(keep, hn::Mul(hn::Div(mi, rho), hn::Load(d, w4)));
                            ax = hn::Add(ax, hn::IfThenElseZero(keep, hn::Mul(hn::Sub(X, vix), w)));
                            ay = hn::Add(ay, hn::IfThenElseZero(keep, hn::Mul(hn::Sub(Y, viy), w)));
                            az = hn::Add(az, hn::IfThenElseZero(keep, hn::Mul(hn::Sub(Z, viz), w)));
                        });
                        sum = {sumLanes(ax), sumLanes(ay), sumLanes(az)};
                    }
                    P.acceleration[i] += sum * scale;
                }
            });
            return 0;
        });
    }

private:
    float c_;
};
}  // namespace

// The force compiled for this target (HWY_DYNAMIC_DISPATCH picks one per force made).
Force* MakeViscosityXsph(float c) { return new ViscosityXsph(c); }

}  // namespace HWY_NAMESPACE
}  // namespace mn::sph
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace mn::sph {

HWY_EXPORT(MakeViscosityXsph);

std::unique_ptr<Force> makeViscosityXsph(const ForceParameters& p) {
    const float c = float(std::clamp(p.number("coefficient", 0.0), 0.0, 1.0));
    return std::unique_ptr<Force>(HWY_DYNAMIC_DISPATCH(MakeViscosityXsph)(c));
}

}  // namespace mn::sph
#endif
