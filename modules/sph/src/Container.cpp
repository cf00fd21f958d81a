#include "minnaert/sph/Container.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mn::sph {

const char* containerShapeName(ContainerShape s) { return s == ContainerShape::Cylinder ? "cylinder" : "box"; }

RigidTransform RigidTransform::axisAngle(Vec3f axis, float angle, Vec3f translation) {
    RigidTransform T;
    T.t = translation;
    const Vec3f a = normalized(axis);
    if (lengthSquared(a) == 0 || angle == 0) return T;
    const float c = std::cos(angle), s = std::sin(angle), C = 1 - c;
    // Rodrigues' rotation formula.
    T.R[0][0] = c + a.x * a.x * C;
    T.R[0][1] = a.x * a.y * C - a.z * s;
    T.R[0][2] = a.x * a.z * C + a.y * s;
    T.R[1][0] = a.y * a.x * C + a.z * s;
    T.R[1][1] = c + a.y * a.y * C;
    T.R[1][2] = a.y * a.z * C - a.x * s;
    T.R[2][0] = a.z * a.x * C - a.y * s;
    T.R[2][1] = a.z * a.y * C + a.x * s;
    T.R[2][2] = c + a.z * a.z * C;
    return T;
}

void Container::sampleBox(float spacing, int layers) {
    for (int layer = 0; layer < layers; ++layer) {
        const float o = (float(layer) + 0.5f) * spacing;
        const Vec3f lo{-config_.size.x / 2 - o, -o, -config_.size.z / 2 - o};
        const Vec3f ext{config_.size.x + 2 * o, config_.size.y + 2 * o, config_.size.z + 2 * o};
        const int nx = std::max(1, int(std::lround(ext.x / spacing)));
        const int ny = std::max(1, int(std::lround(ext.y / spacing)));
        const int nz = std::max(1, int(std::lround(ext.z / spacing)));
        for (int k = 0; k <= nz; ++k)
            for (int j = 0; j <= ny; ++j)
                for (int i = 0; i <= nx; ++i) {
                    const bool onWall = i == 0 || i == nx || k == 0 || k == nz || j == 0 || (j == ny && config_.closed);
                    if (!onWall) continue;
                    boundary_.local.push_back({lo.x + ext.x * float(i) / float(nx), lo.y + ext.y * float(j) / float(ny),
                                               lo.z + ext.z * float(k) / float(nz)});
                }
    }
}

void ringPoints(float r, float s, float y, int row, std::vector<Vec3f>& out) {
    const float pi = std::numbers::pi_v<float>;
    const int n = std::max(1, int(std::lround(2 * pi * r / s)));
    // Odd rows turn by half a step, so that rows stack like a lattice's, not in columns.
    const float turn = row % 2 ? 0.5f : 0.0f;
    for (int t = 0; t < n; ++t) {
        const float a = 2 * pi * (float(t) + turn) / float(n);
        out.push_back({r * std::cos(a), y, r * std::sin(a)});
    }
}

void discPoints(float R, float s, float y, int row, std::vector<Vec3f>& out) {
    // A centre point and rings out to R - s/2 (half a spacing inside the wall), the
    // radial step as close to s as fits.
    const float outer = R - 0.5f * s;
    const int K = std::max(0, int(std::lround(outer / s)));
    out.push_back({0, y, 0});
    for (int k = 1; k <= K; ++k) ringPoints(outer * float(k) / float(K), s, y, row, out);
}

// The cylinder continues the rings on which cylinder fluid blocks are laid out
// (ringPoints, SceneConfig.h): side layers at r = R + (l + 1/2) s over every height row
// y = (j + 1/2) s of the fluid and the layers below the floor (and above the lid);
// floor and lid layers at y = -(l + 1/2) s (H + (l + 1/2) s) on the fluid's discs. A square lattice cut by the curved wall left gaps of up to a
// spacing there, and the liquid at rest kept running into them.
void Container::sampleCylinder(float spacing, int layers) {
    const float R = config_.radius, H = config_.height, s = spacing;
    const int rows = std::max(1, int(std::lround(H / s)));
    const int below = layers, above = config_.closed ? layers : 0;
    for (int layer = 0; layer < layers; ++layer) {
        const float r = R + (float(layer) + 0.5f) * s;
        for (int j = -below; j < rows + above; ++j) {
            const float y = (float(j) + 0.5f) * s;
            ringPoints(r, s, y, j, boundary_.local);
        }
    }
    for (int cap = 0; cap < (config_.closed ? 2 : 1); ++cap)
        for (int layer = 0; layer < layers; ++layer) {
            const int j = cap == 0 ? -1 - layer : rows + layer;
            const float y = (float(j) + 0.5f) * s;
            discPoints(R, s, y, j, boundary_.local);
        }
}

void Container::init(JobSystem& jobs, const ContainerConfig& config, float spacing, const Kernels& kernels,
                     float particleVolume) {
    config_ = config;
    auto positive = [](float v) { return v > 0 && std::isfinite(v); };
    if (config.shape == ContainerShape::Box) {
        if (!positive(config.size.x) || !positive(config.size.y) || !positive(config.size.z))
            throw std::invalid_argument("sph container: box size must be positive in x, y and z");
    } else if (!positive(config.radius) || !positive(config.height)) {
        throw std::invalid_argument("sph container: cylinder radius and height must be positive");
    }
    if (!positive(spacing)) throw std::invalid_argument("sph container: spacing must be positive");
    if (config.layers < 0 || config.layers > 6)
        throw std::invalid_argument("sph container: layers must be in [0, 6]");
    if (!positive(particleVolume)) throw std::invalid_argument("sph container: particle volume must be positive");
    const float h = kernels.supportRadius;
    const int layers = config.layers > 0 ? config.layers : std::max(1, int(std::ceil(h / spacing - 0.5f)));
    boundary_ = {};
    if (config.shape == ContainerShape::Box)
        sampleBox(spacing, layers);
    else
        sampleCylinder(spacing, layers);
    const std::size_t n = boundary_.local.size();
    boundary_.position = boundary_.local;
    boundary_.velocity.assign(n, Vec3f{});
    boundary_.volume.assign(n, particleVolume);
    grid_.build(jobs, boundary_.local, h);
    live_ = false;
    applied_ = false;
    update(jobs, 0.0);
}

void Container::update(JobSystem& jobs, double time) {
    if (live_) {
        pose_ = livePose_;
        linVel_ = liveLin_;
        angVel_ = liveAng_;
    } else {
        const ContainerMotion& m = config_.motion;
        const double tau = std::max(0.0, time - double(m.startTime));
        const double twoPi = 2 * std::numbers::pi;
        const bool moving = time >= double(m.startTime);
        const float st = float(std::sin(twoPi * m.translationFrequency * tau));
        const float ct = float(std::cos(twoPi * m.translationFrequency * tau));
        const float sr = float(std::sin(twoPi * m.rotationFrequency * tau));
        const float cr = float(std::cos(twoPi * m.rotationFrequency * tau));
        const Vec3f t = config_.position + m.translationAmplitude * st;
        const float angle = m.rotationAmplitude * sr;
        pose_ = RigidTransform::axisAngle(m.rotationAxis, angle, t);
        linVel_ = moving ? m.translationAmplitude * (float(twoPi) * m.translationFrequency * ct) : Vec3f{};
        angVel_ = moving ? normalized(m.rotationAxis) * (m.rotationAmplitude * float(twoPi) * m.rotationFrequency * cr)
                         : Vec3f{};
    }
    if (applied_ && std::memcmp(&pose_, &appliedPose_, sizeof pose_) == 0 && linVel_ == appliedLin_ &&
        angVel_ == appliedAng_)
        return;  // the same pose and motion: positions and velocities are already these
    applied_ = true;
    appliedPose_ = pose_;
    appliedLin_ = linVel_;
    appliedAng_ = angVel_;
    const std::size_t n = boundary_.size();
    jobs.parallelFor("sph.boundary.pose", n, 4096, [&](IndexRange r, unsigned) {
        for (std::size_t b = r.begin; b < r.end; ++b) {
            const Vec3f w = pose_.apply(boundary_.local[b]);
            boundary_.position[b] = w;
            boundary_.velocity[b] = velocityAt(w);
        }
    });
}

void Container::setLivePose(Vec3f position, Vec3f rotation, Vec3f linearVelocity, Vec3f angularVelocity) {
    live_ = true;
    livePose_ = RigidTransform::axisAngle(rotation, length(rotation), position);
    liveLin_ = linearVelocity;
    liveAng_ = angularVelocity;
}

bool Container::insideLocal(Vec3f p, float m) const {
    if (config_.shape == ContainerShape::Box) {
        const Vec3f hs = config_.size * 0.5f;
        return p.x >= -hs.x + m && p.x <= hs.x - m && p.y >= m && p.y <= config_.size.y - m && p.z >= -hs.z + m &&
               p.z <= hs.z - m;
    }
    const float R = config_.radius - m;
    return p.y >= m && p.y <= config_.height - m && p.x * p.x + p.z * p.z <= R * R;
}

bool Container::keepInside(Vec3f& x, Vec3f& v, float margin) const {
    Vec3f local = pose_.applyInverse(x), nLocal;
    if (!projectLocal(local, margin, nLocal)) return false;
    x = pose_.apply(local);
    const Vec3f n = pose_.rotate(nLocal);
    const Vec3f vw = velocityAt(x);
    Vec3f rel = v - vw;
    const float vn = dot(rel, n);
    if (vn < 0) rel -= n * vn;
    v = vw + rel;
    return true;
}

bool Container::projectLocal(Vec3f& p, float m, Vec3f& normal) const {
    bool moved = false;
    normal = Vec3f{};
    auto clampAxis = [&](float& v, float lo, float hi, Vec3f nLo, Vec3f nHi) {
        if (!(v >= lo)) {  // also catches NaN
            v = lo;
            normal += nLo;
            moved = true;
        } else if (v > hi) {
            v = hi;
            normal += nHi;
            moved = true;
        }
    };
    float top = 0;
    if (config_.shape == ContainerShape::Box) {
        const Vec3f hs = config_.size * 0.5f;
        clampAxis(p.x, -hs.x + m, hs.x - m, {1, 0, 0}, {-1, 0, 0});
        clampAxis(p.z, -hs.z + m, hs.z - m, {0, 0, 1}, {0, 0, -1});
        top = config_.size.y;
    } else {
        const float R = config_.radius - m;
        const float r2 = p.x * p.x + p.z * p.z;
        if (r2 > R * R) {
            const float r = std::sqrt(r2);
            p.x *= R / r;
            p.z *= R / r;
            normal += Vec3f{-p.x / R, 0, -p.z / R};
            moved = true;
        }
        top = config_.height;
    }
    clampAxis(p.y, m, top - m, {0, 1, 0}, {0, -1, 0});
    normal = normalized(normal);
    return moved;
}

float Container::volume() const {
    if (config_.shape == ContainerShape::Box) return config_.size.x * config_.size.y * config_.size.z;
    return std::numbers::pi_v<float> * config_.radius * config_.radius * config_.height;
}

}  // namespace mn::sph
