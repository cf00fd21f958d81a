#pragma once
// Pictures of a running scene through the render module: the headless
// context (SDL offscreen + Mesa) for PNG frames, and drawing into a window.
// Builds the render module's FrameInput from the runner's data each frame.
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
    // Called after every frame of the run: steps what the pictures carry from frame to frame
    // (the diffuse spray), so it follows the liquid between the saved pictures.
    virtual void advance(SceneRunner& runner) = 0;
    // Diffuse spray, foam and bubble particles alive (surface.spray).
    virtual std::size_t diffuseParticles() const = 0;
    // Per-frame cost of the frames so far, by stage: surface (and its stages), spray (its steps
    // since the last picture), build (the
    // rest of the frame's input), render, capture (pixels read back), png.
    virtual const FrameCost& cost() const = 0;
};

}  // namespace mn::app
