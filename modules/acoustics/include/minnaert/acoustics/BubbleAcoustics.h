#pragma once
// Sound parameters of one bubble: the single place where radius and depth turn
// into what a voice needs (frequency, decay, glide, amplitude, audible or not).
//
//   frequency  Minnaert, thesis eq. 2.8, at p0 = p_atm + rho g depth, times the
//              optional Strasberg 1953 near-surface factor.
//   decayRate  amplitude decay [1/s]: Devin 1959 / Leighton 1994 (radiation +
//              viscous + thermal), or the van den Doel 2005 fit.
//   glide      van den Doel 2005: dphi/dt = 2 pi f0 (1 + xi d t), xi ~ 0.1;
//              we hand over glideRate = xi d [1/s] (f(t) = f0 (1 + glideRate t)).
//   amplitude  grows with radius, A = scale (R / referenceRadius)^exponent.
//              Exponent 1 by default: a breathing bubble R0 (1 + eps sin w0 t)
//              radiates p(r) = rho w0^2 R0^3 eps / r (a monopole; Leighton
//              1994, sec. 3.2), and w0 R0 is nearly constant (Minnaert), so at
//              a given excitation eps the pressure grows as R0. van den Doel
//              2005 chose 1.5 by ear. The event's excitation (the bubbles
//              module) multiplies it.
//   audible    false outside [minFrequency, maxFrequency] (20 Hz - 20 kHz) or
//              below minAmplitude: nobody hears it, no voice is spent on it.
//
// Thread safety: BubbleAcoustics is immutable after construction; evaluate()
// may be called from any thread.
#include <string>

#include "minnaert/acoustics/Damping.h"
#include "minnaert/acoustics/Medium.h"

namespace mn {
class ConfigReader;
}

namespace mn::acoustics {

enum class DampingModel { Devin, VanDenDoel };

struct AcousticsConfig {
    Medium medium{};
    double kappa = 1.4;                // polytropic index (1.4 adiabatic, 1 isothermal)
    DampingModel damping = DampingModel::Devin;
    double glide = 0.1;                // xi of van den Doel 2005 [-]
    double amplitudeScale = 1.0;       // amplitude of a bubble of referenceRadius [-]
    double referenceRadius = 1.0e-3;   // [m]
    double amplitudeExponent = 1.0;    // A ~ R^exponent (monopole at fixed excitation)
    double minFrequency = 20.0;        // [Hz]
    double maxFrequency = 20000.0;     // [Hz]
    double minAmplitude = 1.0e-3;      // below this: culled [-]
    // Ceiling of an event's amplitude (after its excitation; 0: none). A level control for
    // the mix, not physics: a resolved bubble of 17 mm rings 40x louder than a sub-grid one
    // of 0.4 mm, so a scene tuned for the small ones clips on the large.
    double maxAmplitude = 0.0;
    bool strasberg = false;            // near-surface pitch rise (Strasberg 1953)
};

struct AcousticParameters {
    double pressure = 0;     // p0 at the bubble [Pa]
    double frequency = 0;    // f0 [Hz] (with the Strasberg factor when enabled)
    double decayRate = 0;    // amplitude decay d [1/s]: p ~ exp(-d t)
    double glide = 0;        // van den Doel's xi [-]: dphi/dt = 2 pi f0 (1 + xi d t)
    double glideRate = 0;    // xi d [1/s]: f(t) = f0 (1 + glideRate t)
    double amplitude = 0;    // relative pressure amplitude [-]
    DampingTerms terms{};    // Devin terms (also filled with the van den Doel model)
    bool audible = false;
};

class BubbleAcoustics {
public:
    // Throws std::invalid_argument naming the bad field.
    explicit BubbleAcoustics(const AcousticsConfig& config = {});
    const AcousticsConfig& config() const { return config_; }

    // Parameters of a bubble of radius R [m] whose centre is `depth` [m] below
    // the free surface. Throws std::invalid_argument for R <= 0.
    AcousticParameters evaluate(double radius, double depth) const;

private:
    AcousticsConfig config_;
};

// Reads the scene's `acoustics` section (all optional):
//   { "kappa": 1.4, "damping": "devin" | "vanDenDoel", "glide": 0.1,
//     "amplitudeScale": 1, "referenceRadius": 0.001, "amplitudeExponent": 1,
//     "minFrequency": 20, "maxFrequency": 20000, "minAmplitude": 0.001,
//     "maxAmplitude": 0 (none), "strasberg": false,
//     "medium": { "density", "viscosity", "surfaceTension", "soundSpeed", "gamma",
//                 "thermalDiffusivity", "atmosphericPressure", "gravity" } }
AcousticsConfig readAcousticsConfig(ConfigReader& scene);

}  // namespace mn::acoustics
