// The "surface" scene section: defaults, values, and errors that name the field.
#include <doctest/doctest.h>

#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/surface/SurfaceSettings.h"

using namespace mn;
using namespace mn::surface;

namespace {
std::string errorOf(const std::string& json) {
    try {
        ConfigReader scene = ConfigReader::fromString(json, "scene.json");
        readSurfaceConfig(scene);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("surface config: defaults when the section is absent") {
    ConfigReader scene = ConfigReader::fromString(R"({"spacing": 0.01})");
    const SurfaceConfig c = readSurfaceConfig(scene);
    CHECK(c.enabled);
    CHECK(c.cellSize == 0.0);
    const Settings s = makeSettings(c, 0.01);
    CHECK(s.cellSize == doctest::Approx(0.01));
    CHECK(s.supportRadius == doctest::Approx(0.02));
    CHECK(s.particleSpacing == doctest::Approx(0.01));
    CHECK(s.iso == doctest::Approx(0.45));
}

TEST_CASE("surface config: values are read and turned into settings") {
    ConfigReader scene = ConfigReader::fromString(
        R"({"surface": {"enabled": false, "resolution": 2, "kernelRadius": 2.5, "iso": 0.4, "blockCells": 6, "smoothing": 3}})");
    const SurfaceConfig c = readSurfaceConfig(scene);
    scene.finish();
    CHECK(!c.enabled);
    const Settings s = makeSettings(c, 0.004);
    CHECK(s.cellSize == doctest::Approx(0.002));
    CHECK(s.supportRadius == doctest::Approx(0.01));
    CHECK(s.iso == doctest::Approx(0.4));
    CHECK(s.blockCells == 6);
    CHECK(s.smoothing == 3);
    ConfigReader plain = ConfigReader::fromString(R"({})");
    CHECK(makeSettings(readSurfaceConfig(plain), 0.01).smoothing == 16);  // scenes smooth by default

    ConfigReader absolute = ConfigReader::fromString(R"({"surface": {"cellSize": 0.003}})");
    CHECK(makeSettings(readSurfaceConfig(absolute), 0.01).cellSize == doctest::Approx(0.003));
}

TEST_CASE("surface config: errors name the file and field") {
    const std::string typo = errorOf(R"({"surface": {"resolutoin": 2}})");
    CHECK(typo.find("scene.json") != std::string::npos);
    CHECK(typo.find("resolutoin") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"iso": 1.5}})").find("surface.iso") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"iso": 1.0}})").find("iso") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"cellSize": -1}})").find("cellSize") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"cellSize": 0.01, "resolution": 2}})").find("not both") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"blockCells": 2.5}})").find("blockCells") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"smoothing": 101}})").find("smoothing") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"smoothing": -1}})").find("smoothing") != std::string::npos);
    CHECK(errorOf(R"({"surface": 3})").find("surface") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"kernelRadius": 1.5}})").empty());
}

TEST_CASE("surface settings: validate names the bad field") {
    Settings s;
    CHECK_NOTHROW(s.validate());
    s.cellSize = 0;
    CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("cellSize"), std::invalid_argument);
    s = Settings{};
    s.supportRadius = 0.5f * s.particleSpacing;
    CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("supportRadius"), std::invalid_argument);
    CHECK_THROWS_AS(makeSettings(SurfaceConfig{}, 0.0), std::invalid_argument);
}
