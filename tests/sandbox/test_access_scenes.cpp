// Every shipped scene's step and frame graphs run with declared access checked
// (minnaert/engine/Access.h): a system touching a column it did not declare
// would throw AccessError naming it.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <minnaert/engine/Access.h>

#include "AppOptions.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#if MN_HAVE_RENDER
#include <minnaert/runtime/RenderPrep.h>
#endif

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;

TEST_CASE("shipped scenes: two frames of every scene's graphs with declared access checked") {
    namespace fs = std::filesystem;
    REQUIRE(access::checking());
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(std::string(MN_SOURCE_DIR) + "/scenes"))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 5);
    for (std::size_t i = 0; i < files.size(); ++i) {
        const fs::path& f = files[i];
        CAPTURE(f.string());
        AppOptions o;
        o.scene = f.string();
        o.noAudio = true;
        Scene scene = loadScene(f.string(), &o);
        scene.run.threads = 2;
        scene.run.output.trace = false;
        // With frames: render.prepare runs checked too; over the scenes, its views read every
        // column it declares.
        SceneRunner runner(scene, {.audio = AudioPipeline::Mode::None, .frames = true});
        CHECK(runner.engine().stepGraph().size() >= 8);
#if MN_HAVE_RENDER
        REQUIRE(runner.frames());
        const runtime::FrameView views[] = {runtime::sceneFrameView(scene),
                                            {render::ViewMode::Both, render::ParticleColoring::Pressure, true},
                                            {render::ViewMode::Both, render::ParticleColoring::Speed, true},
                                            {render::ViewMode::Particles, render::ParticleColoring::Bubble, true}};
#endif
        try {
            for (int k = 0; k < 2; ++k) {
#if MN_HAVE_RENDER
                runner.frames()->request(views[k == 0 ? 0 : 1 + i % 3]);  // the scene's view, then one of the others
#endif
                runner.advanceFrame();
            }
        } catch (const std::exception& e) {
            FAIL(std::string(e.what()));
        }
        CHECK(runner.engine().frameCount() == 2);
    }
}
