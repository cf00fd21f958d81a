#pragma once
// Surface tension from the colour field (thesis 3.14-3.18; Morris 2000, as in
// Mueller et al. 2003), with one of two curvatures (`air.curvature`):
//
//   laplacian  (thesis 3.17, the default)  kappa_i = -lap c_i / |n_i|
//              f_i^s = sigma kappa_i n_i = -sigma lap c_i n_i / |n_i|     (3.18)
//   divergence (Brackbill, Kothe & Zemach 1992, CSF; Morris 2000, eqs. 22-23)
//              kappa_i = -div(n / |n|)_i
//                      = -sum_j V_j (nhat_j - nhat_i) . grad W_ij / sum_j V_j W_ij
//              f_i^s = sigma kappa_i n_i
//   a_i  += f_i^s / rho_i                    (3.11)   [f: N/m^3, a force density]
//
// lap c = div(|n| nhat) = |n| div nhat + nhat . grad |n|: the laplacian form carries a
// second term along the normal that rises and falls across the interface. Integrated
// across it, it adds nothing where both sides are sampled alike, but it pushes the two
// phases apart (the liquid away from the air, the air away from the liquid): the projection
// has no negative pressure to hold them together, so a bubble's interface opens, and a
// free surface or a wall the colour field does not see is pressed inwards. The divergence
// form is the curvature alone: on a flat interface its force is zero, across a sphere of
// radius R it integrates to 2 sigma / R. Both sums run over the particles whose normal is
// reliable (|n| h above the threshold), and the divergence is normalised by the share of
// the kernel those cover (Morris 2000, eq. 23), so a sparse neighbourhood does not read
// as curvature.
//
// applied only where |n_i| h > threshold (in the bulk n ~ 0 and n / |n| is
// noise), and, as the air phase adds it, only while there is air: without an air particle
// nothing is computed (the free surface's own tension is about 1 % of gravity at these
// spacings). A liquid-only scene's `liquid.surfaceTension` adds it withoutAir: the free
// surface's tension, a drop in vacuum. There the colour step is sampled on the liquid side
// alone: c falls from 1 to about 1/2 at the outermost particles, so the integral of |n|
// across the sampled half is 1/2, and the force is doubled (f = 2 sigma kappa n) to give the
// full jump sigma kappa; with air around, both halves are sampled (factor 1). The colour field (c, n, lap c; ColourField.h) is computed here once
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
#include <vector>

#include "minnaert/sph/Force.h"
#include "minnaert/sph/twophase/ColourField.h"

namespace mn::sph::twophase {

enum class Curvature { Laplacian, Divergence };

class SurfaceTension_Thesis final : public Force {
public:
    // sigma [N/m]; threshold on |grad c| h; wallColour: the walls' colour a_w (ColourField.h).
    SurfaceTension_Thesis(float sigma, float threshold, float wallColour = 0.0f,
                          Curvature curvature = Curvature::Laplacian, bool withoutAir = false)
        : sigma_(sigma), threshold_(threshold), wallColour_(wallColour), curvature_(curvature),
          withoutAir_(withoutAir) {}
    const char* name() const override { return "surfaceTension_thesis"; }
    void apply(ForceContext& ctx) override;
    float maxTimeStep(const ForceContext& ctx) const override;
    void declare(Table& table, std::vector<std::string>& writes) override;  // the colour field's columns

    float sigma() const { return sigma_; }
    std::uint64_t lastStep() const { return lastStep_; }

private:
    float sigma_, threshold_, wallColour_;
    Curvature curvature_;
    bool withoutAir_;
    std::vector<Vec3f> unit_;  // divergence: n / |n| where reliable, else 0
    std::vector<float> kappa_;
    std::uint64_t lastStep_ = ~0ull;
    void divergenceCurvature(ForceContext& ctx, const Vec3f* normal);
};

// Registry creator: parameters "surfaceTension" [N/m] (default 0.0728), "threshold" (0.1),
// "wallColour" (0), "curvature" (0: laplacian, 1: divergence), "withoutAir" (0; 1: also in a
// scene of liquid alone).
std::unique_ptr<Force> makeSurfaceTensionThesis(const ForceParameters& parameters);

// Force density of 3.18 at one particle from its colour field values.
inline Vec3f surfaceForceDensity(float sigma, float threshold, float h, Vec3f n, float lapC) {
    const float len = length(n);
    if (!(len * h > threshold) || len <= 0.0f) return {};
    return n * (-sigma * lapC / len);
}

}  // namespace mn::sph::twophase
