#include "minnaert/sph/Particles.h"

namespace mn::sph {

ParticleColumns registerParticleColumns(Table& table) {
    ParticleColumns c;
    c.position = table.addColumn<Vec3f>("position");
    c.velocity = table.addColumn<Vec3f>("velocity");
    c.acceleration = table.addColumn<Vec3f>("acceleration");
    c.density = table.addColumn<float>("density");
    c.pressure = table.addColumn<float>("pressure");
    c.kappa = table.addColumn<float>("sph.kappa");
    c.kappaV = table.addColumn<float>("sph.kappaV");
    c.phase = table.addColumn<std::uint8_t>("phase");
    return c;
}

ParticleView viewOf(const ParticleColumns& c) {
    ParticleView v;
    v.count = c.position.size();
    v.position = c.position.data();
    v.velocity = c.velocity.data();
    v.acceleration = c.acceleration.data();
    v.density = c.density.data();
    v.pressure = c.pressure.data();
    v.phase = c.phase.data();
    return v;
}

bool singlePhase(const ParticleView& v, std::uint8_t* phase) {
    const std::uint8_t first = v.count > 0 ? v.phase[0] : std::uint8_t(kLiquid);
    std::uint8_t diff = 0;
    for (std::size_t i = 0; i < v.count; ++i) diff |= std::uint8_t(v.phase[i] ^ first);
    if (phase) *phase = first;
    return diff == 0;
}

}  // namespace mn::sph
