#include <doctest/doctest.h>

#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/sph/SceneConfig.h"
#include "minnaert/sph/twophase/AirConfig.h"
#include "minnaert/sph/twophase/TwoPhase.h"

using namespace mn;
using namespace mn::sph::twophase;

namespace {
AirConfig read(const std::string& json) {
    ConfigReader r = ConfigReader::fromString(json, "<test>");
    AirConfig c = readAirConfig(r);
    return c;
}
std::string message(const std::string& json) {
    try {
        read(json);
    } catch (const ConfigError& e) {
        return std::string(e.what());
    }
    return std::string("no error");
}
}  // namespace

TEST_CASE("air config: absent means liquid only; defaults are air and water at 20 C in SI") {
    CHECK_FALSE(read("{}").enabled);
    const AirConfig c = read(R"({"air": {}})");
    CHECK(c.enabled);
    CHECK(c.restDensity == doctest::Approx(1.204));
    CHECK(c.viscosity == doctest::Approx(1.81e-5));
    CHECK(c.surfaceTension == doctest::Approx(0.0728));
    CHECK_FALSE(c.curvatureDivergence);
    CHECK(c.wallColour == 0.0f);
    CHECK(c.coupling.model == CouplingModel::Projection);
    CHECK_FALSE(c.coupling.modelGiven);
    CHECK(c.coupling.addedMass == doctest::Approx(0.5));
    CHECK(c.entrainment.enabled);
    CHECK(c.entrainment.every == 2);
    CHECK(c.entrainment.minVolume == doctest::Approx(0.5));
    CHECK(c.escape.enabled);
    CHECK(c.handover.enabled);
    CHECK(c.handover.minVolume == doctest::Approx(4.2));
}

TEST_CASE("air config: blocks, entrainment, hand-over and coupling are read and range-checked") {
    const AirConfig c = read(R"({"air": {
        "restDensity": 1.2, "buoyancy": 2,
        "blocks": [ {"shape": "box", "min": [0,0,0], "max": [1,1,1]},
                    {"shape": "sphere", "center": [0,1,0], "radius": 0.1, "fill": true},
                    {"shape": "cylinder", "center": [0,0,0], "radius": 0.1, "height": 0.2} ],
        "entrainment": {"every": 3, "minVolume": 2, "maxAirParticles": 50},
        "handover": {"minVolume": 8, "after": 5},
        "coupling": {"model": "thesis", "maxAcceleration": 50}}})");
    REQUIRE(c.blocks.size() == 3);
    CHECK(c.blocks[1].fill);
    CHECK(c.blocks[0].contains({0.5f, 0.5f, 0.5f}));
    CHECK_FALSE(c.blocks[0].contains({1.5f, 0.5f, 0.5f}));
    CHECK(c.blocks[1].contains({0.0f, 1.05f, 0.0f}));
    CHECK(c.blocks[2].contains({0.0f, 0.15f, 0.05f}));
    CHECK_FALSE(c.blocks[2].contains({0.0f, 0.25f, 0.0f}));
    CHECK(c.entrainment.every == 3);
    CHECK(c.entrainment.minVolume == doctest::Approx(2));
    CHECK(c.entrainment.maxAirParticles == 50);
    CHECK(c.handover.minVolume == doctest::Approx(8));
    CHECK(c.handover.after == 5);
    CHECK(c.coupling.model == CouplingModel::Thesis);
    CHECK(c.coupling.modelGiven);
    CHECK(c.buoyancy == doctest::Approx(2));
}

TEST_CASE("air config: bad input names the field") {
    CHECK(message(R"({"air": {"restDensty": 1.2}})").find("restDensty") != std::string::npos);
    CHECK(message(R"({"air": {"restDensity": -1}})").find("air.restDensity") != std::string::npos);
    const std::string model = message(R"({"air": {"coupling": {"model": "magic"}}})");
    CHECK(model.find("projection") != std::string::npos);
    CHECK(model.find("drag") != std::string::npos);
    CHECK(message(R"({"air": {"blocks": [{"shape": "box", "min": [0,0,0], "max": [0,1,1]}]}})").find("max") !=
          std::string::npos);
    CHECK(message(R"({"air": {"escape": {"colour": 0.2}}})").find("colour") != std::string::npos);
    CHECK(message(R"({"air": {"entrainment": {"every": 0}}})").find("every") != std::string::npos);
    CHECK(message(R"({"air": {"entrainment": {"minImpactSpeed": 1}}})").find("minImpactSpeed") != std::string::npos);
}

TEST_CASE("air config: the coupling follows the solver, and a model the solver cannot take is refused") {
    auto configure = [](const std::string& json) {
        ConfigReader r = ConfigReader::fromString(json, "<test>");
        sph::SceneConfig s = sph::readSphConfig(r);
        AirConfig a = readAirConfig(r);
        configurePhases(a, s);
        return std::make_pair(s, a);
    };
    {
        const auto [s, a] = configure(R"({"solver": {"method": "dfsph"}, "air": {}})");
        CHECK(a.coupling.model == CouplingModel::Projection);
        CHECK(s.solver.densityEstimate == sph::DensityEstimate::Number);
        CHECK(s.phases.interacts[sph::kAir][sph::kAir]);
    }
    {
        const auto [s, a] = configure(R"({"solver": {"method": "wcsph"}, "air": {}})");
        CHECK(a.coupling.model == CouplingModel::Drag);
    }
    CHECK_THROWS_WITH_AS(configure(R"({"solver": {"method": "dfsph"}, "air": {"coupling": {"model": "drag"}}})"),
                         doctest::Contains("projection"), ConfigError);
    CHECK_THROWS_WITH_AS(configure(R"({"solver": {"method": "wcsph"}, "air": {"coupling": {"model": "projection"}}})"),
                         doctest::Contains("dfsph"), ConfigError);
}

TEST_CASE("air config: the surface tension's curvature and the walls' colour are checked") {
    CHECK(read(R"({"air": {"curvature": "divergence", "wallColour": 0.5}})").curvatureDivergence);
    CHECK(read(R"({"air": {"wallColour": 1}})").wallColour == 1.0f);
    CHECK(message(R"({"air": {"curvature": "mean"}})").find("curvature") != std::string::npos);
    CHECK(message(R"({"air": {"wallColour": 2}})").find("wallColour") != std::string::npos);
}
