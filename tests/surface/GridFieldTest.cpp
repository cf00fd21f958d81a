// The field read through a published neighbour grid (Particles::grid, engine/PointGrid.h)
// against the extractor's own block binning, the reference: the same mesh up to the order
// of the field's sums, for grids of any cell size, built before the particles moved.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/PointGrid.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/surface/SurfaceExtractor.h"

#include "SurfaceTestUtil.h"

using namespace mn;
using namespace mn::surface;

namespace {

// A grid in the layout PointGrid.h describes (that of sph::NeighbourGrid): cells of edge h
// from 1.5 cells below the points' lower bound, one padding cell above, points sorted by
// cell, then x, then index.
struct TestGrid {
    std::vector<std::uint32_t> begin, rows;
    std::vector<Vec3f> built;
    PointGridView view;

    TestGrid(const Table& table, const std::vector<Vec3f>& points, float h) {
        Vec3f lo = points[0], hi = points[0];
        for (const Vec3f& p : points)
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], p[a]);
                hi[a] = std::max(hi[a], p[a]);
            }
        view.origin = lo - Vec3f{1.5f * h, 1.5f * h, 1.5f * h};
        for (int a = 0; a < 3; ++a) view.dims[a] = int(std::floor((hi[a] - view.origin[a]) / h)) + 2;
        const std::size_t cells = std::size_t(view.dims[0]) * view.dims[1] * view.dims[2];
        std::vector<std::uint32_t> cellOf(points.size());
        begin.assign(cells + 1, 0);
        for (std::size_t i = 0; i < points.size(); ++i) {
            int c[3];
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(int(std::floor((points[i][a] - view.origin[a]) / h)), 1, view.dims[a] - 2);
            cellOf[i] = view.cellIndex(c[0], c[1], c[2]);
            ++begin[cellOf[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c) begin[c + 1] += begin[c];
        std::vector<std::uint32_t> cursor(begin.begin(), begin.end() - 1);
        rows.resize(points.size());
        built.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) rows[cursor[cellOf[i]]++] = std::uint32_t(i);
        for (std::size_t c = 0; c < cells; ++c)
            std::sort(rows.begin() + begin[c], rows.begin() + begin[c + 1], [&](std::uint32_t a, std::uint32_t b) {
                return points[a].x < points[b].x || (points[a].x == points[b].x && a < b);
            });
        for (std::size_t k = 0; k < points.size(); ++k) built[k] = points[rows[k]];
        view.table = &table;
        view.cellSize = h;
        view.cellBegin = begin;
        view.sortedRows = rows;
        view.builtPositions = built;
        view.rowsVersion = table.rowsVersion();
    }
};

// Largest vertex difference relative to the mesh's extent, and whether the indices agree.
struct Compare {
    bool sameTriangles = false;
    double position = 0, normal = 0;
};
Compare compare(const Mesh& a, const Mesh& b) {
    Compare c;
    c.sameTriangles = a.indices == b.indices && a.positions.size() == b.positions.size();
    if (!c.sameTriangles) return c;
    double extent = 0;
    for (const Vec3f& p : a.positions) extent = std::max(extent, double(length(p)));
    for (std::size_t v = 0; v < a.positions.size(); ++v) {
        c.position = std::max(c.position, double(length(a.positions[v] - b.positions[v])) / extent);
        c.normal = std::max(c.normal, double(length(a.normals[v] - b.normals[v])));
    }
    return c;
}

}  // namespace

TEST_CASE("the field through a moved-since neighbour grid gives the binned mesh within 1e-6") {
    const float s = 0.01f;
    Settings st;
    st.particleSpacing = s;
    st.supportRadius = 2 * s;
    st.cellSize = s;
    st.smoothing = 16;
    // A jittered ball off the origin (blocks cut it on every axis), a liquid slab under it,
    // and air rows among them (they make no surface; the grid holds them).
    std::vector<Vec3f> built = test::particleSphere({0.031f, 0.227f, -0.113f}, 0.09f, s, 0.25f);
    for (const Vec3f& p : test::particleBlock({-0.12f, 0.0f, -0.25f}, 24, 6, 24, s)) built.push_back(p);
    const std::size_t n = built.size();
    std::vector<std::uint8_t> liquid(n, 1);
    for (std::size_t i = 0; i < n; i += 11) liquid[i] = 0;
    // The particles move after the grid's build by up to 0.4 h (the step's CFL bound).
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.23f * 2 * s, 0.23f * 2 * s);
    std::vector<Vec3f> now(built);
    for (Vec3f& p : now) p += Vec3f{u(rng), u(rng), u(rng)};
    Table table("particles");
    table.add(n);

    TbbJobSystem jobs(2);
    Particles in;
    in.positions = now;
    in.liquid = liquid;
    Mesh binned;
    // Without smoothing (the Marching Cubes mesh of the field) and with the scenes' 16 passes.
    for (const int smoothing : {0, 16}) {
    st.smoothing = smoothing;
    SurfaceExtractor reference(st);
    in.grid = nullptr;
    reference.extract(jobs, in, binned);
    REQUIRE_FALSE(reference.stats().usedGrid);
    REQUIRE(binned.triangleCount() > 1000);

    // Cells of the SPH support (R), smaller than R (a block's query spans more cells) and larger.
    for (const float h : {2 * s, 1.3f * s, 3.1f * s}) {
        CAPTURE(smoothing);
        CAPTURE(h);
        TestGrid grid(table, built, h);
        in.grid = &grid.view;
        SurfaceExtractor viaGrid(st);
        Mesh mesh;
        viaGrid.extract(jobs, in, mesh);
        CHECK(viaGrid.stats().usedGrid);
        CHECK(viaGrid.stats().gridMotion > 0.3f * s);
        CHECK(viaGrid.stats().gridMotion < 0.9f * s);
        CHECK(viaGrid.stats().sampledBlocks == reference.stats().sampledBlocks);
        const Compare c = compare(binned, mesh);
        REQUIRE(c.sameTriangles);
        std::printf("smoothing %2d, grid cell %.1f spacings: %zu triangles, largest vertex difference %.2e of "
                    "the extent, normal %.2e\n", smoothing, double(h / s), mesh.triangleCount(), c.position, c.normal);
        CHECK(c.position < 1e-6);
        CHECK(c.normal < 2e-5);  // unit normals: the gradient's direction, a little more sensitive
        // Any thread count: bit for bit.
        SerialJobSystem one;
        Mesh serial;
        viaGrid.extract(one, in, serial);
        CHECK(serial.positions == mesh.positions);
        CHECK(serial.indices == mesh.indices);
    }
    }

    // Rows added since the build: the view is stale, the extractor bins (bit for bit the reference).
    TestGrid grid(table, built, 2 * s);
    table.add(1);
    table.removeRow(n);
    REQUIRE(table.size() == n);
    CHECK_FALSE(grid.view.current());
    in.grid = &grid.view;
    SurfaceExtractor stale(st);
    Mesh mesh;
    stale.extract(jobs, in, mesh);
    CHECK_FALSE(stale.stats().usedGrid);
    CHECK(mesh.positions == binned.positions);
    CHECK(mesh.indices == binned.indices);
}

TEST_CASE("the field through a neighbour grid rejects a particle gone non-finite since the build") {
    const float s = 0.01f;
    Settings st;
    st.particleSpacing = s;
    st.supportRadius = 2 * s;
    st.cellSize = s;
    std::vector<Vec3f> built = test::particleBlock({0, 0, 0}, 6, 6, 6, s);
    Table table("particles");
    table.add(built.size());
    TestGrid grid(table, built, 2 * s);
    std::vector<Vec3f> now(built);
    now[17].y = std::nanf("");
    Particles in;
    in.positions = now;
    in.grid = &grid.view;
    SerialJobSystem jobs;
    SurfaceExtractor ex(st);
    Mesh mesh;
    CHECK_THROWS_WITH_AS(ex.extract(jobs, in, mesh), doctest::Contains("particle 17 is not finite"),
                         std::invalid_argument);
}
