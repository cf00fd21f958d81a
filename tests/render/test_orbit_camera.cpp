// Orbit camera math: eye placement, view/projection conventions, framing.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "minnaert/render/OrbitCamera.h"

using namespace mn;
using namespace mn::render;

TEST_CASE("orbit camera: eye lies at distance from target, in the yaw/pitch direction") {
    OrbitCamera::Config c;
    c.target = {0.1f, 0.2f, -0.3f};
    c.distance = 2.0f;
    c.yaw = 0.0f;
    c.pitch = 0.0f;
    OrbitCamera cam(c);
    // yaw 0, pitch 0: on +z of the target.
    CHECK(cam.eye().x == doctest::Approx(0.1f).epsilon(1e-5));
    CHECK(cam.eye().y == doctest::Approx(0.2f).epsilon(1e-5));
    CHECK(cam.eye().z == doctest::Approx(1.7f).epsilon(1e-5));
    cam.setAngles(1.5707963f, 0.0f);  // quarter turn: on +x
    CHECK(cam.eye().x == doctest::Approx(2.1f).epsilon(1e-5));
    cam.setAngles(0.3f, 0.7f);
    CHECK(length(cam.eye() - cam.target()) == doctest::Approx(2.0f).epsilon(1e-5));
    CHECK(cam.eye().y - cam.target().y == doctest::Approx(2.0f * std::sin(0.7f)).epsilon(1e-5));
}

TEST_CASE("orbit camera: view maps the target onto the -z axis and keeps an orthonormal frame") {
    OrbitCamera cam({.target = {1, 2, 3}, .yaw = 2.3f, .pitch = -0.4f, .distance = 5.0f});
    const Eigen::Matrix4f v = cam.view();
    const Eigen::Vector4f t = v * Eigen::Vector4f(1, 2, 3, 1);
    CHECK(t.x() == doctest::Approx(0).epsilon(1e-4));
    CHECK(t.y() == doctest::Approx(0).epsilon(1e-4));
    CHECK(t.z() == doctest::Approx(-5.0f).epsilon(1e-4));
    const Eigen::Matrix3f r = v.topLeftCorner<3, 3>();
    CHECK((r * r.transpose() - Eigen::Matrix3f::Identity()).norm() < 1e-5f);
    CHECK(r.determinant() == doctest::Approx(1.0f).epsilon(1e-5));
    // Up stays on the +y side (no roll, no flip).
    CHECK(cam.up().y > 0);
    CHECK(std::fabs(cam.right().y) < 1e-6f);
}

TEST_CASE("orbit camera: projection puts near and far planes at NDC -1 and +1, target at screen centre") {
    OrbitCamera cam({.target = {0, 0, 0}, .yaw = 0.4f, .pitch = 0.3f, .distance = 3.0f, .fovY = 0.9f,
                     .nearPlane = 0.1f, .farPlane = 50.0f});
    const Eigen::Matrix4f p = cam.projection(1.5f);
    auto ndcZ = [&](float viewZ) {
        const Eigen::Vector4f c = p * Eigen::Vector4f(0, 0, viewZ, 1);
        return c.z() / c.w();
    };
    CHECK(ndcZ(-0.1f) == doctest::Approx(-1.0f).epsilon(1e-4));
    CHECK(ndcZ(-50.0f) == doctest::Approx(1.0f).epsilon(1e-4));
    // A point on the top edge of the vertical field of view lands at NDC y = 1.
    const Eigen::Vector4f top = p * Eigen::Vector4f(0, std::tan(0.45f) * 2.0f, -2.0f, 1);
    CHECK(top.y() / top.w() == doctest::Approx(1.0f).epsilon(1e-4));
    Eigen::Vector3f px;
    REQUIRE(cam.project({0, 0, 0}, 300, 200, px));
    CHECK(px.x() == doctest::Approx(150.0f).epsilon(1e-3));
    CHECK(px.y() == doctest::Approx(100.0f).epsilon(1e-3));
    // Above the target projects above the centre (smaller row: image y goes down).
    REQUIRE(cam.project({0, 0.1f, 0}, 300, 200, px));
    CHECK(px.y() < 100.0f);
    // Behind the eye does not project.
    CHECK_FALSE(cam.project(cam.eye() + (cam.eye() - cam.target()), 300, 200, px));
}

TEST_CASE("orbit camera: pitch is clamped, yaw wraps, zoom and pan") {
    OrbitCamera cam;
    cam.orbit(0.0f, 10.0f);
    CHECK(cam.pitch() == doctest::Approx(OrbitCamera::maxPitch));
    cam.orbit(0.0f, -20.0f);
    CHECK(cam.pitch() == doctest::Approx(-OrbitCamera::maxPitch));
    cam.setAngles(7.0f, 0.0f);
    CHECK(cam.yaw() == doctest::Approx(7.0f - 6.2831853f).epsilon(1e-5));
    cam.setDistance(2.0f);
    cam.zoom(0.5f);
    CHECK(cam.distance() == doctest::Approx(1.0f));
    cam.zoom(-1.0f);  // ignored
    CHECK(cam.distance() == doctest::Approx(1.0f));
    const Vec3f before = cam.target();
    const Vec3f eyeBefore = cam.eye();
    cam.pan(0.5f, 0.0f);
    // Panning moves target and eye together, along the camera's right vector.
    CHECK(length(cam.target() - before) == doctest::Approx(0.5f).epsilon(1e-5));
    CHECK(length((cam.eye() - eyeBefore) - (cam.target() - before)) < 1e-5f);
    CHECK(dot(cam.target() - before, cam.forward()) == doctest::Approx(0.0f).epsilon(1e-5));
}

TEST_CASE("orbit camera: frame() keeps all corners of the box inside the picture, and fills it") {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
        OrbitCamera cam({.yaw = 0.8f, .pitch = 0.5f});
        const Vec3f lo{-0.3f, 0.0f, -0.1f}, hi{0.5f, 0.4f, 0.2f};
        cam.frame(lo, hi, aspect);
        const int h = 400, w = int(400 * aspect);
        float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
        for (int i = 0; i < 8; ++i) {
            const Vec3f p{(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
            Eigen::Vector3f px;
            REQUIRE(cam.project(p, w, h, px));
            CHECK(px.x() >= 0);
            CHECK(px.x() <= w);
            CHECK(px.y() >= 0);
            CHECK(px.y() <= h);
            CHECK(px.z() > -1);
            CHECK(px.z() < 1);
            minX = std::min(minX, px.x()); maxX = std::max(maxX, px.x());
            minY = std::min(minY, px.y()); maxY = std::max(maxY, px.y());
        }
        // Tight: the box spans at least 90 % of the picture's width or height (a bounding-
        // sphere fit leaves it at 60-70 %).
        MESSAGE("aspect " << aspect << ": box spans " << (maxX - minX) / w << " of the width, " << (maxY - minY) / h << " of the height");
        CHECK(std::max((maxX - minX) / float(w), (maxY - minY) / float(h)) >= 0.9f);
    }
}
