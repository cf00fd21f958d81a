#pragma once
// Wall samples as constraints of the DFSPH projection (after Band et al. 2018,
// "Pressure boundaries for implicit incompressible SPH", ACM TOG 37(2): boundary
// samples get pressure values of their own). Each boundary particle b near the fluid
// is a density constraint like a fluid particle, fixed in place:
//   rho_b = rho0 sum_b' V_b' W_bb' + sum_f m_f W_bf          (b' boundary, f fluid)
//   D rho_b / Dt = sum_f m_f (v_b - v_f) . grad W_bf
// and its stiffness kappa_b pushes the fluid symmetrically with the fluid's own:
//   v_f -= dt sum_b psi_b (kappa_f + kappa_b) grad W_fb,   psi_b = rho0 V_b.
// This is the gradient of the constraint set (the fluid's density depends on x_f,
// so does the wall sample's), so the projection stays symmetric and cannot add
// energy. The Jacobi diagonal of b is psi_b sum_f m_f |grad W_bf|^2, floored at
// half that of a flat-wall sample under a fluid lattice so that a sample the fluid
// only grazes takes no huge steps.
// What it fixes (docs/SPH.md): with the fluid's pressure mirrored once (Akinci
// 2012), a wall pushes half as hard as fluid would, so the first fluid layer needs
// about twice the hydrostatic pressure (+72-79 % measured) and fluid at side walls
// leans into the final projection every step (about 50 of 2000 particles).
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/sph/PressureSolver.h"

namespace mn::sph {

class WallConstraints {
public:
    // Per step, after densities: wall-sample lists, densities, diagonals. The samples
    // with fluid within h (the active ones) and their fluid lists are the transpose of the
    // fluid's boundary lists (ctx.boundaryNeighbours), so both sides see the same pairs and
    // no sample far from the fluid is visited; every per-sample loop runs over the active
    // ones, and a sample that stops being active has its stiffness set to 0. `mass` per
    // phase; the walls take the liquid's rest density.
    void prepare(ForceContext& ctx, const float* mass, float rho0, std::uint32_t minNeighbours);
    // Each solve has its own wall stiffness: `density` picks the constant-density
    // solve's (kappa_b), else the divergence solve's (kappaV_b).
    // Stiffness increments into inc() for the current fluid velocities:
    // density solve (rho*_b - rho0) / (dt^2 D_b), divergence solve (D rho_b/Dt) / (dt D_b);
    // projected so that kappa + inc >= 0.
    void increments(ForceContext& ctx, bool density, float omega);
    void accumulate(bool density);  // kappa += inc
    void clear(bool density);       // kappa = 0
    // Warm start of the density solve: keep scale * kappa_b where the sample is
    // predicted to compress, else 0.
    void warmFilter(ForceContext& ctx, float scale);
    // p_b = (kappa_b + kappaV_b) rho0^2 [Pa] for every boundary particle (0 away from fluid).
    void updatePressure();

    const float* stiffness(bool density) const { return density ? kappa_.data() : kappaV_.data(); }
    const float* inc() const { return inc_.data(); }
    std::span<const float> pressure() const { return pressure_; }

private:
    float rate(const ForceContext& ctx, std::size_t a) const;  // D rho_b / Dt of active sample a
    void transposeFluidLists(const ForceContext& ctx);

    // Active samples in ascending b; active_[a]'s fluid particles (ascending) at
    // fluid_[goff_[a], goff_[a+1]), grad W_bf of those pairs at the same places in grad_.
    std::vector<std::uint32_t> active_, fluid_, slot_;
    std::vector<std::size_t> goff_;
    std::vector<Vec3f> grad_;
    std::vector<float> restWall_;            // sum_b' V_b' W_bb' (rigid walls: computed once)
    std::vector<std::uint32_t> wallCount_;   // boundary neighbours (self included)
    std::vector<float> kappa_, kappaV_, inc_, invD_, rho_, pressure_;
    std::vector<std::uint8_t> full_;
    std::vector<float> mass_;
    float diagFloor_ = 0, rho0_ = 0;
};

}  // namespace mn::sph
