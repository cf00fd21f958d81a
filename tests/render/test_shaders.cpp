// Shaders: every program compiles and links; driver errors name file and line.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <doctest/doctest.h>

#include "RenderTestScene.h"

using namespace mn;
using namespace mn::render;

namespace {
const std::string kTestShaders = std::string(MN_SOURCE_DIR) + "/tests/render/data/shaders";
const char* kPrograms[][2] = {{"sky.vert", "sky.frag"},
                              {"surface.vert", "surface.frag"},
                              {"surface.vert", "depth.frag"},
                              {"bubble.vert", "bubble.frag"},
                              {"particles.vert", "particles.frag"},
                              {"container.vert", "container.frag"},
                              {"spray.vert", "spray.frag"}};
}  // namespace

TEST_CASE("shader log translation: Mesa, NVIDIA and other formats map to file:line") {
    ShaderSource src;
    src.files = {"shaders/a.frag", "shaders/common.glsl"};
    const std::string mesa = ShaderProgram::translateLog("0:12(5): error: `x' undeclared\n1:3(1): error: bad\n", src);
    CHECK(mesa.find("shaders/a.frag:12:5: error: `x' undeclared") != std::string::npos);
    CHECK(mesa.find("shaders/common.glsl:3:1: error: bad") != std::string::npos);
    const std::string nv = ShaderProgram::translateLog("1(7) : error C1008: undefined variable", src);
    CHECK(nv.find("shaders/common.glsl:7: error C1008") != std::string::npos);
    const std::string amd = ShaderProgram::translateLog("ERROR: 0:9: 'x' : undeclared identifier", src);
    CHECK(amd.find("shaders/a.frag:9: ERROR: 'x'") != std::string::npos);
    // Unknown line formats are kept, prefixed with the main file.
    const std::string other = ShaderProgram::translateLog("something odd", src);
    CHECK(other.find("shaders/a.frag: something odd") != std::string::npos);
}

TEST_CASE("shader library: finds every shader, expands includes, embedded copies match the files") {
    ShaderLibrary files;
    ShaderLibrary embedded(ShaderLibrary::kEmbedded);
    for (const auto& program : kPrograms)
        for (const char* name : program) {
            CAPTURE(name);
            CHECK(files.locate(name).find(name) != std::string::npos);
            CHECK(embedded.locate(name) == std::string("<embedded>/") + name);
            const ShaderSource a = files.load(name), b = embedded.load(name);
            CHECK(a.text == b.text);  // the build re-embeds edited shaders
            CHECK(a.text.rfind("#version", 0) == 0);
            CHECK(a.text.find("#include") == std::string::npos);
        }
    const ShaderSource s = files.load("surface.frag");
    REQUIRE(s.files.size() == 2);
    CHECK(s.files[1].find("common.glsl") != std::string::npos);
    CHECK_THROWS_WITH_AS(files.load("nonexistent.frag"), doctest::Contains("nonexistent.frag"), RenderError);
    ShaderLibrary dir(kTestShaders);
    CHECK_THROWS_WITH_AS(dir.load("surface.frag"), doctest::Contains("surface.frag"), RenderError);
}

TEST_CASE("shaders: every program of shaders/ compiles and links (files and embedded copies)") {
    test::sharedContext(64, 64);
    for (const ShaderLibrary& lib : {ShaderLibrary(), ShaderLibrary(ShaderLibrary::kEmbedded)})
        for (const auto& program : kPrograms) {
            CAPTURE(program[1]);
            ShaderProgram p;
            CHECK_NOTHROW(p = ShaderProgram(lib, program[0], program[1]));
            CHECK(p.valid());
        }
    RenderConfig config;
    config.environment.size = 16;
    CHECK_NOTHROW(Renderer{config});
}

TEST_CASE("shaders: a broken shader's error names its file and line") {
    test::sharedContext(64, 64);
    ShaderLibrary lib(kTestShaders);
    try {
        ShaderProgram p(lib, "ok.vert", "broken.frag");
        FAIL("broken.frag compiled");
    } catch (const ShaderError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.find("broken.frag:6:") != std::string::npos);
        CHECK(what.find("undeclaredThing") != std::string::npos);
    }
    try {
        ShaderProgram p(lib, "ok.vert", "broken_include.frag");
        FAIL("broken_include.frag compiled");
    } catch (const ShaderError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.find("broken_part.glsl:4:") != std::string::npos);
    }
    // A broken shader dir fails the Renderer the same way, not with a crash.
    RenderConfig config;
    config.shaderDir = kTestShaders;
    CHECK_THROWS_AS(Renderer{config}, RenderError);
}
