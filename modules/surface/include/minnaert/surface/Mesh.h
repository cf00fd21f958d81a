#pragma once
// The liquid surface as an indexed triangle mesh (output of surface extraction,
// input of the renderer).
//
// positions[i] and normals[i] describe vertex i (world space, metres; normals
// unit length, pointing out of the liquid, from the field gradient (thesis
// eq. 3.22), or from the smoothed triangles after MeshSmoothing). indices holds
// three vertex indices per triangle, counter-clockwise seen from outside (the
// side normals point to). Vertices are welded: one per
// Marching Cubes grid edge, so neighbouring triangles share them.
#include <cstdint>
#include <vector>

#include "minnaert/engine/Math.h"

namespace mn::surface {

struct Mesh {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;
    std::vector<uint32_t> indices;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }
    void clear() {
        positions.clear();
        normals.clear();
        indices.clear();
    }
};

}  // namespace mn::surface
