#pragma once
// The colour field of the thesis (3.14-3.17, after Morris 2000 and Mueller et
// al. 2003), computed once per step on every particle and stored in columns of
// the "particles" table so that the surface-tension force, the air coupling,
// entrainment, escape and the diagnostics share it:
//
//   c_i      = sum_j a_j V_j W(x_i - x_j)          (3.14), a = 1 liquid, 0 air (3.15)
//   n_i      = grad c_i = sum_j a_j V_j grad W      (3.16)
//   lap c_i  = sum_j a_j V_j lap W                  (used by 3.17, 3.18)
//
// The container's boundary samples b (volume V_b) are in the sums with the wall's colour
// a_w (`air.wallColour`): with 1 the wall reads as liquid, so the liquid along a wall sees
// no interface there; with 0 (the default, the thesis's field) it reads as air, and the
// tension of an interface that is not there pulls the liquid off the walls and out of the
// corners (with a strong tension the voids it leaves become air). A colour-gradient tension between colours a and b scales with
// |a - b|, so Young's relation suggests the contact angle cos(theta) = (sigma_aw -
// sigma_lw) / sigma = 2 a_w - 1 (1: a wetted wall, 1/2: 90 degrees, 0: a non-wetting one);
// an estimate from the model's construction, not a measured angle.
//
// with the poly6 kernel and its derivatives (Mueller et al. 2003, eqs. 20-22),
// the self term included, and V_j = m_j / rho0_j the rest volume (the step's
// density would add the weakly compressible noise to the interface normal).
// c is normalised by its value in the bulk of a full cubic lattice of the
// scene spacing, so c = 1 inside the liquid, 0 far from it and about 1/2 on an
// interface.
//
// Neighbours come from the step's fluid lists: air-air pairs are absent from
// them, but a = 0 for air so the sum over liquid neighbours is complete.
#include <cstdint>
#include <numbers>

#include "minnaert/engine/Math.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/sph/Force.h"

namespace mn::sph::twophase {

// Poly6 kernel with gradient and Laplacian (Mueller, Charypar, Gross 2003).
struct Poly6 {
    float h = 0, h2 = 0, w = 0, g = 0;
    explicit Poly6(float radius = 1.0f) {
        const float pi = std::numbers::pi_v<float>;
        h = radius;
        h2 = h * h;
        const float h9 = h2 * h2 * h2 * h2 * h;
        w = 315.0f / (64.0f * pi * h9);
        g = -945.0f / (32.0f * pi * h9);
    }
    float W(float r2) const {
        const float d = h2 - r2;
        return r2 < h2 ? w * d * d * d : 0.0f;
    }
    // grad W = gradFactor(r2) * (xi - xj)
    float gradFactor(float r2) const {
        const float d = h2 - r2;
        return r2 < h2 ? g * d * d : 0.0f;
    }
    float laplacian(float r2) const {
        const float d = h2 - r2;
        return r2 < h2 ? g * d * (3.0f * h2 - 7.0f * r2) : 0.0f;
    }
};

// Sum of V0 W over a full cubic lattice of `spacing` around a lattice point
// (self included): the bulk value used to normalise c.
float latticeKernelSum(float spacing, float supportRadius);

struct ColourColumns {
    Column<float> colour;       // c (normalised, 0..~1)
    Column<Vec3f> normal;       // grad c [1/m]
    Column<float> laplacian;    // lap c [1/m^2]
};

// Registers (or finds) "twophase.colour", "twophase.colourNormal",
// "twophase.colourLaplacian" on the particle table.
ColourColumns registerColourColumns(Table& table);

// Computes c, grad c and lap c for every particle of ctx (a parallel pass over
// the fluid neighbour lists; results independent of the thread count).
// wallColour: a_w of the boundary samples (above).
void computeColourField(ForceContext& ctx, const ColourColumns& columns, float wallColour);

}  // namespace mn::sph::twophase
