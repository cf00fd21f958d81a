#include "minnaert/sph/twophase/AirConfig.h"

namespace mn::sph::twophase {

bool AirBlock::contains(Vec3f p) const {
    switch (shape) {
        case AirShape::Box:
            return p.x >= min.x && p.y >= min.y && p.z >= min.z && p.x <= max.x && p.y <= max.y &&
                   p.z <= max.z;
        case AirShape::Sphere:
            return lengthSquared(p - center) <= radius * radius;
        case AirShape::Cylinder: {
            const float dx = p.x - center.x, dz = p.z - center.z;
            return dx * dx + dz * dz <= radius * radius && p.y >= center.y && p.y <= center.y + height;
        }
    }
    return false;
}

const char* couplingModelName(CouplingModel m) {
    return m == CouplingModel::Projection ? "projection" : (m == CouplingModel::Drag ? "drag" : "thesis");
}

namespace {

AirBlock readBlock(ConfigReader& r) {
    AirBlock b;
    const std::string shape = r.choice("shape", "box", {"box", "sphere", "cylinder"});
    b.fill = r.boolean("fill", false);
    if (shape == "box") {
        b.shape = AirShape::Box;
        b.min = r.requiredVec3("min");
        b.max = r.requiredVec3("max");
        for (int i = 0; i < 3; ++i)
            if (!(b.min[i] < b.max[i])) r.fail("max", "must exceed min in every coordinate");
    } else {
        b.shape = shape == "sphere" ? AirShape::Sphere : AirShape::Cylinder;
        b.center = r.requiredVec3("center");
        b.radius = float(r.requiredNumber("radius", {.min = 0, .exclusiveMin = true}));
        if (b.shape == AirShape::Cylinder)
            b.height = float(r.requiredNumber("height", {.min = 0, .exclusiveMin = true}));
    }
    r.finish();
    return b;
}

}  // namespace

AirConfig readAirConfig(ConfigReader& scene) {
    AirConfig c;
    ConfigReader air = scene.object("air");
    if (!air.node()) return c;  // no "air" key: liquid only
    c.enabled = air.boolean("enabled", true);
    c.restDensity = float(air.number("restDensity", c.restDensity, {.min = 1e-3, .max = 1e4}));
    c.viscosity = float(air.number("viscosity", c.viscosity, {.min = 0, .max = 10}));
    c.stiffness = float(air.number("stiffness", c.stiffness, {.min = 0, .max = 1e12}));
    c.particleMass = float(air.number("particleMass", c.particleMass, {.min = 0, .max = 1e3}));
    c.surfaceTension = float(air.number("surfaceTension", c.surfaceTension, {.min = 0, .max = 100}));
    c.surfaceThreshold = float(air.number("surfaceThreshold", c.surfaceThreshold, {.min = 0, .max = 10}));
    c.curvatureDivergence = air.choice("curvature", "laplacian", {"laplacian", "divergence"}) == "divergence";
    c.wallColour = float(air.number("wallColour", c.wallColour, {.min = 0, .max = 1}));
    c.buoyancy = float(air.number("buoyancy", c.buoyancy, {.min = 0, .max = 100}));
    for (ConfigReader& b : air.objects("blocks")) c.blocks.push_back(readBlock(b));

    ConfigReader e = air.object("entrainment");
    c.entrainment.enabled = e.boolean("enabled", c.entrainment.enabled);
    c.entrainment.every = e.integer("every", c.entrainment.every, {.min = 1, .max = 1000});
    c.entrainment.minVolume = float(e.number("minVolume", c.entrainment.minVolume, {.min = 0.01, .max = 1e6}));
    c.entrainment.maxAirParticles =
        e.integer("maxAirParticles", c.entrainment.maxAirParticles, {.min = 0, .max = 10000000});
    e.finish();

    ConfigReader s = air.object("escape");
    c.escape.enabled = s.boolean("enabled", c.escape.enabled);
    s.finish();

    ConfigReader o = air.object("handover");
    c.handover.enabled = o.boolean("enabled", c.handover.enabled);
    c.handover.minVolume = float(o.number("minVolume", c.handover.minVolume, {.min = 0, .max = 1e6}));
    c.handover.after = o.integer("after", c.handover.after, {.min = 1, .max = 1000});
    o.finish();

    ConfigReader k = air.object("coupling");
    c.coupling.modelGiven = k.has("model");
    const std::string model = k.choice("model", "projection", {"projection", "drag", "thesis"});
    c.coupling.model = model == "projection" ? CouplingModel::Projection
                                             : (model == "drag" ? CouplingModel::Drag : CouplingModel::Thesis);
    c.coupling.dragCoefficient =
        float(k.number("dragCoefficient", c.coupling.dragCoefficient, {.min = 0, .max = 1000}));
    c.coupling.addedMass = float(k.number("addedMass", c.coupling.addedMass, {.min = 0, .max = 10}));
    c.coupling.maxAcceleration =
        float(k.number("maxAcceleration", c.coupling.maxAcceleration, {.min = 0, .exclusiveMin = true}));
    c.coupling.maxDisplacement =
        float(k.number("maxDisplacement", c.coupling.maxDisplacement, {.min = 0, .max = 10, .exclusiveMin = true}));
    c.coupling.twoWay = k.boolean("twoWay", c.coupling.twoWay);
    c.coupling.airPressure = k.boolean("airPressure", c.coupling.airPressure);
    k.finish();

    air.finish();
    return c;
}

}  // namespace mn::sph::twophase
