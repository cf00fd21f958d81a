#pragma once
// Render settings, read from the scene's "render" section (docs/RENDER.md):
//
//   "render": {
//     "width": 1280, "height": 720, "samples": 4,
//     "view": "surface",            // surface | particles | both
//     "particleColor": "phase",     // phase | bubble | pressure | speed
//     "particleRadius": 0.004,      // [m], 0: the sandbox picks (spacing / 2)
//     "bubbles": true, "container": true,
//     "camera": {"target": [0,0.2,0], "yaw": 35, "pitch": 25, "distance": 1.5,
//                "fov": 45, "near": 0.01, "far": 100, "auto": false},   // degrees
//     "environment": {"source": "procedural", "size": 256, "sunDirection": [0.4,0.7,0.3],
//                     "files": {"px": "...", "nx": "...", "py": "...", "ny": "...", "pz": "...", "nz": "..."}},
//     "water": {"refractiveIndex": 1.333, "color": [0.55,0.86,0.9], "absorption": 10,
//               "deepColor": [0.02,0.16,0.22]},
//     "shaderDir": ""               // empty: source tree, then installed, then embedded
//   }
#include <array>
#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/render/OrbitCamera.h"

namespace mn::render {

enum class ViewMode { Surface, Particles, Both };
enum class ParticleColoring { Phase, Bubble, Pressure, Speed };

struct EnvironmentConfig {
    bool procedural = true;
    int size = 256;                          // face edge [texels]
    Vec3f sunDirection{0.45f, 0.65f, 0.35f};  // towards the sun, normalised on use
    std::array<std::string, 6> files;        // +x -x +y -y +z -z, when not procedural
};

struct WaterConfig {
    float refractiveIndex = 1.333f;        // water at 20 C (air: 1.0)
    // Beer-Lambert absorption per channel [1/m] = absorption * (1 - color):
    // red goes first, so deep water turns blue-green.
    Vec3f color{0.55f, 0.86f, 0.90f};
    float absorption = 10.0f;               // [1/m]
    Vec3f deepColor{0.02f, 0.16f, 0.22f};   // colour of light scattered back by deep water
};

struct RenderConfig {
    int width = 1280;
    int height = 720;
    int samples = 4;  // MSAA samples of the headless framebuffer (1: off)
    ViewMode view = ViewMode::Surface;
    ParticleColoring particleColor = ParticleColoring::Phase;
    float particleRadius = 0;  // [m], 0: caller decides
    bool drawBubbles = true;
    bool drawContainer = true;
    OrbitCamera::Config camera;
    // The caller frames the scene's bounds (OrbitCamera::frame); readRenderConfig sets it
    // unless the scene gives camera.target or camera.distance (or camera.auto).
    bool autoCamera = false;
    EnvironmentConfig environment;
    WaterConfig water;
    std::string shaderDir;  // empty: search (see ShaderLibrary)
};

// Reads scene["render"] (absent: defaults), calls finish() on the readers it creates.
RenderConfig readRenderConfig(mn::ConfigReader& scene);

}  // namespace mn::render
