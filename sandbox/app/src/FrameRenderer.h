#pragma once
// Pictures of a running scene through the render module: the headless
// context (SDL offscreen + Mesa) for PNG frames, and drawing into a window.
// The picture's CPU side comes from the runtime's frame system render.prepare
// (FrameBuilder); this draws it, reads it back and writes the PNG on the GL thread.
#include <memory>
#include <string>

#include "FrameCost.h"

namespace mn::runtime {
class SceneRunner;
struct Scene;
}  // namespace mn::runtime

namespace mn::app {

using runtime::Scene;
using runtime::SceneRunner;


class FrameRenderer {
public:
    virtual ~FrameRenderer() = default;
    // A headless renderer, or null (with *why) when there is no render module
    // or no OpenGL context.
    static std::unique_ptr<FrameRenderer> createHeadless(const Scene& scene, std::string* why);
    // Renders the runner's current state and writes a PNG (throws OutputError).
    virtual void renderAndSave(SceneRunner& runner, const std::string& pngPath) = 0;
    // Called before every frame of the run (SceneRunner::advanceFrame): whether that frame's
    // render.prepare builds a picture (one renderAndSave draws after it).
    virtual void beforeFrame(SceneRunner& runner, bool picture) = 0;
    // Diffuse spray, foam and bubble particles alive (surface.spray).
    virtual std::size_t diffuseParticles() const = 0;
    // Per-frame cost of the frames so far, by stage: surface (and its stages), spray (its steps
    // since the last picture), build (render.prepare: the rest of the frame's input), render,
    // capture (pixels read back), png.
    virtual const FrameCost& cost() const = 0;
};

}  // namespace mn::app
