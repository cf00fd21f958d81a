#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "minnaert/engine/Math.h"
#include "minnaert/engine/Storage.h"

using namespace mn;

TEST_CASE("storage: add, swap-remove and permute keep every column's rows together") {
    World world;
    Table& t = world.addTable("particles");
    auto pos = t.addColumn<Vec3f>("position");
    auto id = t.addColumn<std::uint32_t>("tag");
    auto phase = t.addColumn<std::uint8_t>("phase");
    std::vector<Entity> ents;
    t.add(1000, &ents);
    REQUIRE(t.size() == 1000);
    for (std::size_t i = 0; i < t.size(); ++i) {
        pos[i] = Vec3f(float(i), float(2 * i), float(3 * i));
        id[i] = static_cast<std::uint32_t>(i);
        phase[i] = static_cast<std::uint8_t>(i % 2);
    }
    auto consistent = [&] {
        for (std::size_t r = 0; r < t.size(); ++r) {
            const std::uint32_t k = id[r];
            if (!(pos[r] == Vec3f(float(k), float(2 * k), float(3 * k)))) return false;
            if (phase[r] != k % 2) return false;
            if (t.rowOf(ents[k]) != r) return false;  // entity still finds its row
        }
        return true;
    };
    // Remove a third of the rows (swap-remove).
    std::vector<bool> removed(1000, false);
    for (std::uint32_t k = 0; k < 1000; k += 3) {
        t.remove(ents[k]);
        removed[k] = true;
    }
    CHECK(t.size() == 1000 - 334);
    for (std::uint32_t k = 0; k < 1000; ++k) CHECK(t.alive(ents[k]) == !removed[k]);
    CHECK(consistent());
    // A random permutation.
    std::vector<std::uint32_t> perm(t.size());
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
    std::vector<std::uint32_t> idsBefore(id.data(), id.data() + t.size());
    t.permute(perm);
    for (std::size_t r = 0; r < t.size(); ++r) CHECK(id[r] == idsBefore[perm[r]]);
    CHECK(consistent());
    // A column registered later gets zeroed rows and stays aligned.
    auto late = t.addColumn<float>("late");
    CHECK(late.size() == t.size());
    CHECK(std::all_of(late.data(), late.data() + late.size(), [](float v) { return v == 0.0f; }));
}

TEST_CASE("storage: the rows version changes with adds, removals and permutations only") {
    Table t("particles");
    auto x = t.addColumn<float>("x");
    const std::uint64_t v0 = t.rowsVersion();
    t.add(0);
    CHECK(t.rowsVersion() == v0);  // nothing added
    t.add(3);
    const std::uint64_t v1 = t.rowsVersion();
    CHECK(v1 != v0);
    x[1] = 2.0f;  // a column write keeps the rows
    t.reserve(100);
    t.addColumn<float>("y");
    CHECK(t.rowsVersion() == v1);
    t.removeRow(0);
    const std::uint64_t v2 = t.rowsVersion();
    CHECK(v2 != v1);
    const std::vector<std::uint32_t> swap{1, 0};
    t.permute(swap);
    CHECK(t.rowsVersion() != v2);
    // One row added and one removed: the same size, another version.
    const std::uint64_t v3 = t.rowsVersion();
    t.add(1);
    t.removeRow(0);
    CHECK(t.size() == 2);
    CHECK(t.rowsVersion() != v3);
}

TEST_CASE("storage: a freed slot is reused with a new generation") {
    Table t("bubbles");
    t.addColumn<float>("radius");
    std::vector<Entity> e;
    t.add(2, &e);
    t.remove(e[0]);
    std::vector<Entity> e2;
    t.add(1, &e2);
    CHECK(e2[0].index == e[0].index);
    CHECK(e2[0].generation == e[0].generation + 1);
    CHECK_FALSE(t.alive(e[0]));
    CHECK(t.alive(e2[0]));
    CHECK_THROWS_AS(t.rowOf(e[0]), StorageError);
}

TEST_CASE("storage: bad permutations and wrong column types are rejected") {
    Table t("t");
    t.addColumn<float>("x");
    t.add(3);
    std::vector<std::uint32_t> dup{0, 0, 1};
    CHECK_THROWS_AS(t.permute(dup), StorageError);
    std::vector<std::uint32_t> shortPerm{0, 1};
    CHECK_THROWS_AS(t.permute(shortPerm), StorageError);
    CHECK_THROWS_WITH_AS(t.column<int>("x"), doctest::Contains("another type"), StorageError);
    CHECK_THROWS_WITH_AS(t.column<float>("y"), doctest::Contains("no column 'y'"), StorageError);
}

TEST_CASE("storage: two worlds are independent") {
    World a, b;
    a.addTable("p").addColumn<float>("x");
    b.addTable("p").addColumn<float>("x");
    a.table("p").add(5);
    CHECK(a.table("p").size() == 5);
    CHECK(b.table("p").size() == 0);
    a.addResource("grid", std::make_unique<int>(42));
    CHECK(a.resource<int>("grid") == 42);
    CHECK_FALSE(b.hasResource("grid"));
}
