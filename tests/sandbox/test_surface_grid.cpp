// A scene's surface as the app extracts it (the frame system's field read through the sph
// module's neighbour grid, "sph.grid") against the extractor's own binning of the same
// particles: the same mesh up to the order of the field's sums, frame by frame, through a
// drop's impact (particles moving, air made and leaving).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "AppOptions.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#include <minnaert/sph/Simulation.h>
#include <minnaert/surface/SurfaceExtractor.h>
#include <minnaert/surface/SurfaceModule.h>

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;

#if MN_HAVE_SURFACE && MN_HAVE_SPH
TEST_CASE("drop_into_pool's mesh through the step's grid equals the binned mesh within 1e-6, frame by frame") {
    AppOptions o;
    o.scene = std::string(MN_SOURCE_DIR) + "/scenes/drop_into_pool.json";
    o.noAudio = true;
    Scene scene = loadScene(o.scene, &o);
    scene.run.threads = 2;
    scene.run.output.trace = false;
    // The drop starts just above the water, so that it hits within the first frames.
    REQUIRE(scene.modules.sph.drops.size() == 1);
    scene.modules.sph.drops[0].center.y = 0.24f;
    scene.modules.sph.drops[0].velocity = {0, -1.5f, 0};
    scene.modules.sph.drops[0].time = 0;
    SceneRunner runner(scene, AudioPipeline::Mode::None);
    REQUIRE(runner.surface() != nullptr);
    surface::SurfaceModule& mod = *runner.surface();
    surface::SurfaceExtractor reference(surface::makeSettings(scene.modules.surface, scene.modules.sph.spacing));
    int frames = 0, viaGrid = 0;
    double worst = 0;
    float motion = 0;
    while (runner.time() < 0.6 - 1e-9) {
        runner.advanceFrame();
        ++frames;
        const surface::Mesh& mesh = mod.currentMesh(runner.jobs(), runner.engine().stepCount());
        viaGrid += mod.extractor().stats().usedGrid;
        motion = std::max(motion, mod.extractor().stats().gridMotion);
        const sph::ParticleView v = runner.simulation()->view();
        std::vector<std::uint8_t> liquid(v.count);
        for (std::size_t i = 0; i < v.count; ++i) liquid[i] = v.phase[i] == sph::kLiquid ? 1 : 0;
        surface::Particles p;  // no grid: the extractor bins
        p.positions = {v.position, v.count};
        p.liquid = liquid;
        p.smoothingScale = mod.smoothingScale();
        surface::Mesh binned;
        reference.extract(runner.jobs(), p, binned);
        CAPTURE(frames);
        REQUIRE(binned.indices == mesh.indices);
        REQUIRE(binned.positions.size() == mesh.positions.size());
        double extent = 0, diff = 0;
        for (const Vec3f& x : binned.positions) extent = std::max(extent, double(length(x)));
        for (std::size_t k = 0; k < mesh.positions.size(); ++k)
            diff = std::max(diff, double(length(mesh.positions[k] - binned.positions[k])));
        worst = std::max(worst, diff / extent);
    }
    MESSAGE(frames << " frames, " << viaGrid << " read the step's grid (the others had rows added or removed "
                   "after it), largest motion since the grid's build " << motion * 1e3 << " mm; largest vertex "
                   "difference " << worst << " of the extent");
    CHECK(worst < 1e-6);
    CHECK(viaGrid > 0);
}
#endif
