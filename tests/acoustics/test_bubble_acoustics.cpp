// The per-bubble parameter block: frequency, decay, glide, amplitude, culling, config.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/acoustics/Minnaert.h"
#include "minnaert/engine/Config.h"

using namespace mn::acoustics;

TEST_CASE("BubbleAcoustics: Minnaert at local pressure, glide xi d, amplitude grows with R") {
    BubbleAcoustics ac;
    const auto a = ac.evaluate(1e-3, 0.5);
    Medium w;
    CHECK(a.pressure == doctest::Approx(101325 + 998.2 * 9.81 * 0.5));
    CHECK(a.frequency == doctest::Approx(minnaertFrequency(w, 1e-3, a.pressure, 1.4)));
    CHECK(a.glideRate == doctest::Approx(0.1 * a.decayRate));
    CHECK(a.audible);
    CHECK(ac.evaluate(2e-3, 0.5).amplitude > a.amplitude);
    // A monopole at a given excitation eps radiates p = rho w0^2 R0^3 eps / r (Leighton 1994):
    // the amplitudes of two sizes stand as w0^2 R0^3 does.
    const auto b = ac.evaluate(2e-3, 0.5);
    const double wa = 2 * M_PI * a.frequency, wb = 2 * M_PI * b.frequency;
    CHECK(b.amplitude / a.amplitude == doctest::Approx(wb * wb * 8e-9 / (wa * wa * 1e-9)).epsilon(0.01));
}

TEST_CASE("BubbleAcoustics: culls what nobody hears") {
    AcousticsConfig c;
    c.minAmplitude = 0;  // only the frequency band
    BubbleAcoustics ac(c);
    CHECK_FALSE(ac.evaluate(0.1e-3, 0.1).audible);  // ~33 kHz
    CHECK_FALSE(ac.evaluate(0.2, 0.1).audible);     // ~16 Hz
    CHECK(ac.evaluate(1e-3, 0.1).audible);
    AcousticsConfig quiet;
    quiet.minAmplitude = 0.5;
    CHECK_FALSE(BubbleAcoustics(quiet).evaluate(0.3e-3, 0.1).audible);  // 0.3 mm: 0.3
}

TEST_CASE("BubbleAcoustics: Strasberg option raises the pitch near the surface") {
    AcousticsConfig c;
    c.strasberg = true;
    const double near = BubbleAcoustics(c).evaluate(1e-3, 1.5e-3).frequency;
    const double plain = BubbleAcoustics().evaluate(1e-3, 1.5e-3).frequency;
    CHECK(near > plain * 1.1);
}

TEST_CASE("readAcousticsConfig: reads keys, rejects bad names and values") {
    auto scene = mn::ConfigReader::fromString(
        R"({"acoustics": {"kappa": 1.2, "damping": "vanDenDoel", "strasberg": true,
            "medium": {"density": 1000}}})");
    const AcousticsConfig c = readAcousticsConfig(scene);
    CHECK(c.kappa == 1.2);
    CHECK(c.damping == DampingModel::VanDenDoel);
    CHECK(c.strasberg);
    CHECK(c.medium.liquidDensity == 1000);
    auto bad = mn::ConfigReader::fromString(R"({"acoustics": {"damping": "leighton"}})");
    CHECK_THROWS_AS(readAcousticsConfig(bad), mn::ConfigError);
    auto typo = mn::ConfigReader::fromString(R"({"acoustics": {"kapa": 1.2}})");
    CHECK_THROWS_AS(readAcousticsConfig(typo), mn::ConfigError);
    auto range = mn::ConfigReader::fromString(R"({"acoustics": {"minFrequency": 100, "maxFrequency": 50}})");
    CHECK_THROWS_AS(readAcousticsConfig(range), mn::ConfigError);
    auto none = mn::ConfigReader::fromString("{}");
    CHECK(readAcousticsConfig(none).kappa == 1.4);
}
