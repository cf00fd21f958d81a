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
    for (const fs::path& f : files) {
        CAPTURE(f.string());
        AppOptions o;
        o.scene = f.string();
        o.noAudio = true;
        Scene scene = loadScene(f.string(), &o);
        scene.run.threads = 2;
        scene.run.output.trace = false;
        SceneRunner runner(scene, AudioPipeline::Mode::None);
        CHECK(runner.engine().stepGraph().size() >= 8);
        try {
            for (int k = 0; k < 2; ++k) runner.advanceFrame();
        } catch (const std::exception& e) {
            FAIL(e.what());
        }
        CHECK(runner.engine().frameCount() == 2);
    }
}
