// The surface module on the engine: surface.extract and surface.spray as frame systems
// over the "particles" table, doing nothing until a host asks for their output.
#include <doctest/doctest.h>

#include <cmath>

#include "minnaert/engine/Engine.h"
#include "minnaert/surface/SurfaceModule.h"
#include "minnaert/surface/SurfaceSettings.h"

using namespace mn;
using namespace mn::surface;

namespace {
// A 12^3 block of liquid on a lattice of spacing s, moving up at 1 m/s.
void fill(Table& t, float s) {
    const int n = 12;
    t.add(std::size_t(n * n * n));
    auto x = t.column<Vec3f>("position");
    auto v = t.column<Vec3f>("velocity");
    auto ph = t.column<std::uint8_t>("phase");
    std::size_t k = 0;
    for (int c = 0; c < n; ++c)
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a, ++k) {
                x[k] = {(a + 0.5f) * s, (b + 0.5f) * s, (c + 0.5f) * s};
                v[k] = {0, 1, 0};
                ph[k] = 0;
            }
}
}  // namespace

TEST_CASE("SurfaceModule: the mesh comes from the frame system when wanted, at once when not") {
    SerialJobSystem jobs;
    Engine engine(jobs);
    const float s = 0.01f;
    SurfaceConfig c;
    auto& mod = engine.emplaceModule<SurfaceModule>(makeSettings(c, s), std::nullopt);
    engine.build();
    REQUIRE(engine.frameGraph().indexOf("surface.extract") >= 0);
    CHECK(engine.frameGraph().indexOf("surface.spray") < 0);  // no spray configured
    fill(engine.world().table("particles"), s);
    engine.frame(1.0 / 30);  // nobody wants the mesh: nothing extracted
    CHECK(mod.mesh().triangleCount() == 0);
    CHECK(mod.lastExtractMs() == 0);
    mod.setMeshWanted(true);
    engine.step(0.001);  // the state moves on
    engine.frame(1.0 / 30);
    const std::size_t triangles = mod.mesh().triangleCount();
    CHECK(triangles > 100);
    // The mesh of this state is there: asking again does not extract again.
    const double ms = mod.lastExtractMs();
    const Mesh& same = mod.currentMesh(jobs, engine.stepCount());
    CHECK(&same == &mod.mesh());
    CHECK(mod.lastExtractMs() == ms);
    // A cube of 12 spacings: the surface encloses about its volume (12 s)^3.
    double volume = 0;
    const auto& P = same.positions;
    for (std::size_t t = 0; t + 2 < same.indices.size(); t += 3) {
        const Vec3f a = P[same.indices[t]], b = P[same.indices[t + 1]], d = P[same.indices[t + 2]];
        volume += dot(a, cross(b, d)) / 6.0;
    }
    CHECK(std::abs(volume) == doctest::Approx(std::pow(12 * s, 3)).epsilon(0.15));
}

TEST_CASE("SurfaceModule: the spray steps in the frame system once enabled") {
    SerialJobSystem jobs;
    Engine engine(jobs);
    const float s = 0.01f;
    SprayConfig sc;
    sc.enabled = true;
    auto& mod = engine.emplaceModule<SurfaceModule>(makeSettings(SurfaceConfig{}, s),
                                                    makeDiffuseSettings(sc, s, Vec3f{0, -9.81f, 0}));
    engine.build();
    REQUIRE(engine.frameGraph().indexOf("surface.spray") >= 0);
    REQUIRE(mod.spray() != nullptr);
    fill(engine.world().table("particles"), s);
    engine.frame(1.0 / 30);
    CHECK(mod.takeSprayMs() == 0);  // not enabled: no step
    mod.setSprayEnabled(true);
    engine.frame(1.0 / 30);
    CHECK(mod.takeSprayMs() > 0);
    CHECK(mod.takeSprayMs() == 0);  // taken
}
