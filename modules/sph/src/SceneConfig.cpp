#include "minnaert/sph/SceneConfig.h"

#include <cmath>
#include <numbers>

namespace mn::sph {

namespace {

TimeStepConfig readTimeStep(ConfigReader r) {
    TimeStepConfig t;
    t.adaptive = r.choice("mode", "adaptive", {"adaptive", "fixed"}) == "adaptive";
    // At least 0.01 (1/40 of the defaults): below it no frame ends in reasonable time.
    t.cfl = float(r.number("cfl", t.cfl, {.min = 0.01, .max = 1}));
    t.forceFactor = float(r.number("forceFactor", t.forceFactor, {.min = 0.01, .max = 1}));
    t.gravityFactor = float(r.number("gravityFactor", t.gravityFactor, {.min = 0, .max = 10}));
    t.viscosityFactor = float(r.number("viscosityFactor", t.viscosityFactor, {.min = 0.01, .max = 1}));
    t.minStep = float(r.number("min", t.minStep, {.min = 1e-9, .max = 1}));
    t.maxStep = float(r.number("max", t.maxStep, {.min = 1e-9, .max = 1}));
    t.fixedStep = float(r.number("dt", t.fixedStep, {.min = 1e-9, .max = 1}));
    t.trustFixed = r.boolean("trustFixed", t.trustFixed);
    t.maxSubsteps = r.integer("maxSubsteps", t.maxSubsteps, {.min = 1, .max = 1e8});
    if (t.minStep > t.maxStep) r.fail("min", "must not exceed timeStep.max");
    r.finish();
    return t;
}

SolverConfig readSolver(ConfigReader r) {
    SolverConfig s;
    s.method = r.choice("method", s.method, pressureSolverNames());
    s.tolerance = float(r.number("tolerance", s.tolerance, {.min = 1e-6, .max = 0.5}));
    s.divergenceTolerance =
        float(r.number("divergenceTolerance", s.divergenceTolerance, {.min = 1e-6, .max = 1000}));
    s.maxErrorFactor = float(r.number("maxErrorFactor", s.maxErrorFactor, {.min = 1, .max = 1e6}));
    s.maxErrorRelative = float(r.number("maxErrorRelative", s.maxErrorRelative, {.min = 0, .max = 1e6}));
    s.minIterations = r.integer("minIterations", s.minIterations, {.min = 0, .max = 1000});
    s.maxIterations = r.integer("maxIterations", s.maxIterations, {.min = 1, .max = 10000});
    s.relaxation = float(r.number("relaxation", s.relaxation, {.min = 0.05, .max = 1.0}));
    s.chebyshevRho = float(r.number("chebyshevRho", s.chebyshevRho, {.min = 0.0, .max = 0.999}));
    s.divergenceSolve = r.boolean("divergenceSolve", s.divergenceSolve);
    s.warmStart = r.boolean("warmStart", s.warmStart);
    s.warmStartScale = float(r.number("warmStartScale", s.warmStartScale, {.min = 0.0, .max = 1.0}));
    s.wallPressure = r.boolean("wallPressure", s.wallPressure);
    s.gradientCorrection = r.boolean("gradientCorrection", s.gradientCorrection);
    s.gradientSmoothing = r.boolean("gradientSmoothing", s.gradientSmoothing);
    s.speedOfSound = float(r.number("speedOfSound", s.speedOfSound, {.min = 0, .max = 1e4}));
    s.taitExponent = float(r.number("taitExponent", s.taitExponent, {.min = 1, .max = 10}));
    s.clampNegativePressure = r.boolean("clampNegativePressure", s.clampNegativePressure);
    s.densityEstimate =
        r.choice("densityEstimate", "mass", {"mass", "number"}) == "number" ? DensityEstimate::Number
                                                                            : DensityEstimate::Mass;
    s.supportFactor = float(r.number("supportFactor", s.supportFactor, {.min = 1.2, .max = 4}));
    s.reorderInterval = r.integer("reorderInterval", s.reorderInterval, {.min = 0, .max = 1e6});
    if (s.minIterations > s.maxIterations) r.fail("minIterations", "must not exceed maxIterations");
    if (s.gradientCorrection && s.method != "dfsph")
        r.fail("gradientCorrection", "is a DFSPH option (method \"dfsph\"), not for \"" + s.method + "\"");
    r.finish();
    return s;
}

ContainerConfig readContainer(ConfigReader r) {
    ContainerConfig c;
    c.shape = r.choice("shape", "box", {"box", "cylinder"}) == "cylinder" ? ContainerShape::Cylinder
                                                                          : ContainerShape::Box;
    const Range len{.min = 0, .max = 1e3, .exclusiveMin = true};
    if (c.shape == ContainerShape::Box) {
        c.size = r.vec3("size", c.size, len);
    } else {
        c.radius = float(r.number("radius", c.radius, len));
        c.height = float(r.number("height", c.height, len));
    }
    c.position = r.vec3("position", c.position, {.min = -1e4, .max = 1e4});
    c.closed = r.boolean("closed", c.closed);
    c.boundaryViscosity = float(r.number("boundaryViscosity", c.boundaryViscosity, {.min = 0, .max = 1e3}));
    c.layers = r.integer("layers", c.layers, {.min = 0, .max = 6});
    ConfigReader m = r.object("motion");
    c.motion.translationAmplitude = m.vec3("translation", {}, {.min = -100, .max = 100});
    c.motion.translationFrequency = float(m.number("frequency", 0, {.min = 0, .max = 1000}));
    c.motion.rotationAxis = m.vec3("rotationAxis", {0, 0, 1}, {.min = -1e3, .max = 1e3});
    c.motion.rotationAmplitude = float(m.number("rotationAmplitude", 0, {.min = -3.2, .max = 3.2}));
    c.motion.rotationFrequency = float(m.number("rotationFrequency", 0, {.min = 0, .max = 1000}));
    c.motion.startTime = float(m.number("start", 0, {.min = 0, .max = 1e6}));
    if (c.motion.rotationAmplitude != 0 && lengthSquared(c.motion.rotationAxis) == 0)
        m.fail("rotationAxis", "must not be zero");
    m.finish();
    r.finish();
    return c;
}

FluidBlock readBlock(ConfigReader& r) {
    FluidBlock b;
    const std::string shape = r.choice("shape", "box", {"box", "sphere", "cylinder"});
    const Range pos{.min = -1e4, .max = 1e4};
    const Range len{.min = 0, .max = 1e3, .exclusiveMin = true};
    if (shape == "box") {
        b.shape = BlockShape::Box;
        b.min = r.requiredVec3("min", pos);
        b.max = r.requiredVec3("max", pos);
        if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
            r.fail("max", "must be greater than min in x, y and z");
    } else if (shape == "sphere") {
        b.shape = BlockShape::Sphere;
        b.center = r.requiredVec3("center", pos);
        b.radius = float(r.requiredNumber("radius", len));
    } else {
        b.shape = BlockShape::Cylinder;
        b.center = r.requiredVec3("center", pos);
        b.radius = float(r.requiredNumber("radius", len));
        b.height = float(r.requiredNumber("height", len));
    }
    b.velocity = r.vec3("velocity", {}, {.min = -1e3, .max = 1e3});
    r.finish();
    return b;
}

}  // namespace

SceneConfig readSphConfig(ConfigReader& scene) {
    SceneConfig c;
    c.spacing = float(scene.number("spacing", c.spacing, {.min = 1e-4, .max = 1.0}));
    c.gravity = scene.vec3("gravity", c.gravity, {.min = -1e3, .max = 1e3});
    c.kernel = kernelFromName(scene.choice("kernel", "mueller", {"mueller", "cubic"}));
    c.solver = readSolver(scene.object("solver"));
    c.timeStep = readTimeStep(scene.object("timeStep"));
    c.container = readContainer(scene.object("container"));
    for (ConfigReader& b : scene.objects("fluid")) c.fluid.push_back(readBlock(b));
    for (ConfigReader& d : scene.objects("drops")) {
        Drop drop;
        drop.center = d.requiredVec3("center", {.min = -1e4, .max = 1e4});
        drop.radius = float(d.requiredNumber("radius", {.min = 0, .max = 1e3, .exclusiveMin = true}));
        drop.velocity = d.vec3("velocity", {}, {.min = -1e3, .max = 1e3});
        drop.time = d.number("time", 0, {.min = 0, .max = 1e6});
        d.finish();
        c.drops.push_back(drop);
    }
    ConfigReader liquid = scene.object("liquid");
    PhaseParams& L = c.phases[kLiquid];
    L.restDensity = float(liquid.number("restDensity", 998.2, {.min = 1, .max = 1e5}));
    L.particleMass = float(liquid.number("particleMass", 0, {.min = 0, .max = 1e6}));
    L.viscosity = float(liquid.number("viscosity", 1.0e-3, {.min = 0, .max = 1e4}));
    L.stiffness = float(liquid.number("stiffness", 0, {.min = 0, .max = 1e10}));
    const double xsph = liquid.number("xsph", 0.05, {.min = 0, .max = 1});
    const double sigma = liquid.number("surfaceTension", 0, {.min = 0, .max = 100});
    liquid.finish();
    c.forces.push_back({"gravity", {}});
    ForceSpec visc{"viscosity", {}};
    visc.parameters.numbers["boundaryViscosity"] = c.container.boundaryViscosity;
    c.forces.push_back(visc);
    if (xsph > 0) {
        ForceSpec x{"xsph", {}};
        x.parameters.numbers["coefficient"] = xsph;
        c.forces.push_back(x);
    }
    if (sigma > 0) {  // the free surface's own tension, without air (SurfaceTension_Thesis.h)
        ForceSpec st{"surfaceTension", {}};
        st.parameters.numbers["surfaceTension"] = sigma;
        st.parameters.numbers["withoutAir"] = 1;
        st.parameters.numbers["curvature"] = 1;   // the divergence of the unit normal (CSF)
        st.parameters.numbers["wallColour"] = 1;  // walls read as liquid
        c.forces.push_back(st);
    }
    return c;
}

std::vector<Vec3f> blockPoints(const FluidBlock& b, float s, const Container& container) {
    std::vector<Vec3f> pts;
    if (b.shape == BlockShape::Cylinder) {
        // Rings (discPoints) on rows (k + 1/2) s above the base, which continue a cylinder
        // container's boundary layers when the block fills it.
        const int rows = int(std::floor(b.height / s + 1e-3f));
        std::vector<Vec3f> disc;
        for (int j = 0; j < rows; ++j) {
            disc.clear();
            discPoints(b.radius, s, (float(j) + 0.5f) * s, j, disc);
            for (const Vec3f& d : disc) {
                const Vec3f p = b.center + d;
                if (!container.insideLocal(container.transform().applyInverse(p), 0.5f * s - 1e-4f * s)) continue;
                pts.push_back(p);
            }
        }
        return pts;
    }
    Vec3f lo, hi;
    if (b.shape == BlockShape::Box) {
        lo = b.min;
        hi = b.max;
    } else if (b.shape == BlockShape::Sphere) {
        lo = b.center - Vec3f{b.radius, b.radius, b.radius};
        hi = b.center + Vec3f{b.radius, b.radius, b.radius};
    } else {
        lo = b.center - Vec3f{b.radius, 0, b.radius};
        hi = b.center + Vec3f{b.radius, b.height, b.radius};
    }
    const int nx = int(std::floor((hi.x - lo.x) / s + 1e-3f));
    const int ny = int(std::floor((hi.y - lo.y) / s + 1e-3f));
    const int nz = int(std::floor((hi.z - lo.z) / s + 1e-3f));
    if (double(nx) * ny * nz > 5e7) throw std::invalid_argument("sph: a fluid block would hold more than 5e7 particles");
    // Centre the lattice in the block.
    const Vec3f start = lo + Vec3f{(hi.x - lo.x - float(nx - 1) * s) * 0.5f, (hi.y - lo.y - float(ny - 1) * s) * 0.5f,
                                   (hi.z - lo.z - float(nz - 1) * s) * 0.5f};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3f p = start + Vec3f{float(i), float(j), float(k)} * s;
                if (b.shape == BlockShape::Sphere && lengthSquared(p - b.center) > b.radius * b.radius) continue;
                if (b.shape == BlockShape::Cylinder) {
                    const float dx = p.x - b.center.x, dz = p.z - b.center.z;
                    if (dx * dx + dz * dz > b.radius * b.radius) continue;
                }
                if (!container.insideLocal(container.transform().applyInverse(p), 0.5f * s - 1e-5f)) continue;
                pts.push_back(p);
            }
    return pts;
}

}  // namespace mn::sph
