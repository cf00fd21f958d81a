#include <doctest/doctest.h>

#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/sph/twophase/AirConfig.h"

using namespace mn;
using namespace mn::sph::twophase;

namespace {
AirConfig read(const std::string& json) {
    ConfigReader r = ConfigReader::fromString(json, "<test>");
    AirConfig c = readAirConfig(r);
    return c;
}
}  // namespace

TEST_CASE("air config: absent means liquid only; defaults are air and water at 20 C in SI") {
    CHECK_FALSE(read("{}").enabled);
    const AirConfig c = read(R"({"air": {}})");
    CHECK(c.enabled);
    CHECK(c.restDensity == doctest::Approx(1.204));
    CHECK(c.viscosity == doctest::Approx(1.81e-5));
    CHECK(c.surfaceTension == doctest::Approx(0.0728));
    CHECK(c.coupling.model == CouplingModel::Drag);
    CHECK(c.escape.enabled);
    CHECK_FALSE(c.entrainment.enabled);
}

TEST_CASE("air config: blocks, entrainment, escape and coupling are read and range-checked") {
    const AirConfig c = read(R"({"air": {
        "restDensity": 1.2, "buoyancy": 2,
        "blocks": [ {"shape": "box", "min": [0,0,0], "max": [1,1,1]},
                    {"shape": "sphere", "center": [0,1,0], "radius": 0.1, "fill": true},
                    {"shape": "cylinder", "center": [0,0,0], "radius": 0.1, "height": 0.2} ],
        "entrainment": {"minImpactSpeed": 1.5, "maxPerStep": 3, "volumeFraction": 0.1},
        "escape": {"colour": 0.2},
        "coupling": {"model": "thesis", "maxAcceleration": 50}}})");
    REQUIRE(c.blocks.size() == 3);
    CHECK(c.blocks[1].fill);
    CHECK(c.blocks[0].contains({0.5f, 0.5f, 0.5f}));
    CHECK_FALSE(c.blocks[0].contains({1.5f, 0.5f, 0.5f}));
    CHECK(c.blocks[1].contains({0.0f, 1.05f, 0.0f}));
    CHECK(c.blocks[2].contains({0.0f, 0.15f, 0.05f}));
    CHECK_FALSE(c.blocks[2].contains({0.0f, 0.25f, 0.0f}));
    CHECK(c.entrainment.enabled);
    CHECK(c.entrainment.minImpactSpeed == doctest::Approx(1.5));
    CHECK(c.entrainment.maxPerStep == 3);
    CHECK(c.entrainment.volumeFraction == doctest::Approx(0.1));
    CHECK(c.escape.colour == doctest::Approx(0.2));
    CHECK(c.coupling.model == CouplingModel::Thesis);
    CHECK(c.buoyancy == doctest::Approx(2));
}

TEST_CASE("air config: bad input names the field") {
    auto message = [](const std::string& json) {
        try {
            read(json);
        } catch (const ConfigError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message(R"({"air": {"restDensty": 1.2}})").find("restDensty") != std::string::npos);
    CHECK(message(R"({"air": {"restDensity": -1}})").find("air.restDensity") != std::string::npos);
    const std::string model = message(R"({"air": {"coupling": {"model": "magic"}}})");
    CHECK(model.find("drag") != std::string::npos);
    CHECK(model.find("thesis") != std::string::npos);
    CHECK(message(R"({"air": {"blocks": [{"shape": "box", "min": [0,0,0], "max": [0,1,1]}]}})").find("max") !=
          std::string::npos);
    CHECK(message(R"({"air": {"escape": {"color": 0.2}}})").find("color") != std::string::npos);
    CHECK(message(R"({"air": {"entrainment": {"volumeFraction": 2}}})").find("volumeFraction") != std::string::npos);
}
