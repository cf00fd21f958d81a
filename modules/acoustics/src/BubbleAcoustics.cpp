#include "minnaert/acoustics/BubbleAcoustics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "minnaert/acoustics/Minnaert.h"
#include "minnaert/engine/Config.h"

namespace mn::acoustics {

namespace {
void require(bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("AcousticsConfig.") + field + ": " + what);
}
}  // namespace

BubbleAcoustics::BubbleAcoustics(const AcousticsConfig& c) : config_(c) {
    const Medium& m = c.medium;
    require(m.liquidDensity > 0, "medium.liquidDensity", "must be > 0");
    require(m.liquidViscosity >= 0, "medium.liquidViscosity", "must be >= 0");
    require(m.surfaceTension >= 0, "medium.surfaceTension", "must be >= 0");
    require(m.soundSpeed > 0, "medium.soundSpeed", "must be > 0");
    require(m.gasGamma > 1, "medium.gasGamma", "must be > 1");
    require(m.gasThermalDiffusivity > 0, "medium.gasThermalDiffusivity", "must be > 0");
    require(m.atmosphericPressure > 0, "medium.atmosphericPressure", "must be > 0");
    require(m.gravity >= 0, "medium.gravity", "must be >= 0");
    require(c.kappa > 0, "kappa", "must be > 0");
    require(c.glide >= 0, "glide", "must be >= 0");
    require(c.amplitudeScale >= 0, "amplitudeScale", "must be >= 0");
    require(c.referenceRadius > 0, "referenceRadius", "must be > 0");
    require(c.minFrequency >= 0 && c.maxFrequency > c.minFrequency, "minFrequency/maxFrequency",
            "need 0 <= minFrequency < maxFrequency");
    require(c.minAmplitude >= 0, "minAmplitude", "must be >= 0");
    require(c.maxAmplitude >= 0, "maxAmplitude", "must be >= 0 (0: no ceiling)");
}

AcousticParameters BubbleAcoustics::evaluate(double radius, double depth) const {
    const AcousticsConfig& c = config_;
    AcousticParameters a;
    a.pressure = localPressure(c.medium, depth);  // p0 = p_atm + rho g depth
    const double omega0 = minnaertAngularFrequency(c.medium, radius, a.pressure, c.kappa);  // eq. 2.8
    a.terms = devinDamping(c.medium, radius, a.pressure, omega0);
    a.decayRate = c.damping == DampingModel::Devin ? decayRateFromDamping(omega0, a.terms.total())
                                                   : vanDenDoelDecayRate(radius);
    a.frequency = omega0 / (2.0 * std::numbers::pi);
    if (c.strasberg) a.frequency *= strasbergFactor(radius, depth);
    a.glide = c.glide;
    a.glideRate = c.glide * a.decayRate;  // van den Doel 2005: xi d
    a.amplitude = c.amplitudeScale * std::pow(radius / c.referenceRadius, c.amplitudeExponent);
    a.audible = a.frequency >= c.minFrequency && a.frequency <= c.maxFrequency &&
                a.amplitude >= c.minAmplitude;
    return a;
}

AcousticsConfig readAcousticsConfig(ConfigReader& scene) {
    AcousticsConfig c;
    ConfigReader r = scene.object("acoustics");
    c.kappa = r.number("kappa", c.kappa, {.min = 1.0, .max = 2.0});
    const std::string damping = r.choice("damping", "devin", {"devin", "vanDenDoel"});
    c.damping = damping == "devin" ? DampingModel::Devin : DampingModel::VanDenDoel;
    c.glide = r.number("glide", c.glide, {.min = 0.0, .max = 10.0});
    c.amplitudeScale = r.number("amplitudeScale", c.amplitudeScale, {.min = 0.0, .max = 1e6});
    c.referenceRadius =
        r.number("referenceRadius", c.referenceRadius, {.min = 0.0, .max = 1.0, .exclusiveMin = true});
    c.amplitudeExponent = r.number("amplitudeExponent", c.amplitudeExponent, {.min = 0.0, .max = 4.0});
    c.minFrequency = r.number("minFrequency", c.minFrequency, {.min = 0.0, .max = 1e6});
    c.maxFrequency = r.number("maxFrequency", c.maxFrequency, {.min = 1.0, .max = 1e7});
    if (c.maxFrequency <= c.minFrequency) r.fail("maxFrequency", "must be above minFrequency");
    c.minAmplitude = r.number("minAmplitude", c.minAmplitude, {.min = 0.0, .max = 1e6});
    c.maxAmplitude = r.number("maxAmplitude", c.maxAmplitude, {.min = 0.0, .max = 1e6});
    if (c.maxAmplitude > 0 && c.maxAmplitude < c.minAmplitude) r.fail("maxAmplitude", "must be 0 (none) or at least minAmplitude");
    c.strasberg = r.boolean("strasberg", c.strasberg);
    ConfigReader m = r.object("medium");
    Medium& md = c.medium;
    md.liquidDensity = m.number("density", md.liquidDensity, {.min = 1.0, .max = 1e5});
    md.liquidViscosity = m.number("viscosity", md.liquidViscosity, {.min = 0.0, .max = 1e3});
    md.surfaceTension = m.number("surfaceTension", md.surfaceTension, {.min = 0.0, .max = 10.0});
    md.soundSpeed = m.number("soundSpeed", md.soundSpeed, {.min = 1.0, .max = 1e5});
    md.gasGamma = m.number("gamma", md.gasGamma, {.min = 1.0, .max = 2.0, .exclusiveMin = true});
    md.gasThermalDiffusivity =
        m.number("thermalDiffusivity", md.gasThermalDiffusivity, {.min = 0.0, .max = 1.0, .exclusiveMin = true});
    md.atmosphericPressure =
        m.number("atmosphericPressure", md.atmosphericPressure, {.min = 0.0, .max = 1e8, .exclusiveMin = true});
    md.gravity = m.number("gravity", md.gravity, {.min = 0.0, .max = 1e3});
    m.finish();
    r.finish();
    BubbleAcoustics check(c);  // cross-field checks, named
    return c;
}

}  // namespace mn::acoustics
