// Smoothing of the extracted surface (MeshSmoothing.h): the particles' bumps go, the shape,
// its volume and its thin parts stay.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/surface/MeshMeasures.h"
#include "minnaert/surface/SurfaceExtractor.h"

#include "SurfaceTestUtil.h"

using namespace mn;
using namespace mn::surface;
using test::windingNumber;

namespace {

Settings settingsFor(float spacing, int smoothing) {
    Settings s;
    s.particleSpacing = spacing;
    s.supportRadius = 2.0f * spacing;
    s.cellSize = spacing;
    s.iso = 0.45f;
    s.smoothing = smoothing;
    return s;
}

Mesh extract(const std::vector<Vec3f>& particles, float spacing, int smoothing, JobSystem& jobs,
             std::vector<float>* weights = nullptr) {
    SurfaceExtractor extractor(settingsFor(spacing, smoothing));
    Mesh mesh;
    extractor.extract(jobs, {particles}, mesh);
    if (weights) *weights = extractor.vertexWeights();
    return mesh;
}

// Area-weighted mean angle [deg] between the vertex normals and `reference(x)`.
template <class F>
double meanAngle(const Mesh& m, F reference, bool (*keep)(Vec3f) = nullptr) {
    double area = 0, sum = 0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const std::uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
        const Vec3f ctr = (m.positions[a] + m.positions[b] + m.positions[c]) * (1.0f / 3.0f);
        if (keep && !keep(ctr)) continue;
        const float A = 0.5f * length(cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]));
        const Vec3f n = normalized(m.normals[a] + m.normals[b] + m.normals[c]);
        const double cosine = std::clamp(double(dot(n, reference(ctr))), -1.0, 1.0);
        area += A;
        sum += A * std::acos(cosine) * 180.0 / std::numbers::pi;
    }
    return area > 0 ? sum / area : 0;
}

}  // namespace

TEST_CASE("smoothing a jittered particle sphere keeps its volume, is a sphere's area within 1 %, and turns its normals radial") {
    const float h = 0.005f, radius = 0.06f;
    const Vec3f centre{0.1f, 0.2f, -0.05f};
    const std::vector<Vec3f> particles = test::particleSphere(centre, radius, h, 0.25f);
    SerialJobSystem jobs;
    const Mesh raw = extract(particles, h, 0, jobs), smooth = extract(particles, h, 16, jobs);
    REQUIRE(edgeTopology(smooth).closedManifold());
    const double v0 = meshVolume(raw), v1 = meshVolume(smooth), a0 = meshArea(raw), a1 = meshArea(smooth);
    auto radial = [&](Vec3f x) { return normalized(x - centre); };
    const double before = meanAngle(raw, radial), after = meanAngle(smooth, radial);
    MESSAGE("sphere: volume " << v0 << " -> " << v1 << " m^3, area " << a0 << " -> " << a1
                              << " m^2, mean normal angle to radial " << before << " -> " << after << " deg");
    // The volume of the particles' surface is kept; the area is that of a sphere of that
    // volume (the bumps made the raw mesh's area 1.8 % larger).
    const double sphereArea = 4 * std::numbers::pi * std::pow(3 * v1 / (4 * std::numbers::pi), 2.0 / 3.0);
    MESSAGE("area against a sphere of the same volume: raw " << a0 / sphereArea << ", smoothed " << a1 / sphereArea);
    CHECK(std::abs(v1 / v0 - 1) <= 0.01);
    CHECK(std::abs(a1 / sphereArea - 1) <= 0.01);
    CHECK(after <= 0.5 * before);
}

TEST_CASE("smoothing flattens the bumps of a jittered pool's free surface") {
    const float h = 0.01f;
    std::vector<Vec3f> particles = test::particleBlock({0, 0, 0}, 20, 6, 20, h);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.2f * h, 0.2f * h);
    for (Vec3f& p : particles) p += Vec3f{u(rng), u(rng), u(rng)};
    SerialJobSystem jobs;
    const Mesh raw = extract(particles, h, 0, jobs), smooth = extract(particles, h, 16, jobs);
    // The top face away from the block's edges.
    static float top;
    top = 6 * h;
    auto up = [](Vec3f) { return Vec3f{0, 1, 0}; };
    auto inner = +[](Vec3f x) { return x.y > top - 0.01f && x.x > 0.03f && x.x < 0.17f && x.z > 0.03f && x.z < 0.17f; };
    const double before = meanAngle(raw, up, inner), after = meanAngle(smooth, up, inner);
    MESSAGE("pool surface: mean normal angle to the vertical " << before << " -> " << after << " deg");
    CHECK(after <= 3.0);
    CHECK(after <= 0.5 * before);
}

TEST_CASE("smoothing keeps a sheet one particle thick and a small drop") {
    const float h = 0.01f;
    SerialJobSystem jobs;
    SUBCASE("sheet") {
        const std::vector<Vec3f> sheet = test::particleBlock({0, 0, 0}, 16, 1, 16, h);
        std::vector<float> w;
        const Mesh raw = extract(sheet, h, 0, jobs), smooth = extract(sheet, h, 16, jobs, &w);
        REQUIRE(!raw.empty());
        REQUIRE(!smooth.empty());
        CHECK(edgeTopology(smooth).closedManifold());
        // Every particle off the sheet's rim is inside (the rim's are outside even before).
        std::size_t inside = 0, interior = 0;
        for (const Vec3f& p : sheet) {
            const bool rim = p.x < h || p.x > 15 * h || p.z < h || p.z > 15 * h;
            interior += !rim;
            inside += !rim && windingNumber(smooth, p) > 0.5;
        }
        double meanW = 0;
        for (float x : w) meanW += x / double(w.size());
        MESSAGE("sheet: volume " << meshVolume(raw) << " -> " << meshVolume(smooth) << " m^3, " << inside << " of "
                                 << interior << " particles off the rim inside, mean vertex weight " << meanW);
        CHECK(inside == interior);
        CHECK(meshVolume(smooth) == doctest::Approx(meshVolume(raw)).epsilon(0.02));
    }
    SUBCASE("drop of two spacings' radius") {
        const std::vector<Vec3f> drop = test::particleSphere({0.05f, 0.05f, 0.05f}, 2.0f * h, h, 0.0f);
        std::vector<float> w;
        const Mesh raw = extract(drop, h, 0, jobs), smooth = extract(drop, h, 16, jobs, &w);
        REQUIRE(!smooth.empty());
        std::size_t inside = 0;
        for (const Vec3f& p : drop) inside += windingNumber(smooth, p) > 0.5;
        double meanW = 0;
        for (float x : w) meanW += x / double(w.size());
        MESSAGE("drop of " << drop.size() << " particles: volume " << meshVolume(raw) << " -> " << meshVolume(smooth)
                           << " m^3, mean vertex weight " << meanW);
        CHECK(inside == drop.size());
        CHECK(meshVolume(smooth) == doctest::Approx(meshVolume(raw)).epsilon(0.02));
    }
}

TEST_CASE("the smoothed mesh is the same on 1 and 2 threads") {
    const float h = 0.005f;
    const std::vector<Vec3f> particles = test::particleSphere({0, 0, 0}, 0.04f, h, 0.25f);
    SerialJobSystem serial;
    TbbJobSystem two(2);
    const Mesh a = extract(particles, h, 16, serial), b = extract(particles, h, 16, two);
    REQUIRE(a.positions.size() == b.positions.size());
    bool same = a.indices == b.indices;
    for (std::size_t v = 0; v < a.positions.size() && same; ++v)
        same = a.positions[v].x == b.positions[v].x && a.positions[v].y == b.positions[v].y &&
               a.positions[v].z == b.positions[v].z && a.normals[v].x == b.normals[v].x;
    CHECK(same);
}
