#pragma once
// The container: a box or a cylinder (axis y), sampled by boundary particles
// used as in Akinci et al. 2012 ("Versatile rigid-fluid coupling for
// incompressible SPH": a fluid particle sees boundary particle b as mass
// psi_b = rho0_i V_b in density, pressure and friction), that push fluid
// back by pressure, moved kinematically (prescribed sinusoidal translation and
// rotation, or a live transform set by the sandbox).
//
// Local frame: origin at the centre of the container's floor, y up. Box: x in
// [-size.x/2, size.x/2], y in [0, size.y], z in [-size.z/2, size.z/2].
// Cylinder: x^2 + z^2 <= radius^2, y in [0, height]. The container is closed
// (a lid) unless `closed` is false; either way the final projection keeps every
// particle inside the walls ("no particle ever leaves").
//
// Sampling: ceil(h / spacing) layers at (k + 1/2) spacing outside the walls,
// continuing the fluid lattice (whose first layer sits spacing/2 inside), each
// with the lattice volume V_b = V0 = 1 / sum_lattice W. So a fluid particle at
// a wall sees the same density as one in the interior, and a lattice of fluid
// at rest stays at rest. (Akinci's single layer with V_b = 1 / sum_k W_bk was
// tried first: with h = 2 spacing it over-estimated the density of the first
// fluid layer by ~75 %, which made the start of every scene a violent
// expansion.) `layers` > 0 overrides the count.
// The boundary grid is built once in the local frame: the motion is rigid, so
// fluid particles are queried at their local position and distances are the
// same as in the world.
#include <cstdint>
#include <string>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"
#include "minnaert/sph/Kernels.h"
#include "minnaert/sph/NeighbourGrid.h"

namespace mn::sph {

enum class ContainerShape { Box, Cylinder };

// Prescribed motion: x(t) = position + A sin(2 pi f (t - t0)) for t >= t0, and a
// rotation by angle(t) = theta sin(2 pi fr (t - t0)) about `rotationAxis`
// through the local origin.
struct ContainerMotion {
    Vec3f translationAmplitude{};  // A [m]
    float translationFrequency = 0;  // f [Hz]
    Vec3f rotationAxis{0, 0, 1};
    float rotationAmplitude = 0;     // theta [rad]
    float rotationFrequency = 0;     // fr [Hz]
    float startTime = 0;             // t0 [s]
};

struct ContainerConfig {
    ContainerShape shape = ContainerShape::Box;
    Vec3f size{1, 1, 1};        // box extent [m]
    float radius = 0.5f;        // cylinder radius [m]
    float height = 1.0f;        // cylinder height [m]
    Vec3f position{};           // world position of the local origin at rest [m]
    bool closed = true;         // lid at the top
    float boundaryViscosity = 0;  // dynamic viscosity for fluid-wall friction [Pa s] (0: free slip)
    int layers = 0;             // boundary particle layers; 0 = enough to cover the support radius
    ContainerMotion motion{};
};

struct BoundaryParticles {
    std::vector<Vec3f> local;     // in the container frame [m]
    std::vector<Vec3f> position;  // world [m] (updated by Container::update)
    std::vector<Vec3f> velocity;  // world [m/s]
    std::vector<float> volume;    // V_b [m^3]
    std::size_t size() const { return local.size(); }
};

// A rigid transform: world = R local + t.
struct RigidTransform {
    float R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3f t{};
    Vec3f apply(Vec3f p) const { return rotate(p) + t; }
    Vec3f rotate(Vec3f v) const {
        return {R[0][0] * v.x + R[0][1] * v.y + R[0][2] * v.z, R[1][0] * v.x + R[1][1] * v.y + R[1][2] * v.z,
                R[2][0] * v.x + R[2][1] * v.y + R[2][2] * v.z};
    }
    Vec3f rotateInverse(Vec3f v) const {
        return {R[0][0] * v.x + R[1][0] * v.y + R[2][0] * v.z, R[0][1] * v.x + R[1][1] * v.y + R[2][1] * v.z,
                R[0][2] * v.x + R[1][2] * v.y + R[2][2] * v.z};
    }
    Vec3f applyInverse(Vec3f p) const { return rotateInverse(p - t); }
    // Rotation by angle [rad] about a unit axis.
    static RigidTransform axisAngle(Vec3f axis, float angle, Vec3f translation);
};

class Container {
public:
    // Samples the walls at `spacing` and computes boundary volumes for kernel
    // radius h. Throws std::invalid_argument on bad dimensions.
    // particleVolume: V0 [m^3] (lattice volume, Simulation passes 1 / sum_lattice W).
    void init(JobSystem& jobs, const ContainerConfig& config, float spacing, const Kernels& kernels,
              float particleVolume);

    // Pose and velocity at time t (prescribed motion, or the live pose if set);
    // updates world boundary positions and velocities.
    void update(JobSystem& jobs, double time);
    // Live pose for the sandbox: overrides the prescribed motion until cleared.
    // rotation: axis * angle [rad] (rotation vector); velocities world-frame.
    void setLivePose(Vec3f position, Vec3f rotation, Vec3f linearVelocity, Vec3f angularVelocity);
    void clearLivePose() { live_ = false; }

    const ContainerConfig& config() const { return config_; }
    const RigidTransform& transform() const { return pose_; }
    Vec3f linearVelocity() const { return linVel_; }
    Vec3f angularVelocity() const { return angVel_; }
    // Velocity of the container's material at a world point.
    Vec3f velocityAt(Vec3f world) const { return linVel_ + cross(angVel_, world - pose_.t); }

    const BoundaryParticles& boundary() const { return boundary_; }
    const NeighbourGrid& boundaryGrid() const { return grid_; }

    // Inside test and projection in the local frame, `margin` [m] inside the
    // walls. project() returns true when it moved the point and gives the
    // inward wall normal (local frame).
    bool insideLocal(Vec3f local, float margin) const;
    bool projectLocal(Vec3f& local, float margin, Vec3f& inwardNormal) const;
    // A particle at world position x with velocity v: when x is outside the
    // walls (less than `margin` inside), moves it back in and removes the part of
    // v that goes into the wall, relative to the wall's own velocity. Returns
    // true when it moved the particle. Used by every integrator (liquid and air).
    bool keepInside(Vec3f& x, Vec3f& v, float margin) const;
    // Interior volume [m^3].
    float volume() const;

private:
    void sampleBox(float spacing, int layers);
    void sampleCylinder(float spacing, int layers);
    ContainerConfig config_{};
    BoundaryParticles boundary_;
    NeighbourGrid grid_;
    RigidTransform pose_{};
    Vec3f linVel_{}, angVel_{};
    bool live_ = false;
    RigidTransform livePose_{};
    Vec3f liveLin_{}, liveAng_{};
    // The pose and velocities the boundary arrays were last written with (update()
    // skips the rewrite when they are unchanged: a box at rest).
    bool applied_ = false;
    RigidTransform appliedPose_{};
    Vec3f appliedLin_{}, appliedAng_{};
};

const char* containerShapeName(ContainerShape s);

// The polar lattice of cylinders (walls and cylinder fluid blocks alike): a ring of
// radius r at height y with round(2 pi r / s) points (at least one), turned by half a
// step on odd rows; a disc of radius R as a centre point and rings out to R - s/2, about
// a spacing apart. Appended to out, centred on the y axis.
void ringPoints(float r, float s, float y, int row, std::vector<Vec3f>& out);
void discPoints(float R, float s, float y, int row, std::vector<Vec3f>& out);

}  // namespace mn::sph
