// Gravity: a_i += g on every particle (thesis 3.11, f^ext = rho g), m g / M_i for a phase
// with an added-mass inertia M_i (PhaseParams::inertia).
#include "minnaert/sph/Force.h"

namespace mn::sph {

namespace {
class Gravity final : public Force {
public:
    const char* name() const override { return "gravity"; }
    void apply(ForceContext& ctx) override {
        const Vec3f g = ctx.gravity;
        Vec3f* a = ctx.particles.acceleration;
        const std::uint8_t* phase = ctx.particles.phase;
        // The weight m g over the inertia (PhaseParams::inertia): g for a phase without added mass.
        Vec3f gp[kPhaseCount];
        for (std::size_t p = 0; p < kPhaseCount; ++p) gp[p] = g * inertiaScale(ctx.phases.phase[p]);
        ctx.jobs.parallelFor("sph.force.gravity", ctx.particles.count, 8192, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) a[i] += gp[phase[i]];
        });
    }
};
}  // namespace

std::unique_ptr<Force> makeGravity(const ForceParameters&) { return std::make_unique<Gravity>(); }

}  // namespace mn::sph
