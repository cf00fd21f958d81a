#pragma once
// How air particles move: the part of the two-phase model that makes it stable
// at the real water/air density ratio (docs/TWOPHASE.md explains the choice).
//
// The thesis moves an air particle like any other, a = f / rho (3.11). With
// rho_air / rho_water = 1/829 the pressure of the liquid around accelerates an
// air particle ~829 g; it jumps far within one step and the simulation goes
// unstable (thesis 5.4.4). Physically a bubble cannot do that: it has to push
// the liquid out of its way, so its inertia is the liquid's added mass, and the
// liquid drags it. Model "drag" (default) integrates every air particle i,
// after the SPH step, implicitly in its velocity:
//
//   m_eff dv/dt = F_FK + F_AM + F_g + F_air + V (f^s + f^b) + gamma_l (u_l - v) + gamma_a (u_a - v)
//
//   phi   = colour c_i (0..1): how much of i's neighbourhood is liquid
//   m_eff = m_i + C_m rho_l V_i                          added mass (sphere C_m = 1/2), for every
//           air particle: inside a bubble (phi ~ 0) its air moves with the bubble
//   F_FK  = phi rho_l V_i (Du/Dt - g)                    Froude-Krylov: -V grad p of the liquid
//   F_AM  = C_m phi rho_l V_i Du/Dt                      added mass, explicit part
//   F_g   = m_i g - (1 - phi) rho0_air V_i g             weight minus the displaced ambient air
//   F_air = -sum_k(air) V_i V_k (p_i + p_k)/2 grad W_ik  the gas pressure inside a bubble, the
//           pair force table 3.1 leaves out (option airPressure): without it the air of a
//           bubble collapses onto itself (nothing holds it apart) and its number density
//           and pressure blow up; with the added-mass inertia it is as stiff as the liquid
//   f^s   = surface tension (3.18), f^b = buoyancy (3.21), force densities
//   gamma_l = 1/2 C_d rho_l pi r^2 phi max(|v - u_l|, u_min)   quadratic drag (Ihmsen et al. 2011
//           couple air and liquid through their velocity field; C_d = 8/3 for cap bubbles)
//   gamma_a = m_eff / tau_air                            air relaxes to the air around it
//             (bubble interior, atmosphere; the thesis's air-air pressure is absent)
//   u_l, Du/Dt: kernel-weighted liquid velocity and acceleration around i this step
//   u_a: kernel-weighted velocity of the air around (0 when i is alone: still air)
//
// In still water this gives the classic bubble acceleration 2 g at release and a
// terminal rise speed sqrt(8 r g / (3 C_d)) (Davies & Taylor 1950 for C_d = 8/3),
// whatever the density ratio: the stability no longer depends on it. The drag's
// reaction goes to the liquid neighbours (two-way, momentum conserving), so the
// liquid column around a rising bubble is lifted by its buoyancy.
// Model "thesis": the SPH step's own velocity (a = f / rho) with only the
// acceleration clamp. Both clamp |dv/dt| <= maxAcceleration and project the new
// position into the container.
//
// The pressure solver still sees air particles (liquid-air pressure, table 3.1):
// with the number-density estimate (Solenthaler & Pajarola 2008) and matched
// stiffness (k_air rho0_air = k_liq rho0_liq) an air particle holds its volume
// against the liquid exactly like a liquid particle would, which keeps bubbles
// open; its own pressure acceleration inside the step is then replaced here.
#include <cstdint>
#include <memory>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/sph/Force.h"
#include "minnaert/sph/twophase/AirConfig.h"
#include "minnaert/sph/twophase/ColourField.h"
#include "minnaert/sph/twophase/TwoPhaseDiagnostics.h"

namespace mn::sph {
class Simulation;
}

namespace mn::sph::twophase {

// Columns the two-phase code adds to the "particles" table.
struct TwoPhaseColumns {
    Column<Vec3f> startPosition;  // "twophase.startPosition": position at the step's start [m]
    Column<Vec3f> startVelocity;  // "twophase.startVelocity": velocity when forces run [m/s]
    Column<std::uint8_t> trapped; // "twophase.trapped": air that has been inside the liquid
    Column<float> volume;         // "air.volume": volume of air an air particle carries [m^3]
    Column<std::uint8_t> covered; // "twophase.covered": void searches in a row the liquid covered it
    ColourColumns colour;
};
TwoPhaseColumns registerTwoPhaseColumns(Table& table);

// Relaxation time of air towards the air around it [s].
inline constexpr float kAirRelaxationTime = 0.005f;
// Slip speed below which the quadratic drag is linearised [m/s].
inline constexpr float kMinSlipSpeed = 0.05f;
// Colour at and above which an air particle counts as trapped in the liquid.
inline constexpr float kTrapColour = 0.6f;

// A force that only records the state at the start of the step (positions, and
// velocities when forces run) for the coupling, and gives the time-step limit
// that keeps every air particle within maxDisplacement * h per step.
class AirStepStart final : public Force {
public:
    AirStepStart(const AirConfig& config) : config_(config) {}
    const char* name() const override { return "twophase.stepStart"; }
    void apply(ForceContext& ctx) override;
    // The two-phase columns; writes the start record and the air's density.
    void declare(Table& table, std::vector<std::string>& writes) override;
    float maxTimeStep(const ForceContext& ctx) const override;

private:
    const AirConfig& config_;
};

class AirCoupling {
public:
    explicit AirCoupling(const AirConfig& config) : config_(config) {}
    // After Simulation::step(dt): new air velocities and positions (see top),
    // drag reaction on the liquid, diagnostics of the step's air motion.
    void apply(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& columns, float dt,
               TwoPhaseDiagnostics& diagnostics);

private:
    const AirConfig& config_;
    std::vector<Vec3f> reaction_;   // per row: drag reaction per unit kernel weight [N]
    std::vector<Vec3f> newVelocity_, newPosition_;
    struct Partial {
        float maxDisp = 0, maxSpeed = 0, maxAcc = 0;
        std::size_t clamped = 0, trapped = 0;
        double rise = 0, slip = 0;
    };
    std::vector<Partial> partials_;
};

}  // namespace mn::sph::twophase
