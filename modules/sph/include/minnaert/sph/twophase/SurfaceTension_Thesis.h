#pragma once
// Surface tension from the colour field (thesis 3.14-3.18; Morris 2000, as in
// Mueller et al. 2003):
//
//   f_i^s = -sigma lap c_i  n_i / |n_i|      (3.18)   [N/m^3, a force density]
//   a_i  += f_i^s / rho_i                    (3.11)
//
// applied only where |n_i| h > threshold (in the bulk n ~ 0 and n / |n| is
// noise), and only while there is air: without an air particle nothing is computed (the
// free surface's own tension is about 1 % of gravity at these spacings). The colour field (c, n, lap c; ColourField.h) is computed here once
// per step and kept in the particle table's twophase.* columns for the air
// coupling, entrainment, escape and diagnostics.
//
// Sign: n = grad c points into the liquid; on a liquid drop lap c < 0 at the
// interface, so f points into the liquid (it rounds the drop); around a bubble
// (liquid concave) the force points into the bubble and compresses it, so the
// air inside reaches a higher pressure than the liquid around (Laplace).
//
// Time-step hook: the explicit capillary limit dt <= 0.5 sqrt(rho h^3 / (2 pi sigma))
// (Brackbill et al. 1992), far above the other limits at water's sigma and
// real-time resolution, binding only for strong test tensions.
#include <cstdint>

#include "minnaert/sph/Force.h"
#include "minnaert/sph/twophase/ColourField.h"

namespace mn::sph::twophase {

class SurfaceTension_Thesis final : public Force {
public:
    // sigma [N/m]; threshold on |grad c| h.
    SurfaceTension_Thesis(float sigma, float threshold) : sigma_(sigma), threshold_(threshold) {}
    const char* name() const override { return "surfaceTension_thesis"; }
    void apply(ForceContext& ctx) override;
    float maxTimeStep(const ForceContext& ctx) const override;

    float sigma() const { return sigma_; }
    std::uint64_t lastStep() const { return lastStep_; }

private:
    float sigma_, threshold_;
    std::uint64_t lastStep_ = ~0ull;
};

// Registry creator: parameters "surfaceTension" [N/m] (default 0.0728), "threshold" (0.1).
std::unique_ptr<Force> makeSurfaceTensionThesis(const ForceParameters& parameters);

// Force density of 3.18 at one particle from its colour field values.
inline Vec3f surfaceForceDensity(float sigma, float threshold, float h, Vec3f n, float lapC) {
    const float len = length(n);
    if (!(len * h > threshold) || len <= 0.0f) return {};
    return n * (-sigma * lapC / len);
}

}  // namespace mn::sph::twophase
