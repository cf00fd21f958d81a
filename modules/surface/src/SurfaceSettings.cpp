#include "minnaert/surface/SurfaceSettings.h"

#include <cmath>
#include <stdexcept>

namespace mn::surface {

void Settings::validate() const {
    auto bad = [](const char* field, const std::string& why) {
        throw std::invalid_argument(std::string("surface settings: ") + field + " " + why);
    };
    if (!(particleSpacing > 0) || !std::isfinite(particleSpacing)) bad("particleSpacing", "must be > 0");
    if (!(supportRadius > 0) || !std::isfinite(supportRadius)) bad("supportRadius", "must be > 0");
    if (!(cellSize > 0) || !std::isfinite(cellSize)) bad("cellSize", "must be > 0");
    if (!(iso > 0 && iso < 1)) bad("iso", "must be in (0, 1) (the field is 1 inside the liquid)");
    if (blockCells < 2 || blockCells > 64) bad("blockCells", "must be in [2, 64]");
    if (smoothing < 0 || smoothing > 100) bad("smoothing", "must be in [0, 100]");
    if (supportRadius < particleSpacing)
        bad("supportRadius", "must be at least the particle spacing (else the field has holes)");
    if (supportRadius / cellSize > 63)
        bad("cellSize", "is too small for the support radius (more than 63 cells per radius)");
}

SurfaceConfig readSurfaceConfig(ConfigReader& scene) {
    ConfigReader s = scene.object("surface");
    SurfaceConfig c;
    c.enabled = s.boolean("enabled", c.enabled);
    if (s.has("cellSize") && s.has("resolution"))
        s.fail("cellSize", "give either cellSize [m] or resolution [cells per spacing], not both");
    c.cellSize = s.number("cellSize", 0.0, {.min = 1e-5, .max = 1.0});
    c.resolution = s.number("resolution", c.resolution, {.min = 0.1, .max = 16.0});
    c.kernelRadius = s.number("kernelRadius", c.kernelRadius, {.min = 1.0, .max = 6.0});
    c.iso = s.number("iso", c.iso, {.min = 0.0, .max = 1.0, .exclusiveMin = true});
    if (c.iso >= 1.0) s.fail("iso", "must be below 1 (the field is 1 inside the liquid)");
    c.blockCells = s.integer("blockCells", c.blockCells, {.min = 2, .max = 64});
    c.smoothing = s.integer("smoothing", c.smoothing, {.min = 0, .max = 100});
    c.spray = readSprayConfig(s);
    s.finish();
    return c;
}

Settings makeSettings(const SurfaceConfig& config, double particleSpacing) {
    if (!(particleSpacing > 0)) throw std::invalid_argument("surface: particle spacing must be > 0");
    Settings s;
    s.particleSpacing = static_cast<float>(particleSpacing);
    s.supportRadius = static_cast<float>(config.kernelRadius * particleSpacing);
    s.cellSize = static_cast<float>(config.cellSize > 0 ? config.cellSize
                                                        : particleSpacing / config.resolution);
    s.iso = static_cast<float>(config.iso);
    s.blockCells = config.blockCells;
    s.smoothing = config.smoothing;
    s.validate();
    return s;
}

}  // namespace mn::surface
