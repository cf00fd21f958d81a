#pragma once
// Draws the liquid the way the thesis does (3.3):
//   1. sky: the environment cube map behind everything;
//   2. container back faces (transparent) and, in debug views, the particles
//      as point sprites;
//   3. bubble pass: bubble spheres (instanced ray-cast impostors) into an
//      offscreen texture, alpha = 1 where a bubble is, with its own depth;
//   4'. the far side of the liquid (depth only), for its thickness;
//   4. liquid surface: Schlick's Fresnel mix (3.23-3.25) of cube-map
//      reflection and refraction; the refracted colour is replaced by the
//      bubble texture where alpha marks a bubble behind the surface, except
//      where the ray totally internally reflects (3.3.3), which keeps bubbles
//      and surface consistent;
//   5. spray and foam: white point sprites, blended, depth-tested, no depth write;
//   6. container front faces and edges (transparent glass).
// Needs a current OpenGL 3.3 core context (GlContext.h) for its whole life.
// Not thread safe: call from the thread whose context is current.
#include <memory>

#include "minnaert/render/FrameInput.h"
#include "minnaert/render/GlContext.h"
#include "minnaert/render/OrbitCamera.h"
#include "minnaert/render/RenderConfig.h"

namespace mn::render {

struct RenderStats {
    std::size_t triangles = 0;
    std::size_t bubbles = 0;
    std::size_t particles = 0;
    std::size_t spray = 0;
    double uploadMs = 0;  // CPU time spent copying the frame's data to GL buffers
    double submitMs = 0;  // CPU time issuing the draw calls (not GPU time)
};

class Renderer {
public:
    // Compiles the shaders (ShaderError with file:line) and builds the cube map.
    explicit Renderer(const RenderConfig& config);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void render(const RenderTarget& target, const OrbitCamera& camera, const FrameInput& frame);
    // Recompiles the shaders from disk; on error throws and keeps the old ones.
    void reloadShaders();
    void setViewMode(ViewMode mode) { config_.view = mode; }
    const RenderConfig& config() const { return config_; }
    const RenderStats& stats() const { return stats_; }

private:
    struct Gpu;
    RenderConfig config_;
    std::unique_ptr<Gpu> gpu_;
    RenderStats stats_;
};

}  // namespace mn::render
