#include "Scenes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mn::bench {

using nlohmann::json;

const std::vector<std::string>& sceneNames() {
    static const std::vector<std::string> names{"tank", "dambreak", "bubble", "drop", "rest"};
    return names;
}

namespace {

struct Geometry {
    double sx, sy, sz;                  // container size [m]
    double bx0, bx1, by1, bz0, bz1;     // liquid block (floor at y = 0)
    double airY = 0, airR = 0;          // air ball (bubble)
    double dropY = 0, dropR = 0, dropV = 0;  // drop
};

json readSceneFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("bench_sweep: cannot read scene file '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    try {
        return json::parse(text.str());
    } catch (const json::exception& e) {
        throw std::runtime_error("bench_sweep: scene file '" + path + "' is not valid JSON: " + e.what());
    }
}

// A scene file's container and the bounding box of its box fluid blocks.
Geometry fileGeometry(const json& scene, const std::string& path) {
    const json& c = scene.value("container", json::object());
    if (!c.contains("size") || !c["size"].is_array() || c["size"].size() != 3)
        throw std::runtime_error("bench_sweep: scene file '" + path + "' has no container.size [x, y, z]");
    Geometry g{c["size"][0].get<double>(), c["size"][1].get<double>(), c["size"][2].get<double>(),
               INFINITY, -INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (const json& b : scene.value("fluid", json::array())) {
        const std::string shape = b.value("shape", std::string("box"));
        if (shape == "sphere" && b.contains("center") && b.contains("radius")) {  // its bounding box
            const double r = b["radius"].get<double>();
            g.bx0 = std::min(g.bx0, b["center"][0].get<double>() - r);
            g.bx1 = std::max(g.bx1, b["center"][0].get<double>() + r);
            g.by1 = std::max(g.by1, b["center"][1].get<double>() + r);
            g.bz0 = std::min(g.bz0, b["center"][2].get<double>() - r);
            g.bz1 = std::max(g.bz1, b["center"][2].get<double>() + r);
            continue;
        }
        if (shape != "box") continue;
        g.bx0 = std::min(g.bx0, b["min"][0].get<double>());
        g.bx1 = std::max(g.bx1, b["max"][0].get<double>());
        g.by1 = std::max(g.by1, b["max"][1].get<double>());
        g.bz0 = std::min(g.bz0, b["min"][2].get<double>());
        g.bz1 = std::max(g.bz1, b["max"][2].get<double>());
    }
    if (!(g.bx1 > g.bx0))
        throw std::runtime_error("bench_sweep: scene file '" + path + "' has no box or sphere fluid block");
    // The first drop (its kinetic energy and speed belong to the energy budget).
    const json drops = scene.value("drops", json::array());
    if (drops.is_array() && !drops.empty() && drops[0].is_object()) {
        const json& d = drops[0];
        g.dropR = d.value("radius", 0.0);
        if (d.contains("center") && d["center"].is_array() && d["center"].size() == 3) g.dropY = d["center"][1].get<double>();
        if (d.contains("velocity") && d["velocity"].is_array() && d["velocity"].size() == 3)
            g.dropV = d["velocity"][1].get<double>();
    }
    return g;
}

Geometry geometry(const CaseSpec& s);

bool hasScene(const CaseSpec& s) { return !s.sceneFile.empty() || !s.sceneObject.is_null(); }
// The scene of a case that names one (file or object); its label for messages.
json givenScene(const CaseSpec& s) { return s.sceneObject.is_null() ? readSceneFile(s.sceneFile) : s.sceneObject; }
std::string sceneLabel(const CaseSpec& s) { return s.sceneObject.is_null() ? s.sceneFile : "bench_sweep:" + s.scene; }

Geometry geometry(const std::string& scene) {
    if (scene == "tank") return {0.10, 0.15, 0.10, -0.05, 0.05, 0.10, -0.05, 0.05};
    if (scene == "dambreak") return {0.30, 0.15, 0.06, -0.15, -0.07, 0.10, -0.03, 0.03};
    if (scene == "bubble") {
        Geometry g{0.08, 0.12, 0.08, -0.04, 0.04, 0.10, -0.04, 0.04};
        g.airY = 0.035;
        g.airR = 0.015;
        return g;
    }
    if (scene == "rest") {
        Geometry g{0.12, 0.16, 0.12, -0.06, 0.06, 0.08, -0.06, 0.06};
        g.airY = 0.03;
        g.airR = 0.015;
        return g;
    }
    if (scene == "drop") {
        Geometry g{0.12, 0.12, 0.12, -0.06, 0.06, 0.05, -0.06, 0.06};
        g.dropY = 0.09;
        g.dropR = 0.012;
        g.dropV = -1.5;
        return g;
    }
    std::string valid;
    for (const auto& n : sceneNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("bench_sweep: unknown scene '" + scene + "' (valid: " + valid + ")");
}

Geometry geometry(const CaseSpec& s) {
    return !hasScene(s) ? geometry(s.scene) : fileGeometry(givenScene(s), sceneLabel(s));
}

double liquidDensity(const CaseSpec& s) {
    if (!hasScene(s)) return kLiquidRestDensity;
    return givenScene(s).value("liquid", json::object()).value("restDensity", kLiquidRestDensity);
}

double airDensity(const CaseSpec& s) {
    return s.densityRatio > 0 ? kLiquidRestDensity / s.densityRatio : kAirRestDensity;
}

}  // namespace

json sceneJson(const CaseSpec& s) {
    if (!(s.spacing > 0) || !(s.duration > 0) || !(s.dtFactor > 0))
        throw std::invalid_argument("bench_sweep: spacing, duration and dtFactor must be positive");
    if (hasScene(s)) {
        json scene = givenScene(s);
        fileGeometry(scene, sceneLabel(s));  // checks the container and blocks
        scene["spacing"] = s.spacing;
        if (!scene.contains("solver") || !scene["solver"].is_object()) scene["solver"] = json::object();
        // Keys that only one method reads would be a scene error for another.
        if (scene["solver"].value("method", std::string("dfsph")) != s.solver) scene["solver"] = json::object();
        scene["solver"]["method"] = s.solver;
        if (s.fixedStep > 0)
            scene["timeStep"] = {{"mode", "fixed"}, {"dt", s.fixedStep}, {"trustFixed", true}, {"max", 1.0}};
        return scene;
    }
    const Geometry g = geometry(s.scene);
    json scene;
    scene["spacing"] = s.spacing;
    scene["solver"] = {{"method", s.solver}};
    scene["container"] = {{"shape", "box"}, {"size", {g.sx, g.sy, g.sz}}, {"closed", true}};
    scene["liquid"] = {{"restDensity", kLiquidRestDensity}};
    scene["fluid"] = json::array({json{{"shape", "box"},
                                       {"min", {g.bx0, 0.0, g.bz0}},
                                       {"max", {g.bx1, g.by1, g.bz1}}}});
    if (s.fixedStep > 0)
        scene["timeStep"] = {{"mode", "fixed"}, {"dt", s.fixedStep}, {"trustFixed", true}, {"max", 1.0}};
    if (g.dropR > 0)
        scene["drops"] = json::array(
            {json{{"center", {0.0, g.dropY, 0.0}}, {"radius", g.dropR}, {"velocity", {0.0, g.dropV, 0.0}}, {"time", 0.0}}});
    const bool twoPhase = s.air && (s.scene == "bubble" || s.scene == "drop" || s.scene == "rest");
    if (twoPhase) {
        json air{{"enabled", true}, {"restDensity", airDensity(s)}};
        if (g.airR > 0) air["blocks"] = json::array({json{{"shape", "sphere"}, {"center", {0.0, g.airY, 0.0}}, {"radius", g.airR}}});
        if (s.scene == "drop" || s.scene == "rest") air["entrainment"] = {{"enabled", true}};
        scene["air"] = air;
    }
    return scene;
}

EnergyBudget sceneBudget(const CaseSpec& s) {
    const Geometry g = geometry(s);
    EnergyBudget b;
    const double liquidVolume = (g.bx1 - g.bx0) * g.by1 * (g.bz1 - g.bz0);
    const double dropVolume = 4.0 / 3.0 * std::numbers::pi * g.dropR * g.dropR * g.dropR;
    b.mass = liquidDensity(s) * (liquidVolume + dropVolume);
    b.gravity = 9.81;
    b.height = g.sy;
    b.initialKinetic = 0.5 * kLiquidRestDensity * dropVolume * g.dropV * g.dropV;
    b.initialMaxSpeed = std::abs(g.dropV);
    return b;
}

double fluidHeight(const CaseSpec& spec) { return geometry(spec).by1; }
double liquidVolume(const CaseSpec& spec) {
    const Geometry g = geometry(spec);
    return (g.bx1 - g.bx0) * g.by1 * (g.bz1 - g.bz0);
}
double containerLength(const CaseSpec& spec) { return geometry(spec).sx; }

}  // namespace mn::bench
