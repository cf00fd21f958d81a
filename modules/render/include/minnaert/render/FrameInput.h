#pragma once
// What the renderer draws in one frame, as views (spans) into data owned by
// the caller: nothing here depends on the SPH or surface modules' types.
// The spans must stay valid during Renderer::render only; the renderer copies
// them to the GPU.
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "minnaert/engine/Math.h"

namespace mn::render {

// Liquid surface, indexed triangles (counter-clockwise seen from outside),
// normals pointing out of the liquid, one per position.
struct MeshView {
    std::span<const Vec3f> positions;   // [m]
    std::span<const Vec3f> normals;     // unit, outward
    std::span<const std::uint32_t> indices;  // 3 per triangle
    bool empty() const { return indices.empty(); }
};
// Adapter for any mesh with positions/normals/indices vectors
// (mn::surface::Mesh), without making this module depend on it.
template <class M>
MeshView makeMeshView(const M& mesh) {
    return {std::span<const Vec3f>(mesh.positions), std::span<const Vec3f>(mesh.normals),
            std::span<const std::uint32_t>(mesh.indices)};
}

// Debug particle view: point sprites shaded as small spheres.
struct ParticleView {
    std::span<const Vec3f> positions;  // [m]
    std::span<const Vec3f> colors;     // linear RGB [0, 1]; empty: one colour for all
    float radius = 0.005f;             // sprite radius [m]
};

// Bubbles inside the liquid, one sphere per bubble.
struct BubbleView {
    std::span<const Vec3f> centers;  // [m]
    std::span<const float> radii;    // [m], same size as centers
};

// Diffuse particles above and on the surface (spray, foam): white translucent sprites.
struct SprayView {
    std::span<const Vec3f> positions;  // [m]
    std::span<const float> opacity;    // [0, 1], one per position; empty: 0.6 for all
    float radius = 0.0015f;            // sprite radius [m]
    float depthBias = 0;               // [m] drawn this much nearer the eye (foam on the surface)
};

enum class ContainerShape { None, Box, Cylinder };
// The container in its local frame, placed by transform (local -> world):
// box: centred at the origin with halfExtents; cylinder: axis y, centred at
// the origin, given radius and height (full).
struct ContainerView {
    ContainerShape shape = ContainerShape::None;
    Vec3f halfExtents{0.5f, 0.5f, 0.5f};  // [m], box
    float radius = 0.5f;                  // [m], cylinder
    float height = 1.0f;                  // [m], cylinder
    bool open = true;                     // no lid (top face not drawn)
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
};

struct FrameInput {
    MeshView surface;
    ParticleView particles;
    BubbleView bubbles;
    SprayView spray;
    ContainerView container;
};

}  // namespace mn::render
