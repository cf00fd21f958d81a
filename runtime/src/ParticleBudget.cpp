#include "minnaert/runtime/ParticleBudget.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

namespace mn::runtime {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

bool vec3Of(const json& j, const char* key, double out[3]) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_array() || it->size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
        if (!(*it)[std::size_t(i)].is_number()) return false;
        out[i] = std::fabs((*it)[std::size_t(i)].get<double>());
    }
    return true;
}

double numberOf(const json& j, const char* key, double fallback) {
    auto it = j.find(key);
    return it != j.end() && it->is_number() ? std::fabs(it->get<double>()) : fallback;
}

// Volume [m^3] of a block described by shape + size/halfExtents/min,max/radius,height.
double blockVolume(const json& b) {
    if (!b.is_object()) return 0;
    std::string shape = "box";
    if (auto it = b.find("shape"); it != b.end() && it->is_string()) shape = it->get<std::string>();
    double v[3], lo[3], hi[3];
    if (shape == "sphere") {
        const double r = numberOf(b, "radius", 0);
        return 4.0 / 3.0 * kPi * r * r * r;
    }
    if (shape == "cylinder") {
        const double r = numberOf(b, "radius", 0);
        return kPi * r * r * numberOf(b, "height", 0);
    }
    if (vec3Of(b, "size", v)) return v[0] * v[1] * v[2];
    if (vec3Of(b, "halfExtents", v)) return 8 * v[0] * v[1] * v[2];
    if (vec3Of(b, "min", lo) && vec3Of(b, "max", hi)) {
        auto it0 = b.find("min"), it1 = b.find("max");
        double vol = 1;
        for (std::size_t i = 0; i < 3; ++i)
            vol *= std::fabs((*it1)[i].get<double>() - (*it0)[i].get<double>());
        return vol;
    }
    return 0;
}

double blocksVolume(const json& parent, const char* key) {
    auto it = parent.find(key);
    if (it == parent.end()) return 0;
    if (it->is_object()) return blockVolume(*it);
    double sum = 0;
    if (it->is_array())
        for (const json& b : *it) sum += blockVolume(b);
    return sum;
}

// Wall area [m^2] of the container (box: 5 or 6 faces; cylinder: side and floor).
double containerArea(const json& scene) {
    auto it = scene.find("container");
    if (it == scene.end() || !it->is_object()) return 0;
    const json& c = *it;
    std::string shape = "box";
    if (auto s = c.find("shape"); s != c.end() && s->is_string()) shape = s->get<std::string>();
    double v[3];
    if (shape == "cylinder") {
        const double r = numberOf(c, "radius", 0);
        const double h = numberOf(c, "height", 0);
        return 2 * kPi * r * h + 2 * kPi * r * r;
    }
    if (!vec3Of(c, "size", v)) {
        if (vec3Of(c, "halfExtents", v))
            for (double& x : v) x *= 2;
        else
            return 0;
    }
    return 2 * (v[0] * v[1] + v[1] * v[2] + v[0] * v[2]);
}

}  // namespace

ParticleEstimate estimateParticles(const json& scene, double defaultSpacing) {
    ParticleEstimate e;
    e.spacing = numberOf(scene, "spacing", defaultSpacing);
    if (!(e.spacing > 0)) return e;
    const double cell = e.spacing * e.spacing * e.spacing;
    double liquid = blocksVolume(scene, "fluid");
    if (auto d = scene.find("drops"); d != scene.end() && d->is_array())
        for (const json& drop : *d) {
            const double r = numberOf(drop, "radius", 0);
            const double count = std::max(1.0, numberOf(drop, "count", 1));
            liquid += count * 4.0 / 3.0 * kPi * r * r * r;
        }
    e.liquidParticles = liquid / cell;
    if (auto a = scene.find("air"); a != scene.end() && a->is_object())
        e.airParticles = blocksVolume(*a, "blocks") / cell;
    double layers = kBoundaryLayers;
    if (auto c = scene.find("container"); c != scene.end() && c->is_object())
        layers = std::max(1.0, numberOf(*c, "layers", kBoundaryLayers));
    e.boundaryParticles = layers * containerArea(scene) / (e.spacing * e.spacing);
    e.bytes = estimateBytes(e);
    return e;
}

double estimateBytes(const ParticleEstimate& e) {
    return (e.liquidParticles + e.airParticles) * kBytesPerFluidParticle +
           e.boundaryParticles * kBytesPerBoundaryParticle;
}

double defaultMemoryBudget() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit)
        if (key == "MemAvailable:") return 0.5 * kib * 1024.0;
    const double pages = double(sysconf(_SC_PHYS_PAGES));
    const double page = double(sysconf(_SC_PAGESIZE));
    return pages > 0 && page > 0 ? 0.5 * pages * page : 4.0 * (1ull << 30);
}

std::string formatBytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    while (bytes >= 1024 && u < 6) {
        bytes /= 1024;
        ++u;
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
    return buf;
}

}  // namespace mn::runtime
