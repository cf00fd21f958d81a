#include "minnaert/bubbles/BubblesConfig.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "minnaert/engine/Config.h"

namespace mn::bubbles {

void applySpacing(BubblesConfig& c, float spacing) {
    const float v = spacing * spacing * spacing;
    c.cluster.airParticleVolume = v;
    c.cluster.cellSize = 2.0f * spacing;
    c.subgrid.liquidParticleVolume = v;
    c.tracker.particleRadius = float(std::cbrt(3.0 * v / (4.0 * std::numbers::pi)));
}

void applyGravity(BubblesConfig& c, Vec3f g) {
    int axis = 1;
    for (int a = 0; a < 3; ++a)
        if (std::abs(g[a]) > std::abs(g[axis])) axis = a;
    c.cluster.upAxis = axis;
    c.subgrid.upAxis = axis;
    const float gm = length(g);
    if (gm > 0) {
        c.subgrid.medium.gravity = gm;
        c.acoustics.medium.gravity = gm;
    }
}

BubblesConfig readBubblesConfig(ConfigReader& scene) {
    BubblesConfig c;
    const float spacing = float(scene.number("spacing", 0.02, {.min = 1e-5, .max = 1.0}));
    const Vec3f gravity = scene.vec3("gravity", Vec3f{0, -9.81f, 0}, {.min = -1e3, .max = 1e3});
    applySpacing(c, spacing);
    c.acoustics = acoustics::readAcousticsConfig(scene);
    c.subgrid.medium = c.acoustics.medium;
    applyGravity(c, gravity);
    if (gravity[c.cluster.upAxis] > 0)
        scene.fail("gravity", "the bubbles module needs gravity pointing down a coordinate axis (negative component)");

    ConfigReader r = scene.object("bubbles");
    c.enabled = r.boolean("enabled", c.enabled);
    const std::string criterion = r.choice("criterion", "enclosed", {"enclosed", "pressure", "all"});
    c.cluster.criterion = criterion == "enclosed"   ? TrappedCriterion::Enclosed
                          : criterion == "pressure" ? TrappedCriterion::Pressure
                                                    : TrappedCriterion::All;
    c.cluster.minParticles = r.integer("minParticles", c.cluster.minParticles, {.min = 1, .max = 1e9});
    c.cluster.minCoverage = float(r.number("minCoverage", c.cluster.minCoverage, {.min = 0, .max = 1}));
    c.cluster.minEnclosure = float(r.number("minEnclosure", c.cluster.minEnclosure, {.min = 0, .max = 1}));
    c.cluster.keepCoverage = float(r.number("keepCoverage", std::min(c.cluster.keepCoverage, c.cluster.minCoverage),
                                            {.min = 0, .max = c.cluster.minCoverage}));
    c.cluster.keepEnclosure = float(r.number("keepEnclosure", std::min(c.cluster.keepEnclosure, c.cluster.minEnclosure),
                                             {.min = 0, .max = c.cluster.minEnclosure}));
    c.cluster.pressureThreshold = float(r.number("pressureThreshold", c.cluster.pressureThreshold, {.min = -1e9, .max = 1e9}));
    c.cluster.cellSize = float(r.number("cellSize", c.cluster.cellSize, {.min = 0, .max = 10, .exclusiveMin = true}));
    const std::string radius = r.choice("radius", "volume", {"volume", "farthest"});
    c.tracker.radiusRule = radius == "volume" ? RadiusRule::Volume : RadiusRule::Farthest;
    c.tracker.popSurfaceDepth = float(r.number("popSurfaceDepth", c.tracker.popSurfaceDepth, {.min = 0, .max = 100}));

    ConfigReader s = r.object("subgrid");
    SubgridConfig& g = c.subgrid;
    g.enabled = s.boolean("enabled", g.enabled);
    g.drops = s.boolean("drops", g.drops);
    g.splashes = s.boolean("splashes", g.splashes);
    g.maxDropParticles = s.integer("maxDropParticles", g.maxDropParticles, {.min = 1, .max = 1e9});
    g.regularRadius = s.number("regularRadius", g.regularRadius, {.min = 0, .max = 0.1, .exclusiveMin = true});
    g.regularSpread = s.number("regularSpread", g.regularSpread, {.min = 0, .max = 3});
    g.irregularMeanCount = s.number("irregularMeanCount", g.irregularMeanCount, {.min = 0, .max = 1e4});
    g.splashSpeed = s.number("splashSpeed", g.splashSpeed, {.min = 0, .max = 100});
    g.splashRate = s.number("splashRate", g.splashRate, {.min = 0, .max = 1e12});
    g.minRadius = s.number("minRadius", g.minRadius, {.min = 0, .max = 0.1, .exclusiveMin = true});
    g.hinzeRadius = s.number("hinzeRadius", g.hinzeRadius, {.min = 0, .max = 0.1, .exclusiveMin = true});
    g.maxRadius = s.number("maxRadius", g.maxRadius, {.min = 0, .max = 0.1, .exclusiveMin = true});
    if (!(g.minRadius < g.hinzeRadius && g.hinzeRadius < g.maxRadius))
        s.fail("hinzeRadius", "need minRadius < hinzeRadius < maxRadius");
    g.smallSlope = s.number("smallSlope", g.smallSlope, {.min = 0, .max = 10});
    g.largeSlope = s.number("largeSlope", g.largeSlope, {.min = 0, .max = 10});
    g.maxBubbles = s.integer("maxBubbles", g.maxBubbles, {.min = 0, .max = 1e7});
    g.maxLifetime = s.number("maxLifetime", g.maxLifetime, {.min = 0, .max = 1e6, .exclusiveMin = true});
    g.seed = std::uint32_t(s.integer("seed", int(g.seed), {.min = 0, .max = 2147483647}));
    s.finish();

    ConfigReader x = r.object("excitation");
    ExcitationConfig& ex = c.excitation;
    ex.created = float(x.number("created", ex.created, {.min = 0, .max = 100}));
    ex.split = float(x.number("split", ex.split, {.min = 0, .max = 100}));
    ex.merged = float(x.number("merged", ex.merged, {.min = 0, .max = 100}));
    ex.popped = float(x.number("popped", ex.popped, {.min = 0, .max = 100}));
    ex.submergedOnly = x.boolean("submergedOnly", ex.submergedOnly);
    ex.retrigger = x.number("retrigger", ex.retrigger, {.min = 0, .max = 1e3});
    x.finish();
    r.finish();
    // cross-field checks with the classes' own messages
    BubbleClusterer check1(c.cluster);
    SubgridBubbles check2(c.subgrid);
    BubbleTracker check3(c.tracker);
    return c;
}

}  // namespace mn::bubbles
