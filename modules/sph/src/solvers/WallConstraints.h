#pragma once
// Wall samples as constraints of the DFSPH projection (after Band et al. 2018,
// "Pressure boundaries for implicit incompressible SPH", ACM TOG 37(2): boundary
// samples get pressure values of their own). Each boundary particle b near the fluid
// is a number-density constraint like a fluid particle, fixed in place:
//   delta_b = sum_b' phi_b' W_bb' + sum_f W_bf          (b' boundary, f fluid; phi = V_b / V0)
//   D delta_b / Dt = sum_f (v_b - v_f) . grad W_bf
// Its multiplier lambda_b enters the fluid's velocity change with the fluid's own,
//   v_f -= dt / M_f sum_b (phi_b lambda_f + lambda_b) grad W_fb,
// the transpose of the constraint gradient (J^T), so the projection J M^-1 J^T stays
// symmetric and adds no energy (M_f the fluid particle's inertia). The Jacobi diagonal of
// b is sum_f |grad W_bf|^2 / M_f, floored at half that of a flat-wall sample under a fluid
// lattice so that a sample the fluid only grazes takes no huge steps.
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
    // Per step, after densities: wall-sample lists, number densities, diagonals. The
    // samples with fluid within h (the active ones) and their fluid lists are the
    // transpose of the fluid's boundary lists (ctx.boundaryNeighbours), so both sides see
    // the same pairs and no sample far from the fluid is visited; every per-sample loop
    // runs over the active ones, and a sample that stops being active has its multipliers
    // set to 0. `invMass` per phase (1 / inertia); `restNumber` the rest number density 1 / V0.
    void prepare(ForceContext& ctx, const float* invMass, float restNumber, std::uint32_t minNeighbours);

    // D delta_b / Dt of active sample active()[a] for the fluid velocities v (with the
    // wall's own velocity when `moving`, else the wall at rest: the response to a change).
    float rate(const ForceContext& ctx, std::size_t a, const Vec3f* v, bool moving) const {
        const Vec3f vb = moving ? ctx.container.boundary().velocity[active_[a]] : Vec3f{};
        float r = 0;
        for (std::size_t t = goff_[a]; t < goff_[a + 1]; ++t) r += dot(vb - v[fluid_[t]], grad_[t]);
        return r;
    }

    // Active samples (ascending b) and per-sample data indexed by b.
    std::span<const std::uint32_t> active() const { return active_; }
    float number(std::uint32_t b) const { return delta_[b]; }     // delta_b
    float inverseDiagonal(std::uint32_t b) const { return invD_[b]; }
    bool full(std::uint32_t b) const { return full_[b] != 0; }    // enough neighbours for the divergence solve
    // Multipliers of the two solves (lambda_b of the density solve, lambdaV_b of the divergence solve).
    std::vector<float>& multipliers(bool density) { return density ? lambda_ : lambdaV_; }
    // p_b = (lambda_b + lambdaV_b) delta0^2 / phi_b [Pa] for every boundary particle (0 away from fluid).
    void updatePressure(const ForceContext& ctx);
    std::span<const float> pressure() const { return pressure_; }
    std::size_t size() const { return lambda_.size(); }

private:
    void transposeFluidLists(const ForceContext& ctx);

    // Active samples in ascending b; active_[a]'s fluid particles (ascending) at
    // fluid_[goff_[a], goff_[a+1]), grad W_bf of those pairs at the same places in grad_.
    std::vector<std::uint32_t> active_, fluid_, slot_;
    std::vector<std::size_t> goff_;
    std::vector<Vec3f> grad_;
    std::vector<float> restWall_;            // sum_b' phi_b' W_bb' (rigid walls: computed once)
    std::vector<std::uint32_t> wallCount_;   // boundary neighbours (self included)
    std::vector<float> lambda_, lambdaV_, invD_, delta_, pressure_;
    std::vector<std::uint8_t> full_;
    std::vector<float> invMass_;
    float diagFloor_ = 0, restNumber_ = 0;
};

}  // namespace mn::sph
