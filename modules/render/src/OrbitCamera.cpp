#include "minnaert/render/OrbitCamera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace mn::render {

OrbitCamera::OrbitCamera(const Config& config) : config_(config) {
    setAngles(config.yaw, config.pitch);
    setDistance(config.distance);
}

void OrbitCamera::setDistance(float d) { config_.distance = std::clamp(d, minDistance, maxDistance); }

void OrbitCamera::setAngles(float yaw, float pitch) {
    const float twoPi = 6.28318530718f;
    yaw = std::fmod(yaw, twoPi);
    if (yaw < 0) yaw += twoPi;
    config_.yaw = yaw;
    config_.pitch = std::clamp(pitch, -maxPitch, maxPitch);
}

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
    setAngles(config_.yaw + deltaYaw, config_.pitch + deltaPitch);
}

void OrbitCamera::zoom(float factor) {
    if (factor > 0) setDistance(config_.distance * factor);
}

void OrbitCamera::pan(float rightFraction, float upFraction) {
    config_.target += (right() * rightFraction + up() * upFraction) * config_.distance;
}

Vec3f OrbitCamera::eye() const {
    // Direction from target to eye: yaw about +y measured from +z towards +x, pitch up.
    const float cp = std::cos(config_.pitch), sp = std::sin(config_.pitch);
    const Vec3f dir{cp * std::sin(config_.yaw), sp, cp * std::cos(config_.yaw)};
    return config_.target + dir * config_.distance;
}

Vec3f OrbitCamera::forward() const { return normalized(config_.target - eye()); }
Vec3f OrbitCamera::right() const { return normalized(cross(forward(), Vec3f{0, 1, 0})); }
Vec3f OrbitCamera::up() const { return cross(right(), forward()); }

void OrbitCamera::frame(Vec3f boxMin, Vec3f boxMax, float aspect) {
    // Looking at the box's centre from the current yaw and pitch, the nearest distance at
    // which every corner lies inside the view cone, with a margin of 4 % of the picture on
    // each side: corner p (from the target) is seen at depth d + p.f, so it needs
    // |p.r| <= (d + p.f) tan(halfX) and |p.u| <= (d + p.f) tan(halfY).
    // Then the target moves in the view plane so that the box's picture is centred (a
    // box's centre is not the centre of its perspective picture), and again.
    config_.target = (boxMin + boxMax) * 0.5f;
    const float margin = 0.92f;
    const float tanY = std::tan(0.5f * config_.fovY) * margin;
    const float tanX = std::tan(0.5f * config_.fovY) * std::max(aspect, 1e-3f) * margin;
    const Vec3f f = forward(), r = right(), u = up();
    Vec3f corners[8];
    for (int i = 0; i < 8; ++i)
        corners[i] = {(i & 1) ? boxMax.x : boxMin.x, (i & 2) ? boxMax.y : boxMin.y, (i & 4) ? boxMax.z : boxMin.z};
    float d = 0;
    for (int pass = 0; pass < 4; ++pass) {
        d = 0;
        for (const Vec3f& c : corners) {
            const Vec3f p = c - config_.target;
            d = std::max({d, std::abs(dot(p, r)) / tanX - dot(p, f), std::abs(dot(p, u)) / tanY - dot(p, f)});
        }
        if (pass == 3) break;
        float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
        for (const Vec3f& c : corners) {
            const Vec3f p = c - config_.target;
            const float depth = std::max(d + dot(p, f), 1e-6f);
            x0 = std::min(x0, dot(p, r) / depth);
            x1 = std::max(x1, dot(p, r) / depth);
            y0 = std::min(y0, dot(p, u) / depth);
            y1 = std::max(y1, dot(p, u) / depth);
        }
        config_.target += (r * (0.5f * (x0 + x1)) + u * (0.5f * (y0 + y1))) * d;
    }
    const float radius = 0.5f * length(boxMax - boxMin);
    setDistance(d);  // every corner in front of the eye, so the eye is outside the box
    config_.nearPlane = std::max(1e-4f, 0.01f * config_.distance);
    config_.farPlane = std::max(config_.farPlane, 10.0f * (config_.distance + radius));
}

Eigen::Matrix4f OrbitCamera::view() const {
    const Vec3f e = eye(), f = forward(), r = right(), u = up();
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.row(0) << r.x, r.y, r.z, -dot(r, e);
    m.row(1) << u.x, u.y, u.z, -dot(u, e);
    m.row(2) << -f.x, -f.y, -f.z, dot(f, e);
    return m;
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
    // gluPerspective: clip z in [-1, 1].
    const float t = 1.0f / std::tan(0.5f * config_.fovY);
    const float n = config_.nearPlane, f = config_.farPlane;
    Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = (f + n) / (n - f);
    m(2, 3) = 2 * f * n / (n - f);
    m(3, 2) = -1;
    return m;
}

bool OrbitCamera::project(Vec3f world, int width, int height, Eigen::Vector3f& pixel) const {
    const Eigen::Vector4f clip = viewProjection(float(width) / float(height)) *
                                 Eigen::Vector4f(world.x, world.y, world.z, 1.0f);
    if (clip.w() <= 0) return false;
    const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
    pixel = {(ndc.x() * 0.5f + 0.5f) * width, (0.5f - ndc.y() * 0.5f) * height, ndc.z()};
    return true;
}

}  // namespace mn::render
