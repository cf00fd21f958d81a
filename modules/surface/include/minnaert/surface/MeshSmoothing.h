#pragma once
// Smoothing of an extracted liquid surface: the particles' bumps (one particle spacing
// across) go, the shape, its volume and its thin parts stay.
//
// Taubin's lambda|mu smoothing (Taubin 1995, "A signal processing approach to fair surface
// design"): each iteration moves every vertex towards the mean of its edge neighbours by
// lambda, then away by mu (mu < -lambda < 0), a low-pass filter of the mesh that does not
// shrink it the way plain Laplacian smoothing does. Each vertex's steps are scaled by a
// weight in [0, 1] (weighted Laplacian smoothing, Loeschner et al. 2023, "Weighted
// Laplacian smoothing for surface reconstruction of particle-based fluids", as in
// splashsurf): 1 on the surface of bulk liquid, falling to 0 on thin sheets, filaments
// and small drops, which are then kept as Marching Cubes made them. Normals are then the
// area-weighted normals of the smoothed triangles, so shading follows the smoothed shape
// (blended with the incoming normals by 1 - weight), averaged with their neighbours'
// normalIterations times (also weighted).
//
// Jacobi updates from a copy (the same mesh on any thread count); vertices are moved in
// parallel on the job system.
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/surface/Mesh.h"

namespace mn::surface {

struct SmoothingSettings {
    int iterations = 0;     // lambda|mu pairs; 0: off
    float lambda = 0.5f;    // Taubin 1995 (pass band about 0.1 with mu below)
    float mu = -0.53f;
    int normalIterations = 0;  // then this many neighbour averages of the normals
};

class MeshSmoother {
public:
    // Smooths mesh in place; weights (one per vertex, in [0, 1]) scale each vertex's steps,
    // empty: 1 everywhere. Recomputes the normals from the smoothed triangles.
    void smooth(JobSystem& jobs, Mesh& mesh, std::span<const float> weights, const SmoothingSettings& s);

private:
    // Edge neighbours of every vertex (CSR), rebuilt per call.
    std::vector<std::uint32_t> begin_, adjacency_, fill_;
    std::vector<Vec3f> scratch_;
    std::vector<Vec3f> incoming_;  // the normals the mesh came with
};

}  // namespace mn::surface
