#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "CaseRunner.h"
#include "Scenes.h"
#include "ValidationCases.h"
#include "minnaert/sph/PressureSolver.h"

using namespace mn::bench;

TEST_CASE("scenes: every standard case builds, an unknown one throws naming the valid ones") {
    for (const std::string& name : sceneNames()) {
        CaseSpec s;
        s.scene = name;
        const nlohmann::json j = sceneJson(s);
        CHECK(j.contains("container"));
        CHECK(j.contains("fluid"));
        CHECK(sceneBudget(s).releasable() > 0);
    }
    CaseSpec bad;
    bad.scene = "ocean";
    try {
        (void)sceneJson(bad);
        FAIL("no exception");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()).find("dambreak") != std::string::npos);
    }
    CaseSpec s;
    s.spacing = -1;
    CHECK_THROWS_AS((void)sceneJson(s), std::invalid_argument);
}

TEST_CASE("validation runs: expandRuns keeps the base and varies solver, spacing (outer) and factor") {
    const CaseSpec base{.scene = "x", .sceneFile = "x.json", .hydrostatic = true, .duration = 0.3, .wallLimit = 7};
    const std::vector<CaseSpec> runs = expandRuns(base, {{"dfsph", {0.02, 0.01}, {0.5, 1}}, {"wcsph", {0.005}, {2}}});
    REQUIRE(runs.size() == 5);
    const struct {
        const char* solver;
        double spacing, factor;
    } want[] = {{"dfsph", 0.02, 0.5}, {"dfsph", 0.02, 1}, {"dfsph", 0.01, 0.5}, {"dfsph", 0.01, 1}, {"wcsph", 0.005, 2}};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        CAPTURE(i);
        CHECK(runs[i].solver == want[i].solver);
        CHECK(runs[i].spacing == want[i].spacing);
        CHECK(runs[i].dtFactor == want[i].factor);
        CHECK(runs[i].scene == "x");
        CHECK(runs[i].sceneFile == "x.json");
        CHECK(runs[i].hydrostatic);
        CHECK(runs[i].duration == 0.3);
        CHECK(runs[i].wallLimit == 7);
    }
    CHECK(expandRuns(base, {{"dfsph", {}, {1}}}).empty());
    CHECK(spacingsOver(0.146, {10, 20}) == std::vector<double>{0.146 / 10, 0.146 / 20});
}

TEST_CASE("validation runs: each swept case's list runs its own scene file with a known solver") {
    const std::vector<std::string> solvers = mn::sph::pressureSolverNames();
    for (const bool quick : {true, false}) {
        SweepOptions o;
        o.quick = quick;
        o.sceneDir = std::string(MN_SOURCE_DIR) + "/scenes";
        const auto lists = validationRunLists(o);
        REQUIRE(lists.size() == 5);
        for (const auto& [name, runs] : lists) {
            CAPTURE(name);
            CAPTURE(quick);
            REQUIRE(!runs.empty());
            for (const CaseSpec& c : runs) {
                CHECK(std::filesystem::exists(c.sceneFile));
                CHECK(c.sceneFile == runs.front().sceneFile);
                CHECK(std::find(solvers.begin(), solvers.end(), c.solver) != solvers.end());
                CHECK(c.spacing > 0);
                CHECK(c.dtFactor > 0);
                CHECK(c.duration > 0);
            }
        }
        o.scenes = {"drop", "hydrostatic"};
        const auto picked = validationRunLists(o);
        REQUIRE(picked.size() == 2);
        CHECK(picked[0].first == "hydrostatic");
        CHECK(picked[1].first == "drop");
    }
}

TEST_CASE("the time-step factor scales the adaptive step; results do not depend on the thread count") {
    CaseSpec s;
    s.scene = "tank";
    s.solver = "wcsph";
    s.spacing = 0.02;
    s.duration = 0.05;
    s.threads = 2;
    const CaseResult one = runCase(s);
    s.dtFactor = 2;
    const CaseResult two = runCase(s);
    REQUIRE(one.verdict == Verdict::Stable);
    REQUIRE(two.verdict == Verdict::Stable);
    CHECK(two.meanDt == doctest::Approx(2 * one.meanDt).epsilon(0.15));
    CHECK(two.simulatedSeconds == doctest::Approx(one.simulatedSeconds));

    s.dtFactor = 1;
    s.threads = 1;
    const CaseResult serial = runCase(s);
    CHECK(serial.steps == one.steps);
    CHECK(serial.avgDensityError == doctest::Approx(one.avgDensityError).epsilon(1e-4));
    CHECK(serial.energyEnd == doctest::Approx(one.energyEnd).epsilon(1e-4));
}
