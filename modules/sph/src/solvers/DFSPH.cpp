// Divergence-free SPH (Bender & Koschier 2015, "Divergence-free smoothed particle
// hydrodynamics"; 2017 TVCG version) in number-density form, so that phases of any mass
// ratio share one projection (Solenthaler & Pajarola 2008, "Density contrast SPH
// interfaces"; Ott & Schnetter 2003).
//
// Constraint of particle i: its number density delta_i = sum_j W_ij (self included)
//   + sum_b phi_b W_ib (walls, phi_b = V_b / V0) stays at the rest value delta0 = 1 / V0,
// the same for every phase (all phases share the lattice spacing), so that neither
// phase's density reads the other's mass (rho_i = m_i delta_i).
// Multiplier lambda_i = p_i / delta_i^2 [Pa m^6]; velocity change (S&P 2008 eq. 6 form,
// the transpose J^T of the constraint gradient):
//   dv_i = -dt / M_i [ sum_j (lambda_i + lambda_j) grad W_ij + sum_b (phi_b lambda_i + lambda_b) grad W_ib ]
// with M_i the phase's inertia (PhaseParams::inertia, the particle mass unless set: air
// carries the added mass of the liquid it displaces, docs/TWOPHASE.md) and lambda_b the
// wall samples' multipliers (solvers/WallConstraints.h; 0 with solver.wallPressure off).
// Rate: D delta_i / Dt = sum_j (v_i - v_j) . grad W_ij + sum_b phi_b (v_i - v_b) . grad W_ib.
// A change of multipliers dlambda changes the predicted constraints by -dt^2 J M^-1 J^T
// dlambda, symmetric whatever the masses; its diagonal
//   D_i = |G_i|^2 / M_i + sum_j |grad W_ij|^2 / M_j,  G_i = sum_j grad W_ij + sum_b phi_b grad W_ib
// is the Jacobi step (2015 eq. 8 in this form). For one phase it is the mass-weighted
// DFSPH of the 2015 paper exactly (lambda = m^2 kappa), rounded differently.
//   Constant-density solve (2015 alg. 3): until the average of max(delta*_i / delta0 - 1, 0),
//     delta* = delta + dt D delta/Dt, is below `tolerance`.
//   Divergence solve (2015 alg. 2): until the average max(D delta/Dt, 0) / delta0 is below
//     `divergenceTolerance` [1/s]; particles with less than half a full neighbourhood are
//     left out (free surface).
// Both also stop only when no particle's error is above maxErrorFactor times the tolerance
// or, where the particle moves fast, maxErrorRelative of its own rate scale |v_i| / h
// (density solve: |v_i| dt / h): a local collapse left by an average-only criterion kicks
// the particles apart in the next step (the noise of water at rest), and a splash is not
// held to the accuracy of still water.
// Both warm-start from the previous step's multipliers (columns sph.kappa, sph.kappaV).
// Walls (solver.wallPressure, default): the boundary particles near the fluid are
// constraints of their own (Band et al. 2018); off, lambda_b = 0 (Akinci's pressure mirrored
// once). The pressure column is p_i = (lambda_i + lambdaV_i) delta_i^2.
// Speed: the factor pass keeps grad W of every pair (positions move only in integration),
// and the passes read them 4 pairs at a time (PairLanes.h: the same lane order and bits on
// every SIMD target). Highway compiles the solver once per target and makeDfsph makes the
// best one this CPU runs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/LU>

#include "minnaert/sph/PressureSolver.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "solvers/DFSPH.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "PairLanes.h"
#include "solvers/WallConstraints.h"

HWY_BEFORE_NAMESPACE();
namespace mn::sph {
namespace HWY_NAMESPACE {
namespace {

struct Sums {
    double a = 0, b = 0, err = 0;  // two inner products and the error sum
    Sums operator+(const Sums& o) const { return {a + o.a, b + o.b, err + o.err}; }
};

class Dfsph final : public PressureSolver {
public:
    explicit Dfsph(const SolverConfig& c) : config_(c) {}
    const char* name() const override { return "dfsph"; }

    void prepare(ForceContext& ctx) override {
        ratesValid_ = false;
        const ParticleView P = ctx.particles;
        const std::size_t n = P.count;
        loadPhases(ctx);
        uniform_ = singlePhase(P, &only_);
        invD_.resize(n);
        full_.resize(n);
        delta_.resize(n);
        wallGrad_.resize(n);
        wallRate_.resize(n);
        kappa_ = ctx.table.column<float>("sph.kappa").data();
        kappaV_ = ctx.table.column<float>("sph.kappaV").data();
        layoutPairs(ctx);
        const BoundaryParticles& B = ctx.container.boundary();
        const float h = ctx.kernels.supportRadius, s = ctx.spacing;
        const float expected = 4.0f / 3.0f * std::numbers::pi_v<float> * std::pow(h / s, 3.0f);
        const std::uint32_t minNeighbours = std::uint32_t(0.5f * expected);
        ctx.kernels.dispatch([&](const auto& K) {
            ctx.jobs.parallelFor("sph.dfsph.factor", n, 512, [&](IndexRange r, unsigned) {
                const float invOnly = invMass_[only_];
                PairScratch S(ctx.neighbours.stride);
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f xi = P.position[i];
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
                    float Sum = 0;  // sum_j |grad W_ij|^2 / M_j
                    {
                        const D4 d;
                        const V4 xx = hn::Set(d, xi.x), xy = hn::Set(d, xi.y), xz = hn::Set(d, xi.z);
                        V4 Gx = hn::Zero(d), Gy = hn::Zero(d), Gz = hn::Zero(d), S4 = hn::Zero(d);
                        // Lanes past the list's end (the last group) read the scratch's spare
                        // (finite) entries, are masked off and not stored.
                        auto group = [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                            V4 X, Y, Z;
                            gather3(P.position, j, X, Y, Z);
                            const V4 g = hn::LoadU(d, S.a + t);
                            const V4 wx = hn::Mul(hn::Sub(xx, X), g);
                            const V4 wy = hn::Mul(hn::Sub(xy, Y), g);
                            const V4 wz = hn::Mul(hn::Sub(xz, Z), g);
                            if (lanes == 4) {
                                hn::StoreU(wx, d, gx + t);
                                hn::StoreU(wy, d, gy + t);
                                hn::StoreU(wz, d, gz + t);
                            } else {
                                alignas(16) float e[12];
                                hn::Store(wx, d, e);
                                hn::Store(wy, d, e + 4);
                                hn::Store(wz, d, e + 8);
                                for (std::size_t l = 0; l < lanes; ++l) {
                                    gx[t + l] = e[l];
                                    gy[t + l] = e[4 + l];
                                    gz[t + l] = e[8 + l];
                                }
                            }
                            const V4 im = uniform_ ? hn::Set(d, invOnly)
                                                   : set4(invMass_[P.phase[j[0]]], invMass_[P.phase[j[1]]],
                                                          invMass_[P.phase[j[2]]], invMass_[P.phase[j[3]]]);
                            Gx = hn::Add(Gx, keepLanes(wx, lanes));
                            Gy = hn::Add(Gy, keepLanes(wy, lanes));
                            Gz = hn::Add(Gz, keepLanes(wz, lanes));
                            const V4 w2 = hn::Add(hn::Add(hn::Mul(wx, wx), hn::Mul(wy, wy)), hn::Mul(wz, wz));
                            S4 = hn::Add(S4, keepLanes(hn::Mul(im, w2), lanes));
                        };
                        forEachGroup(list, group);
                        G = {sumLanes(Gx), sumLanes(Gy), sumLanes(Gz)};
                        Sum = sumLanes(S4);
                    }
                    const auto blist = ctx.boundaryNeighbours.of(i);
                    Vec3f* __restrict bg = bg_.data() + boff_[i];
                    float wallRate = 0;
                    for (std::size_t t = 0; t < blist.size(); ++t) {
                        const std::uint32_t b = blist[t];
                        const Vec3f d = xi - B.position[b];
                        bg[t] = K.gradW(d, length(d));
                        const float phi = B.volume[b] * restNumber_;
                        Gb += bg[t] * phi;
                        wallRate += phi * dot(B.velocity[b], bg[t]);
                    }
                    wallGrad_[i] = Gb;
                    wallRate_[i] = wallRate;
                    invD_[i] = inverseDiagonal(G + Gb, Sum, invMass_[P.phase[i]]);
                    full_[i] = m + blist.size() >= minNeighbours;
                    delta_[i] = P.density[i] / mass_[P.phase[i]];
                }
            });
            return 0;
        });
        if (config_.gradientCorrection) correctGradients(ctx);
        else if (bgu_.size() < bg_.size()) bgu_.resize(bg_.size());
        if (config_.wallPressure) walls_.prepare(ctx, invMass_, restNumber_, minNeighbours);
    }

    std::span<const float> boundaryPressure() const override { return walls_.pressure(); }

    void divergenceSolve(ForceContext& ctx) override {
        stats_.divergenceIterations = 0;
        stats_.divergenceError = 0;
        if (!config_.divergenceSolve) return;
        float err = 0;
        stats_.divergenceIterations = solve(ctx, false, &err);
        stats_.divergenceError = err;
    }

    void pressureSolve(ForceContext& ctx) override {
        const ParticleView P = ctx.particles;
        float err = 0;
        stats_.iterations = solve(ctx, true, &err);
        stats_.densityError = err;
        ctx.jobs.parallelFor("sph.dfsph.pressure", P.count, 4096, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i)
                P.pressure[i] = (kappa_[i] + kappaV_[i]) * delta_[i] * delta_[i];
        });
        if (config_.wallPressure) walls_.updatePressure(ctx);
    }

private:
    static float inverseDiagonal(Vec3f G, float Sum, float invMi) {
        const float D = invMi * dot(G, G) + Sum;
        return D > 1e-30f ? 1.0f / D : 0.0f;
    }
    // One projection (density: the constant-density solve, else the divergence solve) by
    // relaxed projected Jacobi (Bender & Koschier 2015, alg. 2 and 3; IISPH's omega);
    // returns the updates made and the final average error in *errOut.
    // Each update: the rate pass (J, every row's predicted excess r_i), the increment
    //   dlambda_i = max(omega r_i / (dt^2 D_i), -lambda_i)   (projected: lambda >= 0),
    // and the velocity pass (v -= dt M^-1 J^T dlambda). It stops when the average excess is
    // within the tolerance and no particle's is above its bound (file header), after at
    // least minIterations updates;
    // when the error is within the tolerance before the last of them, that update is
    // applied without a rate pass after it (no check could stop earlier).
    int solve(ForceContext& ctx, bool density, float* errOut) {
        const ParticleView P = ctx.particles;
        const std::size_t n = P.count;
        const float dt = ctx.dt, invDt2 = 1.0f / (dt * dt);
        const bool walls = config_.wallPressure;
        float* lam = density ? kappa_ : kappaV_;
        float* lamB = walls ? walls_.multipliers(density).data() : nullptr;
        const std::span<const std::uint32_t> activeWalls = walls ? walls_.active() : std::span<const std::uint32_t>{};
        const std::size_t rows = n + activeWalls.size();  // fluid rows, then the active wall samples
        const float tolerance = density ? config_.tolerance : config_.divergenceTolerance;
        const float maxError = tolerance * config_.maxErrorFactor;
        // A particle's own rate scale |v_i| / h (density solve: |v_i| dt / h as a fraction).
        const float h = ctx.kernels.supportRadius;
        const float relScale = config_.maxErrorRelative * (density ? dt / h : 1.0f / h);
        const int minIt = density ? config_.minIterations : 1;
        const float omega = config_.relaxation;
        // Error of row i from its excess r: density max(r, 0) / delta0, divergence
        // max(r, 0) / (dt delta0) [1/s]; averaged over the fluid particles.
        const float errScale = density ? 1.0f / restNumber_ : 1.0f / (dt * restNumber_);
        const double errNorm = n ? 1.0 / double(n) : 0.0;
        inc_.resize(n);
        if (walls) incB_.assign(walls_.size(), 0.0f);
        // Chebyshev semi-iteration on top of the relaxed Jacobi step (Wang 2015, "A
        // Chebyshev semi-iterative approach for accelerating projective and position-based
        // dynamics", eq. 12): update k applies w_k inc + (w_k - 1) prev, with w_1 = 1,
        // w_2 = 2 / (2 - rho^2), w_k+1 = 4 / (4 - rho^2 w_k); still projected (lambda >= 0).
        // Liquid and wall rows only: extrapolated, the air rows (their inertia half a liquid
        // particle's) let a resolved bubble lose a quarter of its air in the first 0.3 s.
        const float rho2 = config_.chebyshevRho * config_.chebyshevRho;
        const bool chebyshev = rho2 > 0.0f;
        if (chebyshev) {
            prev_.assign(n, 0.0f);
            if (walls) prevB_.assign(walls_.size(), 0.0f);
        }
        float w = 1.0f;
        // The divergence solve ends on a rate pass over the velocities it leaves; the
        // constant-density solve, with nothing in between (no warm start), starts with the
        // same rates: it reads them back instead of a pass over the pairs.
        const bool keep = !density;
        if (keep) {
            rate_.resize(rows);
            ratesValid_ = false;
        }
        bool reuse = density && ratesValid_ && rate_.size() == rows;
        ratesValid_ = false;

        // Warm start: the last step's multipliers. The constant-density solve keeps
        // warmStartScale of them, and only where the particle is predicted to compress (as
        // SPlisHSPlasH's DFSPH does: a full warm start kept the pressure of expanded
        // particles and a resting tank never calmed); the divergence solve keeps them all.
        if (!config_.warmStart || (density && config_.warmStartScale == 0.0f)) {
            std::fill(lam, lam + n, 0.0f);
            for (const std::uint32_t b : activeWalls) lamB[b] = 0;
        } else {
            if (density) {
                const float scale = config_.warmStartScale;
                ctx.jobs.parallelFor("sph.dfsph.warm", rows, 512, [&](IndexRange r, unsigned) {
                    for (std::size_t k = r.begin; k < r.end; ++k) {
                        if (k < n) {
                            const bool compress = delta_[k] + dt * fluidRate(ctx, k, P.velocity, true) > restNumber_;
                            lam[k] = compress ? lam[k] * scale : 0.0f;
                        } else {
                            const std::size_t a = k - n;
                            const std::uint32_t b = activeWalls[a];
                            const bool compress = walls_.number(b) + dt * walls_.rate(ctx, a, P.velocity, true) > restNumber_;
                            lamB[b] = compress ? lamB[b] * scale : 0.0f;
                        }
                    }
                });
            }
            transpose(ctx, lam, lamB, P.velocity, -dt, nullptr);
            reuse = false;
        }

        // Each update: one pass for every row's rate, increment and error, one for the
        // velocity change (which also adds the increments to the multipliers).
        int it = 0;
        float err = 0;
        for (;;) {
            if (chebyshev) w = it == 0 ? 1.0f : it == 1 ? 2.0f / (2.0f - rho2) : 4.0f / (4.0f - rho2 * w);
            const Sums e = parallelReduce(
                ctx.jobs, "sph.dfsph.rate", rows, 512, Sums{}, partials_,
                [&](IndexRange r) {
                    Sums l;
                    for (std::size_t k = r.begin; k < r.end; ++k) {
                        float res, inc;
                        if (k < n) {
                            const float rate = reuse ? rate_[k] : fluidRate(ctx, k, P.velocity, true);
                            if (keep) rate_[k] = rate;
                            if (density) {
                                res = delta_[k] + dt * rate - restNumber_;
                                inc = omega * res * invD_[k] * invDt2;
                            } else {
                                res = full_[k] ? dt * rate : 0.0f;
                                inc = full_[k] ? omega * res * invD_[k] * invDt2 : -lam[k];
                            }
                            if (chebyshev && P.phase[k] == kLiquid) {
                                inc = w * inc + (w - 1.0f) * prev_[k];
                                inc_[k] = prev_[k] = std::max(inc, -lam[k]);
                            } else {
                                inc_[k] = std::max(inc, -lam[k]);
                            }
                            const float ei = std::max(res, 0.0f) * errScale;
                            l.err += double(ei);
                            // Per-particle bound: maxErrorFactor times the tolerance, or a share of
                            // the particle's own rate scale |v| / h where it moves fast.
                            const float allowed = std::max(maxError, relScale * length(P.velocity[k]));
                            l.a = std::max(l.a, double(ei / allowed));
                        } else {
                            const std::size_t a = k - n;
                            const std::uint32_t b = activeWalls[a];
                            const float rate = reuse ? rate_[k] : walls_.rate(ctx, a, P.velocity, true);
                            if (keep) rate_[k] = rate;
                            if (density) inc = omega * (walls_.number(b) + dt * rate - restNumber_) * walls_.inverseDiagonal(b) * invDt2;
                            else inc = walls_.full(b) ? omega * dt * rate * walls_.inverseDiagonal(b) * invDt2 : -lamB[b];
                            if (chebyshev) {
                                inc = w * inc + (w - 1.0f) * prevB_[b];
                                incB_[b] = prevB_[b] = std::max(inc, -lamB[b]);
                            } else {
                                incB_[b] = std::max(inc, -lamB[b]);
                            }
                        }
                    }
                    return l;
                },
                [](Sums a, const Sums& b) { return Sums{std::max(a.a, b.a), 0, a.err + b.err}; });
            err = float(e.err * errNorm);
            const bool within = err <= tolerance && float(e.a) <= 1.0f;
            reuse = false;
            if ((within && it >= minIt) || it >= config_.maxIterations) {
                ratesValid_ = keep;  // the velocities this pass read are the ones left
                break;
            }
            transpose(ctx, inc_.data(), walls ? incB_.data() : nullptr, P.velocity, -dt, lam);
            for (const std::uint32_t b : activeWalls) lamB[b] += incB_[b];
            ++it;
            if (within && it >= minIt) break;
        }
        *errOut = err;
        return it;
    }

    // out_i = M_i^-1 [sum_j (s_i + s_j) grad W_ij + sum_b (phi_b s_i + sB_b) grad W_ib], or,
    // with scale != 0, out_i += scale * (that) (the velocity change of multipliers s).
    // sB null: no wall multipliers. With `accumulate`, also accumulate[i] += s_i.
    void transpose(ForceContext& ctx, const float* s, const float* sB, Vec3f* out, float scale, float* accumulate) {
        const ParticleView P = ctx.particles;
        withUniform([&](auto uniformTag) {
            constexpr bool kUniform = decltype(uniformTag)::value;
            ctx.jobs.parallelFor("sph.dfsph.velocity", P.count, 512, [&](IndexRange r, unsigned) {
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const float si = s[i];
                    const float* __restrict gx = gx_.data() + off_[i];
                    const float* __restrict gy = gy_.data() + off_[i];
                    const float* __restrict gz = gz_.data() + off_[i];
                    const std::span<const std::uint32_t> list = pairsOf(i);
                    Vec3f a;
                    // Pairs with s_i + s_j = 0 add exact zeros, so no test.
                    {
                        const D4 d;
                        const V4 si4 = hn::Set(d, si);
                        V4 ax = hn::Zero(d), ay = hn::Zero(d), az = hn::Zero(d);
                        forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                            const V4 sj = set4(s[j[0]], s[j[1]], s[j[2]], s[j[3]]);
                            const V4 c = keepLanes(hn::Add(si4, sj), lanes);
                            ax = hn::Add(ax, hn::Mul(hn::LoadU(d, gx + t), c));
                            ay = hn::Add(ay, hn::Mul(hn::LoadU(d, gy + t), c));
                            az = hn::Add(az, hn::Mul(hn::LoadU(d, gz + t), c));
                        });
                        a = {sumLanes(ax), sumLanes(ay), sumLanes(az)};
                    }
                    // The fluid's own wall term sum_b phi_b s_i grad W_ib = s_i G_wall,i; the wall
                    // samples' multipliers pair by pair (uncorrected gradients, see correctGradients).
                    a += wallGrad_[i] * si;
                    if (sB) {
                        const auto blist = ctx.boundaryNeighbours.of(i);
                        const Vec3f* __restrict bw = (config_.gradientCorrection ? bgu_ : bg_).data() + boff_[i];
                        for (std::size_t t = 0; t < blist.size(); ++t) a += bw[t] * sB[blist[t]];
                    }
                    const float im = kUniform ? invMass_[only_] : invMass_[P.phase[i]];
                    if (scale != 0.0f) out[i] += a * (im * scale);
                    else out[i] = a * im;
                    if (accumulate) accumulate[i] += si;
                }
            });
            return 0;
        });
    }

    // Rate of fluid row i for velocities v: sum_j (v_i - v_j) . grad W_ij +
    // sum_b phi_b (v_i - v_b) . grad W_ib, with the walls' own velocities v_b when
    // `moving`, else 0 (the response to a velocity change).
#if defined(__GNUC__)
    [[gnu::always_inline]]
#endif
    inline float fluidRate(const ForceContext& ctx, std::size_t i, const Vec3f* v, bool moving) const {
        (void)ctx;
        const Vec3f vi = v[i];
        const float* __restrict gx = gx_.data() + off_[i];
        const float* __restrict gy = gy_.data() + off_[i];
        const float* __restrict gz = gz_.data() + off_[i];
        const std::span<const std::uint32_t> list = pairsOf(i);
        float rate;
        {
            const D4 d;
            const V4 vix = hn::Set(d, vi.x), viy = hn::Set(d, vi.y), viz = hn::Set(d, vi.z);
            V4 acc = hn::Zero(d);
            forEachGroup(list, [&](std::size_t t, const std::uint32_t* j, std::size_t lanes) {
                V4 X, Y, Z;
                gather3(v, j, X, Y, Z);
                const V4 dx = hn::Sub(vix, X), dy = hn::Sub(viy, Y), dz = hn::Sub(viz, Z);
                // dot(v_i - v_j, grad W_ij) as (x x + y y) + z z.
                const V4 dd = hn::Add(hn::Add(hn::Mul(dx, hn::LoadU(d, gx + t)), hn::Mul(dy, hn::LoadU(d, gy + t))),
                                      hn::Mul(dz, hn::LoadU(d, gz + t)));
                acc = hn::Add(acc, keepLanes(dd, lanes));
            });
            rate = sumLanes(acc);
        }
        // sum_b phi_b (v_i - v_b) . grad W_ib = v_i . G_wall,i - sum_b phi_b v_b . grad W_ib.
        rate += dot(vi, wallGrad_[i]);
        if (moving) rate -= wallRate_[i];
        return rate;
    }

    // Kernel-gradient correction (solver.gradientCorrection; Bonet & Lok 1999, eq. 27):
    //   M_i = -sum_j V_j grad W_ij (x_i - x_j)^T - sum_b V_b grad W_ib (x_i - x_b)^T,
    // which is I for an exact first moment; L_i = M_i^-1 makes sum_j V_j (f_j - f_i) L_i
    // grad W_ij exact for linear f. Every fluid pair reads (L_i + L_j) grad W_ij / 2, in the
    // rates and in the velocity change, antisymmetric pair by pair (momentum conserved) with
    // the projection symmetric; the wall pairs read L_i grad W_ib where lambda_i acts and the
    // plain grad W_ib where the wall sample's lambda_b does (WallConstraints' own rows are
    // uncorrected). D_i is the same formula in the corrected gradients.
    // Where M_i is far from I (free surface, sparse neighbourhoods) L_i fades to I:
    // L = I + w (M^-1 - I), w = 1 for max |M - I| <= 0.1, 0 from 0.3 on.
    // Neither form is energy-conserving (the corrected force is not the gradient of the
    // density it constrains). The local L_i pumps energy into a low-viscosity flow (the
    // hydrostatic stiffness turns the particle-to-particle spread of L into work);
    // gradientSmoothing (default) replaces L_i by the average of L over i and its
    // neighbours, weighted by their fade w (w = 0 everywhere around: L_i kept).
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
                    add({gx[t], gy[t], gz[t]}, xi - P.position[j], 1.0f / delta_[j]);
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
        const float rn = restNumber_;
        ctx.jobs.parallelFor("sph.dfsph.correction.pairs", n, 512, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) {
                const float* Li = L_.data() + 6 * i;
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
                    G += a;
                    Sum += invMass_[P.phase[j]] * dot(a, a);
                }
                const auto blist = ctx.boundaryNeighbours.of(i);
                Vec3f* bg = bg_.data() + boff_[i];
                Vec3f* bgu = bgu_.data() + boff_[i];
                float wallRate = 0;
                for (std::size_t t = 0; t < blist.size(); ++t) {
                    bgu[t] = bg[t];
                    bg[t] = apply(Li, bg[t]);
                    const float phi = B.volume[blist[t]] * rn;
                    Gb += bg[t] * phi;
                    wallRate += phi * dot(B.velocity[blist[t]], bg[t]);
                }
                wallGrad_[i] = Gb;
                wallRate_[i] = wallRate;
                invD_[i] = inverseDiagonal(G + Gb, Sum, invMass_[P.phase[i]]);
            }
        });
    }

    void loadPhases(const ForceContext& ctx) {
        for (std::size_t p = 0; p < kPhaseCount; ++p) {
            const PhaseParams& ph = ctx.phases.phase[p];
            mass_[p] = ph.particleMass;
            const float inertia = ph.inertia > 0 ? ph.inertia : ph.particleMass;
            invMass_[p] = inertia > 0 ? 1.0f / inertia : 0.0f;
        }
        // Rest number density 1 / V0: every phase's mass is rho0 V0 (Simulation::initialize).
        restNumber_ = ctx.phases.phase[kLiquid].restDensity / mass_[kLiquid];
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

    // f(std::true_type) when every particle has one phase (the per-particle inertia is
    // then that phase's), else f(std::false_type).
    template <class F>
    auto withUniform(F&& f) const -> decltype(f(std::true_type{})) {
        if (uniform_) return f(std::true_type{});
        return f(std::false_type{});
    }

    SolverConfig config_;
    WallConstraints walls_;
    float mass_[kPhaseCount]{}, invMass_[kPhaseCount]{};
    float restNumber_ = 0;  // delta0 = 1 / V0 [1/m^3]
    bool uniform_ = false;
    std::uint8_t only_ = kLiquid;
    std::vector<float> invD_, delta_;
    std::vector<std::uint8_t> full_;
    // Per particle: G_wall,i = sum_b phi_b grad W_ib and sum_b phi_b v_b . grad W_ib (the
    // walls' velocities are fixed within a step), so the passes need no boundary loop for it.
    std::vector<Vec3f> wallGrad_;
    std::vector<float> wallRate_;
    std::vector<Sums> partials_;
    // Increments (fluid rows; B: wall samples, indexed by b).
    std::vector<float> inc_, incB_, prev_, prevB_;  // increments; Chebyshev: the last ones applied
    std::vector<float> rate_;  // the divergence solve's last rates per row (fluid, then active walls)
    bool ratesValid_ = false;  // rate_ holds the rates of the current velocities
    // grad W_ij of this step's pairs (x, y, z apart) and grad W_ib of its boundary pairs,
    // set in prepare(): positions only move in integration, so every pass reuses them.
    std::vector<std::size_t> off_, boff_;
    std::vector<float> gx_, gy_, gz_;
    // The fluid lists' indices at the same places (idx_[off_[i] + t] = list entry t of i):
    // the passes read them as one dense stream, without the lists' stride padding.
    std::vector<std::uint32_t> idx_;
    std::span<const std::uint32_t> pairsOf(std::size_t i) const {
        return {idx_.data() + off_[i], off_[i + 1] - off_[i]};
    }
    // Gradient correction only: L_i (6 floats, symmetric; Ls_ the smoothing's scratch), its
    // fade w_i, and the uncorrected grad W_ib (gx_.. then hold (L_i + L_j) grad W_ij / 2,
    // bg_ L_i grad W_ib); without the correction bgu_ is unused (bg_ is read instead).
    std::vector<float> L_, Ls_, fade_;
    std::vector<Vec3f> bgu_;
    std::vector<Vec3f> bg_;
    float* kappa_ = nullptr;
    float* kappaV_ = nullptr;
};

}  // namespace

// The solver compiled for this target (HWY_DYNAMIC_DISPATCH picks one per solver made).
PressureSolver* MakeDfsph(const SolverConfig& c) { return new Dfsph(c); }

}  // namespace HWY_NAMESPACE
}  // namespace mn::sph
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace mn::sph {

HWY_EXPORT(MakeDfsph);

std::unique_ptr<PressureSolver> makeDfsph(const SolverConfig& c) {
    return std::unique_ptr<PressureSolver>(HWY_DYNAMIC_DISPATCH(MakeDfsph)(c));
}

}  // namespace mn::sph
#endif
