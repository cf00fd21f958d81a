#include "minnaert/runtime/Scene.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <minnaert/engine/Config.h>
#if MN_HAVE_SPH
#include <minnaert/sph/SceneConfig.h>
#endif
#if MN_HAVE_RENDER
#include <minnaert/render/RenderConfig.h>
#endif

namespace mn::runtime {

namespace {

#if MN_HAVE_SPH
// Fraction of a block's (or drop's) volume inside the container at rest, by
// sampling the block on a 24^3 grid: what the SPH module's lattice keeps of it.
struct Inside {
    double volume = 0;    // the block's own volume [m^3]
    double fraction = 0;  // inside the container's walls
};

Inside insideContainer(const sph::FluidBlock& b, const sph::ContainerConfig& c) {
    Vec3f lo, hi;
    switch (b.shape) {
        case sph::BlockShape::Box: lo = b.min, hi = b.max; break;
        case sph::BlockShape::Sphere:
            lo = b.center - Vec3f{b.radius, b.radius, b.radius};
            hi = b.center + Vec3f{b.radius, b.radius, b.radius};
            break;
        case sph::BlockShape::Cylinder:
            lo = b.center - Vec3f{b.radius, 0, b.radius};
            hi = b.center + Vec3f{b.radius, b.height, b.radius};
            break;
    }
    auto inBlock = [&](Vec3f p) {
        switch (b.shape) {
            case sph::BlockShape::Box: return true;
            case sph::BlockShape::Sphere: return lengthSquared(p - b.center) <= b.radius * b.radius;
            case sph::BlockShape::Cylinder: {
                const float dx = p.x - b.center.x, dz = p.z - b.center.z;
                return dx * dx + dz * dz <= b.radius * b.radius;
            }
        }
        return true;
    };
    auto inContainer = [&](Vec3f w) {
        const Vec3f p = w - c.position;  // local frame at rest: origin at the floor's centre
        if (p.y < 0) return false;
        if (c.shape == sph::ContainerShape::Box)
            return std::abs(p.x) <= 0.5f * c.size.x && p.y <= c.size.y && std::abs(p.z) <= 0.5f * c.size.z;
        return p.x * p.x + p.z * p.z <= c.radius * c.radius && p.y <= c.height;
    };
    constexpr int n = 24;
    std::size_t inside = 0, total = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const Vec3f p{lo.x + (hi.x - lo.x) * (i + 0.5f) / n, lo.y + (hi.y - lo.y) * (j + 0.5f) / n,
                              lo.z + (hi.z - lo.z) * (k + 0.5f) / n};
                if (!inBlock(p)) continue;
                ++total;
                inside += inContainer(p) ? 1 : 0;
            }
    Inside r;
    const double pi = 3.14159265358979;
    switch (b.shape) {
        case sph::BlockShape::Box: r.volume = double(hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); break;
        case sph::BlockShape::Sphere: r.volume = 4.0 / 3.0 * pi * b.radius * b.radius * b.radius; break;
        case sph::BlockShape::Cylinder: r.volume = pi * b.radius * b.radius * b.height; break;
    }
    r.fraction = total ? double(inside) / double(total) : 0.0;
    return r;
}

// Blocks and drops wholly outside the container are refused (they would make no
// particle); partly outside, a warning says how much is clipped. Returns the
// liquid volume that the lattice will fill [m^3].
double checkBlocks(Scene& s) {
    const sph::SceneConfig& c = s.modules.sph;
    double volume = 0;
    auto check = [&](const sph::FluidBlock& b, const std::string& where) {
        const Inside in = insideContainer(b, c.container);
        if (in.fraction <= 0)
            throw ConfigError(s.path + ": " + where +
                              ": lies entirely outside the container: it would make no particle");
        if (in.fraction < 0.98) {
            std::ostringstream m;
            m.precision(3);
            m << where << ": " << 100 * (1 - in.fraction)
              << " % of it lies outside the container and is left out";
            s.warnings.push_back(m.str());
        }
        return in.volume * in.fraction;
    };
    for (std::size_t i = 0; i < c.fluid.size(); ++i) {
        const double v = check(c.fluid[i], "fluid[" + std::to_string(i) + "]");
        if (c.fluid[i].phase == sph::kLiquid) volume += v;
    }
    for (std::size_t i = 0; i < c.drops.size(); ++i) {
        sph::FluidBlock b;
        b.shape = sph::BlockShape::Sphere;
        b.center = c.drops[i].center;
        b.radius = c.drops[i].radius;
        volume += check(b, "drops[" + std::to_string(i) + "]");
    }
    return volume;
}

// Step counts that cannot fit a frame: refused before the run, not after
// timeStep.maxSubsteps slow steps.
void checkStepCounts(const Scene& s) {
    const sph::TimeStepConfig& t = s.modules.sph.timeStep;
    const double frameDt = s.run.frameDt();
    auto refuse = [&](const char* key, double dt) {
        const double steps = std::ceil(frameDt / dt - 1e-9);
        if (steps <= double(t.maxSubsteps)) return;
        std::ostringstream m;
        m << s.path << ": timeStep." << key << ": a step of at most " << dt << " s needs " << steps
          << " steps per frame of " << frameDt << " s, more than timeStep.maxSubsteps = " << t.maxSubsteps;
        throw ConfigError(m.str());
    };
    if (!t.adaptive) refuse("dt", t.fixedStep);
    refuse("max", t.maxStep);
}
#endif

#if MN_HAVE_RENDER
// The headless frame's framebuffers (multisampled colour + depth, resolved colour)
// must fit: 16384^2 at 16 samples would need 32 GiB and fails as "incomplete".
inline constexpr double kMaxFramebufferBytes = 2.0 * (1ull << 30);
void checkRenderSize(const Scene& s) {
    const render::RenderConfig& r = s.modules.render;
    const double bytes = double(r.width) * r.height * (8.0 * r.samples + 4.0);
    if (bytes > kMaxFramebufferBytes) {
        std::ostringstream m;
        m << s.path << ": render: " << r.width << " x " << r.height << " at " << r.samples
          << " samples needs about " << formatBytes(bytes) << " of framebuffer, over the limit of "
          << formatBytes(kMaxFramebufferBytes) << "; lower render.width/height or render.samples";
        throw ConfigError(m.str());
    }
}
#endif

}  // namespace

Scene loadScene(const std::string& path, const SceneOverrides* options) {
    Scene s;
    s.path = path;
    if (!std::filesystem::exists(path)) throw ConfigError(path + ": no such scene file");
    ConfigReader root = ConfigReader::fromFile(path);
    if (!root.node() || !root.node()->is_object())
        throw ConfigError(path + ": a scene file must hold one JSON object");
    // Sections of modules this binary lacks are set aside (with a note) rather
    // than reported as unknown keys.
    const std::vector<std::string> skipped = sectionsOfMissingModules(*root.node());
    if (!skipped.empty()) {
        nlohmann::json copy = *root.node();
        for (const std::string& key : skipped) {
            copy.erase(key);
            s.ignoredSections.push_back(key);
        }
        root = ConfigReader::fromString(copy.dump(), path);
    }
    s.run = readRunConfig(root, std::filesystem::path(path).stem().string());
    s.modules = readModuleConfigs(root);
    root.finish();

    if (options) {
        const SceneOverrides& o = *options;
        if (o.duration) s.run.duration = *o.duration;
        if (o.threads) s.run.threads = *o.threads;
        if (o.frameRate) {
            // A frame-based interval that followed the scene's frame rate follows the new one.
            if (std::abs(s.run.output.framesEvery - s.run.frameDt()) < 1e-9) s.run.output.framesEvery = 1.0 / *o.frameRate;
            s.run.frameRate = *o.frameRate;
        }
        if (o.framesEvery) s.run.output.framesEvery = *o.framesEvery;
        if (o.snapshotsEvery) s.run.output.snapshotsEvery = *o.snapshotsEvery;
        if (o.outDir) s.run.output.dir = *o.outDir;
        if (o.noAudio) s.run.output.wav = false;
        if (o.noTrace) s.run.output.trace = false;
        if (o.noMp4) s.run.output.mp4 = "off";
#if MN_HAVE_RENDER
        if (o.width) s.modules.render.width = *o.width;
        if (o.height) s.modules.render.height = *o.height;
#endif
    }
    if (s.run.output.dir.empty()) s.run.output.dir = "out/" + s.run.name;

#if MN_HAVE_RENDER
    if (s.run.output.framesEvery > 0) checkRenderSize(s);
#endif
    // Particle budget, before any module allocates.
    s.estimate = estimateParticles(*root.node(), 0.01);
#if MN_HAVE_SPH
    checkStepCounts(s);
    {
        // What the lattice keeps: blocks clipped by the container.
        const double spacing = s.modules.sph.spacing;
        if (s.estimate.spacing > 0)
            s.estimate.boundaryParticles *= (s.estimate.spacing / spacing) * (s.estimate.spacing / spacing);
        s.estimate.spacing = spacing;
        s.estimate.liquidParticles = checkBlocks(s) / (double(spacing) * spacing * spacing);
        s.estimate.bytes = estimateBytes(s.estimate);
    }
#endif
    s.memoryBudget = options && options->memoryLimitMiB ? *options->memoryLimitMiB * 1024.0 * 1024.0
                                                        : defaultMemoryBudget();
    const double n = s.estimate.total();
    if (n > kMaxParticles || s.estimate.bytes > s.memoryBudget) {
        std::ostringstream m;
        m.precision(3);
        m << root.where("spacing") << ": more particles than memory allows: the scene needs about "
          << n << " particles (" << s.estimate.liquidParticles << " liquid, "
          << s.estimate.airParticles << " air, " << s.estimate.boundaryParticles
          << " boundary) at spacing " << s.estimate.spacing << " m, about "
          << formatBytes(s.estimate.bytes) << ", over the budget of " << formatBytes(s.memoryBudget)
          << (options && options->memoryLimitMiB ? " (--memory-limit)"
                                                 : " (half the available memory; --memory-limit sets it)")
          << "; raise 'spacing' or make the fluid blocks, drops and container smaller";
        throw ConfigError(m.str());
    }
    return s;
}

std::string describeScene(const Scene& s) {
    std::ostringstream o;
    o.precision(4);
    o << "scene '" << s.run.name << "' (" << s.path << ")";
    if (!s.run.description.empty()) o << ": " << s.run.description;
    o << "\n  duration " << s.run.duration << " s at " << s.run.frameRate << " frames/s, threads "
      << (s.run.threads == 0 ? std::string("all") : std::to_string(s.run.threads))
      << "\n  about " << double(std::int64_t(s.estimate.total())) << " particles ("
      << std::int64_t(s.estimate.liquidParticles) << " liquid, " << std::int64_t(s.estimate.airParticles)
      << " air, " << std::int64_t(s.estimate.boundaryParticles) << " boundary), ~"
      << formatBytes(s.estimate.bytes) << "\n  modules:";
    for (const std::string& m : builtModules()) o << ' ' << m;
    for (const std::string& w : s.warnings) o << "\n  warning: " << w;
    return o.str();
}

}  // namespace mn::runtime
