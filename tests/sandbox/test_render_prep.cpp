// The frame system render.prepare (runtime RenderPrepModule): registered only when frames are
// asked for, its picture is the state's (the particles, the bubbles, the container), and the
// picture it builds in the frame graph equals the one prepared on the host's thread.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#if MN_HAVE_RENDER && MN_HAVE_SPH
#include <minnaert/runtime/RenderPrep.h>
#include <minnaert/sph/Simulation.h>

using namespace mn;
using namespace mn::runtime;

namespace {
Scene smallScene() {
    SceneOverrides o;
    o.noAudio = true;
    o.noTrace = true;
    Scene s = loadScene(std::string(MN_SOURCE_DIR) + "/scenes/drop_into_pool.json", &o);
    s.run.threads = 2;
    return s;
}
bool finite(Vec3f v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

TEST_CASE("render.prepare is in the frame graph only with frames and its picture is the state's in or out of the graph") {
    const Scene scene = smallScene();
    {
        SceneRunner plain(scene, AudioPipeline::Mode::None);
        CHECK(plain.frames() == nullptr);
        CHECK(plain.engine().frameGraph().toText().find("render.prepare") == std::string::npos);
    }
    SceneRunner runner(scene, {.audio = AudioPipeline::Mode::None, .frames = true});
    REQUIRE(runner.frames() != nullptr);
    CHECK(runner.engine().frameGraph().toText().find("render.prepare") != std::string::npos);
    RenderPrepModule& prep = *runner.frames();
    const FrameView both{render::ViewMode::Both, render::ParticleColoring::Phase, true};
    prep.request(both);
    // Past the drop's impact (about 0.15 s): bubbles and a splash.
    while (runner.time() < 0.3 - 1e-9) runner.advanceFrame();

    const render::FrameInput& in = prep.frame(runner.jobs(), runner.engine().stepCount(), both);
    CHECK_FALSE(prep.lastFramePreparedNow());  // the frame system's picture
    const sph::ParticleView v = runner.simulation()->view();
    REQUIRE(in.particles.positions.size() == runner.particleCount());
    REQUIRE(in.particles.colors.size() == v.count);
    std::size_t same = 0, bad = 0;
    for (std::size_t i = 0; i < v.count; ++i) {
        same += in.particles.positions[i] == v.position[i] ? 1 : 0;
        bad += finite(in.particles.positions[i]) ? 0 : 1;
    }
    CHECK(same == v.count);
    CHECK(bad == 0);
    CHECK(in.particles.radius > 0);
    CHECK(prep.triangles() > 0);
    CHECK(in.surface.indices.size() == 3 * prep.triangles());
    CHECK(in.bubbles.centers.size() == in.bubbles.radii.size());
    CHECK(in.bubbles.centers.size() >= runner.bubbleCount() + runner.subgridBubbleCount());
    CHECK(in.container.shape == render::ContainerShape::Cylinder);
    CHECK(std::isfinite(in.container.transform.sum()));

    // The same state and view prepared on this thread: the same picture.
    const std::vector<Vec3f> positions(in.particles.positions.begin(), in.particles.positions.end());
    const std::vector<Vec3f> colors(in.particles.colors.begin(), in.particles.colors.end());
    const std::vector<float> radii(in.bubbles.radii.begin(), in.bubbles.radii.end());
    const std::size_t triangles = prep.triangles();
    const FrameView speed{render::ViewMode::Particles, render::ParticleColoring::Speed, false};
    const render::FrameInput& other = prep.frame(runner.jobs(), runner.engine().stepCount(), speed);
    CHECK(prep.lastFramePreparedNow());
    CHECK(other.surface.empty());
    CHECK(other.bubbles.centers.empty());
    const render::FrameInput& again = prep.frame(runner.jobs(), runner.engine().stepCount(), both);
    CHECK(prep.lastFramePreparedNow());
    CHECK(std::equal(positions.begin(), positions.end(), again.particles.positions.begin(),
                     again.particles.positions.end()));
    CHECK(std::equal(colors.begin(), colors.end(), again.particles.colors.begin(), again.particles.colors.end()));
    CHECK(std::equal(radii.begin(), radii.end(), again.bubbles.radii.begin(), again.bubbles.radii.end()));
    CHECK(prep.triangles() == triangles);

    // A frame that asks for no picture builds none: the next one is prepared on request.
    prep.request(both, false);
    runner.advanceFrame();
    prep.frame(runner.jobs(), runner.engine().stepCount(), both);
    CHECK(prep.lastFramePreparedNow());
}
#endif
