// Divergence-free SPH (Bender & Koschier 2015, "Divergence-free smoothed particle
// hydrodynamics"; 2017 TVCG version), written with a pressure-like stiffness
// kappa = p / rho^2 so that the pressure acceleration is the symmetric
//   a_i = - sum_j m_j (kappa_i + kappa_j) grad W_ij - sum_b psi_b kappa_i grad W_ib   (2015 eq. 7/8 form)
// with walls as Akinci 2012 boundary particles (psi_b = rho0_i V_b).
//
// Factor (2015 eq. 8, multi-mass form):
//   D_i = |sum_j m_j grad W_ij + sum_b psi_b grad W_ib|^2 + m_i sum_j m_j |grad W_ij|^2
// Density rate:  Drho_i/Dt = sum_j m_j (v_i - v_j).grad W_ij + sum_b psi_b (v_i - v_b).grad W_ib
// Constant-density solve (2015 alg. 3): rho*_i = rho_i + dt Drho_i/Dt,
//   kappa_i += (rho*_i - rho0_i) / (dt^2 D_i)   (projected so kappa_i >= 0),
//   v_i -= dt (sum_j m_j (dk_i + dk_j) grad W_ij + sum_b psi_b dk_i grad W_ib),
//   until the average of max(rho*_i/rho0_i - 1, 0) is below `tolerance`.
//   At least minIterations updates; when the error is within the tolerance before the
//   last of them, it is applied without a rate pass after it (no check could stop earlier).
// Divergence solve (2015 alg. 2): the same with Drho/Dt (kappaV_i += Drho_i/Dt / (dt D_i))
//   until the average Drho/Dt / rho0 is below `divergenceTolerance` [1/s]; particles with
//   less than half a full neighbourhood are left out (free surface).
// Both warm-start from the previous step's kappa (columns sph.kappa, sph.kappaV); the
// constant-density solve keeps warmStartScale (0.5) of it, and only where the particle
// is predicted to compress, as SPlisHSPlasH's DFSPH does (a full warm start kept the
// stiffness of expanded particles and the resting tank never calmed: docs/SPH.md).
// Walls (solver.wallPressure, default): the boundary particles near the fluid are
// constraints of their own with stiffness kappa_b (solvers/WallConstraints.h), so the
// wall terms above read sum_b psi_b (kappa_i + kappa_b) grad W_ib and the wall
// samples' rates join the solve; off, kappa_b = 0 (Akinci's pressure mirrored once).
// The pressure column is p_i = (kappa_i + kappaV_i) rho_i^2; boundaryPressure() gives
// p_b = (kappa_b + kappaV_b) rho0^2 of the boundary particles.
// Speed: the factor pass keeps grad W of every pair (positions move only in
// integration), and the iterations read them 4 pairs at a time (docs/SPH.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/LU>

#include "minnaert/sph/PressureSolver.h"
#include "PairLanes.h"
#include "Simd.h"
#include "solvers/WallConstraints.h"

namespace mn::sph {

namespace {

// 1 / D_i, the Jacobi diagonal of particle i from G = sum_j m_j grad W_ij, Gb = sum_b psi_b
// grad W_ib and Sum = sum_j m_j |grad W_ij|^2: the rate row (G + Gb) times the velocity
// column (G + mirror Gb), plus m_i Sum (0 where D vanishes).
inline float inverseDiagonal(Vec3f G, Vec3f Gb, float Sum, float mi, float mirror) {
    const float D = dot(G + Gb, G + Gb * mirror) + mi * Sum;
    return D > 1e-20f ? 1.0f / D : 0.0f;
}

struct ErrSum {
    double sum = 0;
    std::size_t n = 0;
};

class Dfsph final : public PressureSolver {
public:
    explicit Dfsph(const SolverConfig& c) : config_(c) {}
    const char* name() const override { return "dfsph"; }

    void prepare(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        const std::size_t n = P.count;
        loadPhases(ctx);
        uniform_ = singlePhase(P, &only_);
        invD_.resize(n);
        full_.resize(n);
        inc_.resize(n);
        kappa_ = ctx.table.column<float>("sph.kappa").data();
        kappaV_ = ctx.table.column<float>("sph.kappaV").data();
        layoutPairs(ctx);
        const BoundaryParticles& B = ctx.container.boundary();
        const float h = ctx.kernels.supportRadius, s = ctx.spacing;
        const float expected = 4.0f / 3.0f * std::numbers::pi_v<float> * std::pow(h / s, 3.0f);
        const std::uint32_t minNeighbours = std::uint32_t(0.5f * expected);
        const float mirror = mirror_;
        ctx.kernels.dispatch([&](const auto& K) {
            ctx.jobs.parallelFor("sph.dfsph.factor", n, 512, [&](IndexRange r, unsigned) {
                const float mOnly = mass_[only_];
                PairScratch S(ctx.neighbours.stride);
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f xi = P.position[i];
                    const float rho0i = rho0_[P.phase[i]];
                    const auto list = ctx.neighbours.of(i);
                    const std::size_t m = list.size();
                    // grad W_ij of every pair, kept for all passes of this step: the factors in
                    // a loop the compiler vectorises (square roots, divisions) from the lists'
                    // |x_i - x_j|^2 (bit for bit lengthSquared(x_i - x_j), so the same gradients
                    // as K.gradW(d, length(d))), then x_i - x_j and the sums 4 pairs at a time.
                    {
                        const float* __restrict r2 = ctx.neighbours.distances2Of(i).data();
                        float* __restrict g = S.a;
                        for (std::size_t t = 0; t < m; ++t) g[t] = K.gradFactor(std::sqrt(r2[t]));
                    }
                    float* __restrict gx = gx_.data() + off_[i];
                    float* __restrict gy = gy_.data() + off_[i];
                    float* __restrict gz = gz_.data() + off_[i];
                    std::copy(list.begin(), list.end(), idx_.data() + off_[i]);
                    Vec3f G{}, Gb{};
                    float Sum = 0;  // sum_j m_j |grad W_ij|^2
#if MN_SPH_SSE2
                    {
                        const __m128 xx = _mm_set1_ps(xi.x), xy = _mm_set1_ps(xi.y), xz = _mm_set1_ps(xi.z);
                        __m128 Gx = _mm_setzero_ps(), Gy = _mm_setzero_ps(), Gz = _mm_setzero_ps(), S4 = _mm_setzero_ps();
                        // Lanes past the list's end (the last group) read the scratch's spare
                        // (finite) entries, are masked off and not stored.
                        auto group = [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                            __m128 X, Y, Z;
                            gather3(P.position, j, X, Y, Z);
                            const __m128 g = _mm_loadu_ps(S.a + t);
                            const __m128 wx = _mm_mul_ps(_mm_sub_ps(xx, X), g);
                            const __m128 wy = _mm_mul_ps(_mm_sub_ps(xy, Y), g);
                            const __m128 wz = _mm_mul_ps(_mm_sub_ps(xz, Z), g);
                            if (lanes == 4) {
                                _mm_storeu_ps(gx + t, wx);
                                _mm_storeu_ps(gy + t, wy);
                                _mm_storeu_ps(gz + t, wz);
                            } else {
                                alignas(16) float e[12];
                                _mm_store_ps(e, wx);
                                _mm_store_ps(e + 4, wy);
                                _mm_store_ps(e + 8, wz);
                                for (std::size_t l = 0; l < lanes; ++l) {
                                    gx[t + l] = e[l];
                                    gy[t + l] = e[4 + l];
                                    gz[t + l] = e[8 + l];
                                }
                            }
                            __m128 mj;
                            if (uniform_) mj = _mm_set1_ps(mOnly);
                            else mj = _mm_setr_ps(mass_[P.phase[j[0]]], mass_[P.phase[j[1]]], mass_[P.phase[j[2]]],
                                                  mass_[P.phase[j[3]]]);
                            const __m128 keep = laneMask(lanes);
                            Gx = _mm_add_ps(Gx, _mm_and_ps(_mm_mul_ps(wx, mj), keep));
                            Gy = _mm_add_ps(Gy, _mm_and_ps(_mm_mul_ps(wy, mj), keep));
                            Gz = _mm_add_ps(Gz, _mm_and_ps(_mm_mul_ps(wz, mj), keep));
                            const __m128 w2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(wx, wx), _mm_mul_ps(wy, wy)), _mm_mul_ps(wz, wz));
                            S4 = _mm_add_ps(S4, _mm_and_ps(_mm_mul_ps(mj, w2), keep));
                        };
                        forEachGroup(list, group);
                        G = {sumLanes(Gx), sumLanes(Gy), sumLanes(Gz)};
                        Sum = sumLanes(S4);
                    }
#else
                    {
                        Vec3f Gl[4] = {};
                        float Sl[4] = {};
                        for (std::size_t t = 0; t < m; ++t) {
                            const Vec3f w = (xi - P.position[list[t]]) * S.a[t];
                            gx[t] = w.x;
                            gy[t] = w.y;
                            gz[t] = w.z;
                            const float mj = uniform_ ? mOnly : mass_[P.phase[list[t]]];
                            Gl[t & 3] += w * mj;
                            Sl[t & 3] += mj * dot(w, w);
                        }
                        G = (Gl[0] + Gl[1]) + (Gl[2] + Gl[3]);
                        Sum = (Sl[0] + Sl[1]) + (Sl[2] + Sl[3]);
                    }
#endif
                    const auto blist = ctx.boundaryNeighbours.of(i);
                    Vec3f* __restrict bg = bg_.data() + boff_[i];
                    for (std::size_t t = 0; t < blist.size(); ++t) {
                        const std::uint32_t b = blist[t];
                        const Vec3f d = xi - B.position[b];
                        bg[t] = K.gradW(d, length(d));
                        Gb += bg[t] * (rho0i * B.volume[b]);
                    }
                    invD_[i] = inverseDiagonal(G, Gb, Sum, mass_[P.phase[i]], mirror);
                    full_[i] = m + blist.size() >= minNeighbours;
                }
            });
            return 0;
        });
        if (config_.gradientCorrection) correctGradients(ctx);
        if (config_.wallPressure) walls_.prepare(ctx, mass_, rho0_[kLiquid], minNeighbours);
    }

    std::span<const float> boundaryPressure() const override { return walls_.pressure(); }

    void beforeForces(ForceContext& ctx) override {
        stats_.divergenceIterations = 0;
        stats_.divergenceError = 0;
        if (!config_.divergenceSolve) return;
        const ParticleView P = ctx.particles;
        const std::size_t n = P.count;
        const float dt = ctx.dt;
        if (config_.warmStart) {
            applyCorrection(ctx, kappaV_, false, dt);
        } else {
            std::fill(kappaV_, kappaV_ + n, 0.0f);
            walls_.clear(false);
        }
        int it = 0;
        float err = 0;
        const float omega = config_.relaxation;
        for (;;) {
            // Pass A: density rate and stiffness increment.
            const ErrSum e = withMass([&](auto uniformTag) {
                return parallelReduce(
                    ctx.jobs, "sph.dfsph.divergenceRate", n, 512, ErrSum{}, partials_,
                    [&](IndexRange r) {
                        ErrSum l;
                        for (std::size_t i = r.begin; i < r.end; ++i) {
                            const float rate = full_[i] ? densityRate<decltype(uniformTag)::value>(ctx, i) : 0.0f;
                            // Projected (kappaV >= 0): an expanding particle only gives back stiffness.
                            const float inc = omega * rate * invD_[i] / dt;
                            inc_[i] = full_[i] ? std::max(inc, -kappaV_[i]) : -kappaV_[i];
                            l.sum += double(std::max(rate, 0.0f) / rho0_[P.phase[i]]);
                            ++l.n;
                        }
                        return l;
                    },
                    [](ErrSum a, ErrSum b) { return ErrSum{a.sum + b.sum, a.n + b.n}; });
            });
            if (config_.wallPressure) walls_.increments(ctx, false, omega);
            err = e.n ? float(e.sum / double(e.n)) : 0.0f;
            if ((err <= config_.divergenceTolerance && it >= 1) || it >= config_.maxIterations) break;
            applyIncrement(ctx, kappaV_, false, dt);
            ++it;
            // The error was within the tolerance before this update, which was only taken
            // to complete the minimum: stop without the rate pass that would check it again.
            if (err <= config_.divergenceTolerance && it >= 1) break;
        }
        stats_.divergenceIterations = it;
        stats_.divergenceError = err;
    }

    void afterForces(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        const std::size_t n = P.count;
        const float dt = ctx.dt;
        if (config_.warmStart) {
            warmFilter(ctx, kappa_, config_.warmStartScale);
            if (config_.wallPressure) walls_.warmFilter(ctx, config_.warmStartScale);
            applyCorrection(ctx, kappa_, true, dt);
        } else {
            std::fill(kappa_, kappa_ + n, 0.0f);
            walls_.clear(true);
        }
        int it = 0;
        float err = 0;
        const float invDt2 = 1.0f / (dt * dt);
        const float omega = config_.relaxation;
        for (;;) {
            const ErrSum e = withMass([&](auto uniformTag) {
                return parallelReduce(
                    ctx.jobs, "sph.dfsph.densityPredict", n, 512, ErrSum{}, partials_,
                    [&](IndexRange r) {
                        ErrSum l;
                        for (std::size_t i = r.begin; i < r.end; ++i) {
                            const float rho0i = rho0_[P.phase[i]];
                            const float predicted =
                                P.density[i] + dt * densityRate<decltype(uniformTag)::value>(ctx, i);
                            const float excess = predicted - rho0i;
                            inc_[i] = std::max(omega * excess * invD_[i] * invDt2, -kappa_[i]);
                            l.sum += double(std::max(excess, 0.0f) / rho0i);
                            ++l.n;
                        }
                        return l;
                    },
                    [](ErrSum a, ErrSum b) { return ErrSum{a.sum + b.sum, a.n + b.n}; });
            });
            if (config_.wallPressure) walls_.increments(ctx, true, omega);
            err = e.n ? float(e.sum / double(e.n)) : 0.0f;
            if ((err <= config_.tolerance && it >= config_.minIterations) || it >= config_.maxIterations) break;
            applyIncrement(ctx, kappa_, true, dt);
            ++it;
            // As in the divergence solve: the last of the minimum iterations, the error
            // already within the tolerance, needs no rate pass after it.
            if (err <= config_.tolerance && it >= config_.minIterations) break;
        }
        stats_.iterations = it;
        stats_.densityError = err;
        ctx.jobs.parallelFor("sph.dfsph.pressure", n, 4096, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i)
                P.pressure[i] = (kappa_[i] + kappaV_[i]) * P.density[i] * P.density[i];
        });
        if (config_.wallPressure) walls_.updatePressure();
    }

private:
    // Kernel-gradient correction (solver.gradientCorrection; Bonet & Lok 1999, eq. 27):
    //   M_i = -sum_j V_j grad W_ij (x_i - x_j)^T - sum_b V_b grad W_ib (x_i - x_b)^T,
    // which is I for an exact first moment; L_i = M_i^-1 makes sum_j V_j (f_j - f_i) L_i
    // grad W_ij exact for linear f. Every fluid pair reads (L_i + L_j) grad W_ij / 2, in the
    // rates and in the force
    //   a_i = -sum_j m_j (kappa_i + kappa_j) (L_i + L_j)/2 grad W_ij
    //         - sum_b psi_b (kappa_i L_i + kappa_b) grad W_ib,
    // antisymmetric pair by pair (momentum conserved) with the projection symmetric; the
    // wall pairs read L_i grad W_ib where kappa_i acts and the plain grad W_ib where the wall
    // sample's kappa_b does (WallConstraints' own rows are uncorrected). D_i is the same
    // formula in the corrected gradients.
    // Where M_i is far from I (free surface, sparse neighbourhoods) L_i fades to I:
    // L = I + w (M^-1 - I), w = 1 for max |M - I| <= 0.1, 0 from 0.3 on (a fade from 0.02
    // to 0.06 calmed the resting tank, 0.8 against 1.3 cm/s, but left its slope at +1.4 %).
    // Neither form is energy-conserving (the corrected force is not the gradient of the
    // density it constrains). The local L_i pumps energy into a low-viscosity flow: the
    // hydrostatic stiffness behind it turns the particle-to-particle spread of L into work
    // (docs/SPH.md: resting_tank.json at water viscosity). gradientSmoothing (default)
    // replaces L_i by the average of L over i and its neighbours, weighted by their fade w
    // (w = 0 everywhere around: L_i kept); that spread gone, the tank's energy decays as
    // uncorrected, at the price of the first moment's exactness (slope +0.6..+1.2 % where
    // local L_i gives +0.3..+0.5 %).
    void correctGradients(ForceContext& ctx) {
        const ParticleView P = ctx.particles;
        const BoundaryParticles& B = ctx.container.boundary();
        const std::size_t n = P.count;
        L_.resize(6 * n);
        fade_.resize(n);
        if (bgu_.size() < bg_.size()) bgu_.resize(bg_.size());
        ctx.jobs.parallelFor("sph.dfsph.correction", n, 512, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const Vec3f xi = P.position[i];
                const auto list = ctx.neighbours.of(i);
                const float* gx = gx_.data() + off_[i];
                const float* gy = gy_.data() + off_[i];
                const float* gz = gz_.data() + off_[i];
                double M[6] = {};  // xx xy xz yy yz zz
                auto add = [&](Vec3f w, Vec3f d, float V) {
                    M[0] -= V * w.x * d.x; M[1] -= V * w.x * d.y; M[2] -= V * w.x * d.z;
                    M[3] -= V * w.y * d.y; M[4] -= V * w.y * d.z; M[5] -= V * w.z * d.z;
                };
                for (std::size_t t = 0; t < list.size(); ++t) {
                    const std::uint32_t j = list[t];
                    add({gx[t], gy[t], gz[t]}, xi - P.position[j], mass_[P.phase[j]] / P.density[j]);
                }
                const auto blist = ctx.boundaryNeighbours.of(i);
                const Vec3f* bg = bg_.data() + boff_[i];
                for (std::size_t t = 0; t < blist.size(); ++t)
                    add(bg[t], xi - B.position[blist[t]], B.volume[blist[t]]);
                float* L = L_.data() + 6 * i;
                const double dev = std::max({std::abs(M[0] - 1), std::abs(M[3] - 1), std::abs(M[5] - 1),
                                             std::abs(M[1]), std::abs(M[2]), std::abs(M[4])});
                const double w = std::clamp((0.3 - dev) / 0.2, 0.0, 1.0);
                fade_[i] = float(w);
                const double I[6] = {1, 0, 0, 1, 0, 1};
                double inv[6] = {1, 0, 0, 1, 0, 1};
                if (w > 0) {
                    // Entries within 0.3 of I: M is diagonally dominant, so invertible.
                    Eigen::Matrix3d Mm;
                    Mm << M[0], M[1], M[2], M[1], M[3], M[4], M[2], M[4], M[5];
                    const Eigen::Matrix3d Mi = Mm.inverse();
                    const double sym[6] = {Mi(0, 0), Mi(0, 1), Mi(0, 2), Mi(1, 1), Mi(1, 2), Mi(2, 2)};
                    std::copy(sym, sym + 6, inv);
                }
                for (int k = 0; k < 6; ++k) L[k] = float(I[k] + w * (inv[k] - I[k]));
            }
        });
        if (config_.gradientSmoothing) {
            Ls_.resize(6 * n);
            ctx.jobs.parallelFor("sph.dfsph.correction.smooth", n, 512, [&](IndexRange r, unsigned) {
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    double acc[6], sum = fade_[i];
                    for (int k = 0; k < 6; ++k) acc[k] = double(fade_[i]) * L_[6 * i + k];
                    for (const std::uint32_t j : ctx.neighbours.of(i)) {
                        sum += fade_[j];
                        for (int k = 0; k < 6; ++k) acc[k] += double(fade_[j]) * L_[6 * j + k];
                    }
                    for (int k = 0; k < 6; ++k) Ls_[6 * i + k] = sum > 0 ? float(acc[k] / sum) : L_[6 * i + k];
                }
            });
            L_.swap(Ls_);
        }
        auto apply = [](const float* L, Vec3f v) {
            return Vec3f{L[0] * v.x + L[1] * v.y + L[2] * v.z, L[1] * v.x + L[3] * v.y + L[4] * v.z,
                         L[2] * v.x + L[4] * v.y + L[5] * v.z};
        };
        const float mirror = mirror_;
        ctx.jobs.parallelFor("sph.dfsph.correction.pairs", n, 512, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const float* Li = L_.data() + 6 * i;
                const float rho0i = rho0_[P.phase[i]];
                const auto list = ctx.neighbours.of(i);
                float* gx = gx_.data() + off_[i];
                float* gy = gy_.data() + off_[i];
                float* gz = gz_.data() + off_[i];
                Vec3f G{}, Gb{};
                float Sum = 0;
                for (std::size_t t = 0; t < list.size(); ++t) {
                    const std::uint32_t j = list[t];
                    const Vec3f w{gx[t], gy[t], gz[t]};
                    const Vec3f a = (apply(Li, w) + apply(L_.data() + 6 * j, w)) * 0.5f;
                    gx[t] = a.x; gy[t] = a.y; gz[t] = a.z;
                    const float mj = mass_[P.phase[j]];
                    G += a * mj;
                    Sum += mj * dot(a, a);
                }
                const auto blist = ctx.boundaryNeighbours.of(i);
                Vec3f* bg = bg_.data() + boff_[i];
                Vec3f* bgu = bgu_.data() + boff_[i];
                for (std::size_t t = 0; t < blist.size(); ++t) {
                    bgu[t] = bg[t];
                    bg[t] = apply(Li, bg[t]);
                    Gb += bg[t] * (rho0i * B.volume[blist[t]]);
                }
                invD_[i] = inverseDiagonal(G, Gb, Sum, mass_[P.phase[i]], mirror);
            }
        });
    }

    void loadPhases(const ForceContext& ctx) {
        for (std::size_t p = 0; p < kPhaseCount; ++p) {
            mass_[p] = ctx.phases.phase[p].particleMass;
            rho0_[p] = ctx.phases.phase[p].restDensity;
        }
    }

    // Compact per-pair layout (the lists' entries without their stride's padding):
    // particle i's pairs at [off_[i], off_[i] + count), boundary pairs likewise.
    void layoutPairs(const ForceContext& ctx) {
        const std::size_t n = ctx.particles.count;
        off_.resize(n + 1);
        boff_.resize(n + 1);
        std::size_t a = 0, b = 0;
        for (std::size_t i = 0; i < n; ++i) {
            off_[i] = a;
            boff_[i] = b;
            a += ctx.neighbours.counts[i];
            b += ctx.boundaryNeighbours.counts[i];
        }
        off_[n] = a;
        boff_[n] = b;
        // (+4: the 4-wide loads of a list's last, partial group stay inside; the extra
        // entries are finite, and masked off.)
        if (gx_.size() < a + 4) {
            gx_.resize(a + a / 8 + 4);
            gy_.resize(a + a / 8 + 4);
            gz_.resize(a + a / 8 + 4);
        }
        if (idx_.size() < a) idx_.resize(a + a / 8);
        if (bg_.size() < b) bg_.resize(b + b / 8);
    }

    // f(std::true_type) when every particle has one phase (per-pair masses are then
    // that phase's), else f(std::false_type).
    template <class F>
    auto withMass(F&& f) const -> decltype(f(std::true_type{})) {
        if (uniform_) return f(std::true_type{});
        return f(std::false_type{});
    }

    // Fluid pairs in groups of 4 (list entries t..t+3 in lanes 0..3), each lane summed in
    // list order and the lanes added as (l0 + l1) + (l2 + l3): deterministic, the same on
    // any thread count. A last partial group repeats its last index in the unused lanes,
    // whose terms are masked to +0 (adding +0 leaves every partial sum as it was).
    template <bool kUniform>
#if defined(__GNUC__)
    [[gnu::always_inline]]
#endif
    float densityRate(const ForceContext& ctx, std::size_t i) const {
        const ParticleView& P = ctx.particles;
        const BoundaryParticles& B = ctx.container.boundary();
        const Vec3f vi = P.velocity[i];
        const float mOnly = mass_[only_];
        const float* __restrict gx = gx_.data() + off_[i];
        const float* __restrict gy = gy_.data() + off_[i];
        const float* __restrict gz = gz_.data() + off_[i];
        const std::span<const std::uint32_t> list = pairsOf(i);
        float rate;
#if MN_SPH_SSE2
        {
            const __m128 vix = _mm_set1_ps(vi.x), viy = _mm_set1_ps(vi.y), viz = _mm_set1_ps(vi.z);
            __m128 acc = _mm_setzero_ps();
            auto group = [&](std::size_t t, const std::uint32_t* j, __m128 keep) {
                __m128 X, Y, Z;
                gather3(P.velocity, j, X, Y, Z);
                const __m128 dx = _mm_sub_ps(vix, X), dy = _mm_sub_ps(viy, Y), dz = _mm_sub_ps(viz, Z);
                // m_j dot(v_i - v_j, grad W_ij), dot as (x x + y y) + z z.
                const __m128 d = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, _mm_loadu_ps(gx + t)), _mm_mul_ps(dy, _mm_loadu_ps(gy + t))),
                                            _mm_mul_ps(dz, _mm_loadu_ps(gz + t)));
                __m128 mj;
                if constexpr (kUniform) mj = _mm_set1_ps(mOnly);
                else mj = _mm_setr_ps(mass_[P.phase[j[0]]], mass_[P.phase[j[1]]], mass_[P.phase[j[2]]], mass_[P.phase[j[3]]]);
                acc = _mm_add_ps(acc, _mm_and_ps(_mm_mul_ps(mj, d), keep));
            };
            forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                group(t, j, laneMask(lanes));
            });
            rate = sumLanes(acc);
        }
#else
        {
            float acc[4] = {};
            for (std::size_t t = 0; t < list.size(); ++t) {
                const std::uint32_t j = list[t];
                const float mj = kUniform ? mOnly : mass_[P.phase[j]];
                acc[t & 3] += mj * dot(vi - P.velocity[j], Vec3f{gx[t], gy[t], gz[t]});
            }
            rate = (acc[0] + acc[1]) + (acc[2] + acc[3]);
        }
#endif
        const float rho0i = rho0_[P.phase[i]];
        const auto blist = ctx.boundaryNeighbours.of(i);
        const Vec3f* __restrict bg = bg_.data() + boff_[i];
        for (std::size_t t = 0; t < blist.size(); ++t) {
            const std::uint32_t b = blist[t];
            rate += rho0i * B.volume[b] * dot(vi - B.velocity[b], bg[t]);
        }
        return rate;
    }

    // v_i -= dt (sum_j m_j (s_i + s_j) grad W_ij + sum_b psi_b s_i grad W_ib) for stiffness s
    // (fluid pairs in lanes as in densityRate); with wall stiffness sB (null: walls off)
    // the wall term is sum_b psi_b (s_i + sB_b) grad W_ib. With `accumulate`, also
    // kappa_i += s_i (kappa is not read here).
    void velocityChange(ForceContext& ctx, const float* s, const float* sB, float dt, float* accumulate) {
        if (config_.gradientCorrection) velocityChange<true>(ctx, s, sB, dt, accumulate);
        else velocityChange<false>(ctx, s, sB, dt, accumulate);
    }
    // kCorrect: the wall's sB term reads the uncorrected grad W_ib (bgu_); see correctGradients.
    template <bool kCorrect>
    void velocityChange(ForceContext& ctx, const float* s, const float* sB, float dt, float* accumulate) {
        const ParticleView P = ctx.particles;
        const BoundaryParticles& B = ctx.container.boundary();
        withMass([&](auto uniformTag) {
            constexpr bool kUniform = decltype(uniformTag)::value;
            ctx.jobs.parallelFor("sph.dfsph.velocity", P.count, 512, [&](IndexRange r, unsigned) {
                const float mOnly = mass_[only_];
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const float si = s[i];
                    const float* __restrict gx = gx_.data() + off_[i];
                    const float* __restrict gy = gy_.data() + off_[i];
                    const float* __restrict gz = gz_.data() + off_[i];
                    const std::span<const std::uint32_t> list = pairsOf(i);
                    Vec3f a;
                    // Pairs with s_i + s_j = 0 add exact zeros, so no test.
#if MN_SPH_SSE2
                    {
                        const __m128 si4 = _mm_set1_ps(si);
                        __m128 ax = _mm_setzero_ps(), ay = _mm_setzero_ps(), az = _mm_setzero_ps();
                        auto group = [&](std::size_t t, const std::uint32_t* j, __m128 keep) {
                            __m128 mj;
                            if constexpr (kUniform) mj = _mm_set1_ps(mOnly);
                            else mj = _mm_setr_ps(mass_[P.phase[j[0]]], mass_[P.phase[j[1]]], mass_[P.phase[j[2]]],
                                                  mass_[P.phase[j[3]]]);
                            const __m128 sj = _mm_setr_ps(s[j[0]], s[j[1]], s[j[2]], s[j[3]]);
                            const __m128 c = _mm_and_ps(_mm_mul_ps(mj, _mm_add_ps(si4, sj)), keep);
                            ax = _mm_add_ps(ax, _mm_mul_ps(_mm_loadu_ps(gx + t), c));
                            ay = _mm_add_ps(ay, _mm_mul_ps(_mm_loadu_ps(gy + t), c));
                            az = _mm_add_ps(az, _mm_mul_ps(_mm_loadu_ps(gz + t), c));
                        };
                        forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                            group(t, j, laneMask(lanes));
                        });
                        a = {sumLanes(ax), sumLanes(ay), sumLanes(az)};
                    }
#else
                    {
                        Vec3f acc[4] = {};
                        for (std::size_t t = 0; t < list.size(); ++t) {
                            const std::uint32_t j = list[t];
                            const float c = (kUniform ? mOnly : mass_[P.phase[j]]) * (si + s[j]);
                            acc[t & 3] += Vec3f{gx[t], gy[t], gz[t]} * c;
                        }
                        a = (acc[0] + acc[1]) + (acc[2] + acc[3]);
                    }
#endif
                    const auto blist = ctx.boundaryNeighbours.of(i);
                    const Vec3f* __restrict bg = bg_.data() + boff_[i];
                    if (sB) {
                        const float rho0i = rho0_[P.phase[i]], sim = si * mirror_;
                        if constexpr (kCorrect) {
                            const Vec3f* __restrict bgu = bgu_.data() + boff_[i];
                            for (std::size_t t = 0; t < blist.size(); ++t) {
                                const float psi = rho0i * B.volume[blist[t]];
                                a += bg[t] * (psi * sim) + bgu[t] * (psi * sB[blist[t]]);
                            }
                        } else {
                            for (std::size_t t = 0; t < blist.size(); ++t) {
                                const std::uint32_t b = blist[t];
                                a += bg[t] * (rho0i * B.volume[b] * (sim + sB[b]));
                            }
                        }
                    } else if (si != 0) {
                        const float psiS = rho0_[P.phase[i]] * si * mirror_;
                        for (std::size_t t = 0; t < blist.size(); ++t) a += bg[t] * (psiS * B.volume[blist[t]]);
                    }
                    P.velocity[i] -= a * dt;
                    if (accumulate) accumulate[i] += si;
                }
            });
            return 0;
        });
    }
    // `density`: the constant-density solve (kappa, walls' kappa_b), else the divergence
    // solve (kappaV, walls' kappaV_b).
    void applyCorrection(ForceContext& ctx, float* kappa, bool density, float dt) {
        velocityChange(ctx, kappa, config_.wallPressure ? walls_.stiffness(density) : nullptr, dt, nullptr);
    }
    void applyIncrement(ForceContext& ctx, float* kappa, bool density, float dt) {
        velocityChange(ctx, inc_.data(), config_.wallPressure ? walls_.inc() : nullptr, dt, kappa);
        if (config_.wallPressure) walls_.accumulate(density);
    }

    // Warm start of the constant-density solve: kappa_i *= scale where rho_i + dt Drho_i/Dt
    // > rho0 (predicted to compress), else 0.
    void warmFilter(ForceContext& ctx, float* kappa, float scale) {
        const ParticleView P = ctx.particles;
        const float dt = ctx.dt;
        withMass([&](auto uniformTag) {
            ctx.jobs.parallelFor("sph.dfsph.warm", P.count, 512, [&](IndexRange r, unsigned) {
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const bool compress =
                        P.density[i] + dt * densityRate<decltype(uniformTag)::value>(ctx, i) > rho0_[P.phase[i]];
                    kappa[i] = compress ? kappa[i] * scale : 0.0f;
                }
            });
            return 0;
        });
    }

    SolverConfig config_;
    WallConstraints walls_;
    float mass_[kPhaseCount]{}, rho0_[kPhaseCount]{};
    bool uniform_ = false;
    std::uint8_t only_ = kLiquid;
    std::vector<float> invD_, inc_;
    std::vector<std::uint8_t> full_;
    std::vector<ErrSum> partials_;
    // grad W_ij of this step's pairs (x, y, z apart) and grad W_ib of its boundary pairs,
    // set in prepare(): positions only move in integration, so every pass reuses them.
    std::vector<std::size_t> off_, boff_;
    std::vector<float> gx_, gy_, gz_;
    // The fluid lists' indices at the same places (idx_[off_[i] + t] = list entry t of i):
    // the iterations read them as one dense stream, without the lists' stride padding.
    std::vector<std::uint32_t> idx_;
    std::span<const std::uint32_t> pairsOf(std::size_t i) const {
        return {idx_.data() + off_[i], off_[i + 1] - off_[i]};
    }
    // Gradient correction only: L_i (6 floats, symmetric; Ls_ the smoothing's scratch), its
    // fade w_i, and the uncorrected grad W_ib
    // (gx_.. then hold (L_i + L_j) grad W_ij / 2, bg_ L_i grad W_ib).
    std::vector<float> L_, Ls_, fade_;
    std::vector<Vec3f> bgu_;
    std::vector<Vec3f> bg_;
    // Boundary pressure term kappa_i psi_b grad W (no mirrored kappa_b; 2 was tried:
    // less wall penetration but 33 % too high hydrostatic pressure and more noise).
    float mirror_ = 1.0f;
    float* kappa_ = nullptr;
    float* kappaV_ = nullptr;
};

}  // namespace

std::unique_ptr<PressureSolver> makeDfsph(const SolverConfig& c) { return std::make_unique<Dfsph>(c); }

}  // namespace mn::sph
