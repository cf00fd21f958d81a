#pragma once
// Orbit camera: looks at a target from a distance, direction given by yaw
// (about +y, from +z towards +x) and pitch (elevation above the xz plane).
// Pure math (no OpenGL), right-handed, y up, OpenGL clip conventions
// (clip z in [-1, 1]); matrices are column-major Eigen (data() goes straight
// to glUniformMatrix4fv).
#include <Eigen/Core>
#include <Eigen/LU>

#include "minnaert/engine/Math.h"

namespace mn::render {

class OrbitCamera {
public:
    struct Config {
        Vec3f target{0, 0, 0};   // [m]
        float yaw = 0.6f;        // [rad]
        float pitch = 0.45f;     // [rad], clamped to +-maxPitch
        float distance = 1.0f;   // [m], clamped to [minDistance, maxDistance]
        float fovY = 0.7854f;    // vertical field of view [rad]
        float nearPlane = 0.01f; // [m]
        float farPlane = 100.0f; // [m]
    };
    static constexpr float maxPitch = 1.55f;  // just under pi/2: the view never flips
    static constexpr float minDistance = 1e-3f;
    static constexpr float maxDistance = 1e4f;

    OrbitCamera() : OrbitCamera(Config{}) {}
    explicit OrbitCamera(const Config& config);

    const Config& config() const { return config_; }
    Vec3f target() const { return config_.target; }
    float yaw() const { return config_.yaw; }
    float pitch() const { return config_.pitch; }
    float distance() const { return config_.distance; }
    Vec3f eye() const;
    // Unit vectors of the camera frame in world space.
    Vec3f forward() const;
    Vec3f right() const;
    Vec3f up() const;

    void setTarget(Vec3f t) { config_.target = t; }
    void setDistance(float d);
    void setAngles(float yaw, float pitch);
    // Mouse interaction: orbit by angle increments [rad], zoom by a factor
    // (distance *= factor), pan the target in the view plane by fractions of the distance.
    void orbit(float deltaYaw, float deltaPitch);
    void zoom(float factor);
    void pan(float rightFraction, float upFraction);
    // Moves target to the box centre and sets the nearest distance (yaw and pitch kept)
    // at which all eight corners of the box are in the picture at this aspect ratio,
    // with a margin of 4 % of the picture on each side.
    void frame(Vec3f boxMin, Vec3f boxMax, float aspect);

    Eigen::Matrix4f view() const;
    Eigen::Matrix4f projection(float aspect) const;
    Eigen::Matrix4f viewProjection(float aspect) const { return projection(aspect) * view(); }
    // World point to window pixels (x right, y DOWN from the top-left corner,
    // as in an Image), z = NDC depth in [-1, 1]. Returns false behind the eye.
    bool project(Vec3f world, int width, int height, Eigen::Vector3f& pixel) const;

private:
    Config config_;
};

}  // namespace mn::render
