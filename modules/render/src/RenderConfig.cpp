#include "minnaert/render/RenderConfig.h"

#include <cmath>

namespace mn::render {

namespace {
constexpr float kDeg = 3.14159265358979f / 180.0f;
}

RenderConfig readRenderConfig(mn::ConfigReader& scene) {
    RenderConfig c;
    ConfigReader r = scene.object("render");
    c.width = r.integer("width", c.width, {.min = 16, .max = 16384});
    c.height = r.integer("height", c.height, {.min = 16, .max = 16384});
    c.samples = r.integer("samples", c.samples, {.min = 1, .max = 16});
    const std::string view = r.choice("view", "surface", {"surface", "particles", "both"});
    c.view = view == "surface" ? ViewMode::Surface : view == "particles" ? ViewMode::Particles : ViewMode::Both;
    const std::string pc = r.choice("particleColor", "phase", {"phase", "bubble", "pressure", "speed"});
    c.particleColor = pc == "phase"    ? ParticleColoring::Phase
                      : pc == "bubble" ? ParticleColoring::Bubble
                      : pc == "pressure" ? ParticleColoring::Pressure
                                         : ParticleColoring::Speed;
    c.particleRadius = float(r.number("particleRadius", 0.0, {.min = 0, .max = 10}));
    c.drawBubbles = r.boolean("bubbles", c.drawBubbles);
    c.drawContainer = r.boolean("container", c.drawContainer);
    c.shaderDir = r.string("shaderDir", "");

    ConfigReader cam = r.object("camera");
    auto& k = c.camera;
    k.target = cam.vec3("target", k.target);
    k.yaw = float(cam.number("yaw", k.yaw / kDeg, {.min = -720, .max = 720})) * kDeg;
    k.pitch = float(cam.number("pitch", k.pitch / kDeg, {.min = -89, .max = 89})) * kDeg;
    k.distance = float(cam.number("distance", k.distance, {.min = 1e-3, .max = 1e4}));
    k.fovY = float(cam.number("fov", k.fovY / kDeg, {.min = 1, .max = 170})) * kDeg;
    k.nearPlane = float(cam.number("near", k.nearPlane, {.min = 1e-5, .max = 1e3, .exclusiveMin = true}));
    k.farPlane = float(cam.number("far", k.farPlane, {.min = 1e-3, .max = 1e6}));
    if (!(k.farPlane > k.nearPlane)) cam.fail("far", "must be greater than near");
    // Framed on the scene (container and drops) unless the scene places the camera itself.
    c.autoCamera = cam.boolean("auto", !(cam.has("target") || cam.has("distance")));
    cam.finish();

    ConfigReader env = r.object("environment");
    c.environment.procedural = env.choice("source", "procedural", {"procedural", "files"}) == "procedural";
    c.environment.size = env.integer("size", c.environment.size, {.min = 4, .max = 4096});
    c.environment.sunDirection = env.vec3("sunDirection", c.environment.sunDirection);
    if (length(c.environment.sunDirection) <= 0) env.fail("sunDirection", "must not be zero");
    ConfigReader files = env.object("files");
    static const char* names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
    for (int f = 0; f < 6; ++f) {
        c.environment.files[f] = files.string(names[f], "");
        if (!c.environment.procedural && c.environment.files[f].empty())
            files.fail(names[f], "source is \"files\": six faces px nx py ny pz nz are needed");
    }
    files.finish();
    env.finish();

    ConfigReader water = r.object("water");
    c.water.refractiveIndex = float(water.number("refractiveIndex", c.water.refractiveIndex, {.min = 1.0, .max = 3.0}));
    c.water.color = water.vec3("color", c.water.color, {.min = 0, .max = 1});
    c.water.absorption = float(water.number("absorption", c.water.absorption, {.min = 0, .max = 1e3}));
    c.water.deepColor = water.vec3("deepColor", c.water.deepColor, {.min = 0, .max = 1});
    water.finish();

    r.finish();
    return c;
}

}  // namespace mn::render
