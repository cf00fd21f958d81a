// Validation case "impact" (bench_sweep --only validation --scenes impact): drop
// impacts on a pool in Froude-Weber space, Fr = V^2 / (g d), We = rho V^2 d / sigma
// (d the drop diameter, V its speed at contact), against the regular-entrainment band
// of Oguz & Prosperetti 1990 (JFM 219, 143), 41.3 Fr^0.179 <= We <= 48.3 Fr^0.247,
// and the regimes Pumphrey & Elmore 1990 (JFM 220, 539) observed: below the band no
// bubble, in it one small bubble a drop, above it irregular entrainment (bubbles from
// the splash's details) and, in a narrow range, large bubbles (the crater closes).
// Three parts, each row one run of the real modules (CaseRunner: SPH + two-phase air
// life cycle + bubble clustering, tracking and the sub-grid model every frame):
//   resolved  water and air at 20 C: does the SPH close liquid over air (a void the
//             life cycle fills with air, or hands over as a sub-grid bubble) after the
//             drop's contact? 4 and 6 cm drops at 1.5-5 m/s at 1 cm spacing, one of them
//             at 15 and 7.5 mm; and a 1 mm drop below, in and above the band at 0.25 mm
//             (4 spacings across; frames of 0.5 ms). At real-time spacings (5-20 mm) a
//             drop is at least 2 cm across, so We = Bo Fr with Bo = rho g d^2 / sigma
//             >= 54: above the band wherever Fr > 0.86.
//   pool      the same pool with no drop, as long: the void count of its noise.
//   pipeline  the end-to-end path (SPH drop -> SubgridBubbles' impact detection -> its
//             regime -> events) at set (Fr, We) below, in and above the band: a scaled
//             analogue whose gravity (the scene's) and medium surface tension (the
//             bubbles module's acoustics.medium) put a 5 cm drop at 2 m/s at the wanted
//             numbers. It checks the detection's measured V, d and so Fr, We against
//             the set ones, and that the regime fired is the band's; it is not a
//             validation of the band, which the model encodes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <utility>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CaseRunner.h"
#include "Sections.h"
#include "minnaert/sph/Simulation.h"

namespace mn::bench {

ImpactBand impactBand(double froude) {
    // Oguz & Prosperetti 1990; Prosperetti & Oguz 1993 (Annu. Rev. Fluid Mech. 25, 577).
    return {41.3 * std::pow(froude, 0.179), 48.3 * std::pow(froude, 0.247)};
}

const char* impactBandRegion(double froude, double weber) {
    const ImpactBand b = impactBand(froude);
    return weber < b.lower ? "below" : weber <= b.upper ? "in" : "above";
}

namespace {

constexpr double kRho = kLiquidRestDensity;
constexpr double kWaterSigma = 0.0728;  // [N/m] water-air at 20 C

struct ImpactSetup {
    std::string part;        // resolved | pool | pipeline
    double spacing = 0.01;   // [m]
    double diameter = 0.06;  // [m] nominal drop diameter (0: no drop)
    double speed = 2;        // [m/s] at contact
    double gravity = 9.81;   // [m/s^2]
    double sigma = kWaterSigma;  // [N/m] the bubbles module's medium (the impact numbers)
    double poolWidth = 6, poolDepth = 3;  // in drop diameters
    double after = 0.35;     // [s] simulated after contact
    double settle = 0.1;     // [s] the pool settles before the drop appears
    double reference = 0.06; // [m] pool size unit for the drop-less pool
    double frame = 1.0 / 60; // [s] the per-frame systems' frame (bubbles, sub-grid detection)
};

struct Placed {
    nlohmann::json scene;
    double contact = 0;  // [s] free-fall contact time
    double duration = 0;
};

// A box pool poolWidth x poolWidth d wide, poolDepth d deep, closed, with the drop
// appearing after `settle` with its bottom max(6 spacings, 2.5 frames of flight) above
// the surface, its initial speed set so that it reaches the surface at `speed` (free fall).
// The SPH's air has water's surface tension; `sigma` is the bubbles module's medium.
Placed placeImpact(const ImpactSetup& s) {
    const double unit = s.diameter > 0 ? s.diameter : s.reference;
    const double W = s.poolWidth * unit, D = s.poolDepth * unit;
    // Room above: the drop's start and the splash (half the free-fall height of V, at most 4 d).
    const double start = std::max(6 * s.spacing, 2.5 * s.frame * s.speed) + unit;
    const double H = D + start + std::clamp(0.5 * s.speed * s.speed / (2 * s.gravity), unit, 4 * unit);
    nlohmann::json scene;
    scene["name"] = "impact";
    scene["spacing"] = s.spacing;
    scene["gravity"] = {0.0, -s.gravity, 0.0};
    scene["solver"] = {{"method", "dfsph"}};
    scene["container"] = {{"shape", "box"}, {"size", {W, H, W}}, {"closed", true}};
    scene["liquid"] = {{"restDensity", kRho}, {"viscosity", 0.001}};
    scene["fluid"] = nlohmann::json::array(
        {nlohmann::json{{"shape", "box"}, {"min", {-W / 2, 0.0, -W / 2}}, {"max", {W / 2, D, W / 2}}}});
    scene["air"] = {{"enabled", true}, {"restDensity", kAirRestDensity}, {"viscosity", 1.81e-5},
                    {"surfaceTension", kWaterSigma}};
    scene["acoustics"] = {{"medium", {{"surfaceTension", s.sigma}}}};
    Placed p;
    if (s.diameter > 0) {
        // The drop's bottom starts three detection cells (2 spacings each) above the surface,
        // and at least 2.5 frames of flight: the sub-grid model sees it apart from the pool
        // for two frames before it joins.
        const double gap = std::max(6 * s.spacing, 2.5 * s.frame * s.speed);
        const double v0sq = s.speed * s.speed - 2 * s.gravity * gap;
        if (!(v0sq > 0))
            throw std::invalid_argument("impact: a drop at " + std::to_string(s.speed) +
                                        " m/s cannot reach the surface from " + std::to_string(gap) + " m");
        const double v0 = std::sqrt(v0sq);
        scene["drops"] = nlohmann::json::array({nlohmann::json{{"center", {0.0, D + gap + s.diameter / 2, 0.0}},
                                                               {"radius", s.diameter / 2},
                                                               {"velocity", {0.0, -v0, 0.0}},
                                                               {"time", s.settle}}});
        // A drop up to about 12 particles across (1000 particles) is a "drop" to the detection.
        scene["bubbles"] = {{"subgrid", {{"maxDropParticles", 1000}}}};
        p.contact = s.settle + (s.speed - v0) / s.gravity;
    } else {
        p.contact = s.settle;
    }
    p.scene = scene;
    p.duration = p.contact + s.after;
    return p;
}

}  // namespace

CsvTable runImpactValidation(const SweepOptions& o) {
    CsvTable T({"part", "frame", "spacing", "diameter", "particles_across", "speed", "gravity", "sigma", "froude",
                "weber", "band", "reference", "particles", "verdict", "cost_2t", "contact_time", "air_created",
                "voids_handed_over", "max_voids", "first_entrainment", "air_depth", "air_radius", "air_early",
                "entrained", "entrained_later", "impacts", "speed_measured", "diameter_measured", "froude_measured", "weber_measured", "regime_measured", "spawned",
                "weber_log_error", "froude_log_error", "agrees", "is_default", "reason"});
    std::vector<ImpactSetup> runs;
    auto resolved = [&](double s, double d, double v) {
        ImpactSetup u;
        u.part = "resolved";
        u.spacing = s, u.diameter = d, u.speed = v;
        runs.push_back(u);
    };
    // The pool of an impact run with no drop, as long (settle + flight + after).
    auto pool = [&](double s, double unit, double settle, double after, double frame) {
        ImpactSetup u;
        u.part = "pool";
        u.spacing = s, u.diameter = 0, u.reference = unit, u.settle = settle, u.after = after, u.frame = frame;
        runs.push_back(u);
    };
    // Pipeline: a 5 cm drop at 2 m/s; gravity and medium sigma from the set (Fr, We).
    auto pipeline = [&](double s, double fr, double we) {
        ImpactSetup u;
        u.part = "pipeline";
        u.spacing = s, u.diameter = 0.05, u.speed = 2.0;
        u.gravity = u.speed * u.speed / (fr * u.diameter);
        u.sigma = kRho * u.speed * u.speed * u.diameter / we;
        u.poolWidth = 4, u.poolDepth = 1.5, u.after = 0.05, u.settle = 0.05;
        runs.push_back(u);
    };
    auto pipelineRow = [&](double s, double fr, std::initializer_list<double> weFactors) {
        const ImpactBand b = impactBand(fr);
        for (double f : weFactors) {
            // f < 1: that fraction of the lower edge; 1..2: inside (1.5 the geometric middle); > 2: f - 2 times the upper
            const double we = f < 1 ? f * b.lower : f <= 2 ? b.lower * std::pow(b.upper / b.lower, f - 1) : (f - 2) * b.upper;
            pipeline(s, fr, we);
        }
    };
    // A 1 mm drop (4.03 m/s: rain's terminal speed, Gunn & Kinzer 1949, in the band; 2 m/s
    // below it, 6 m/s above); frames of 0.5 ms so that the detection sees it apart for two
    // frames.
    auto rain = [&](double spacing, double speed) {
        ImpactSetup u;
        u.part = "resolved";
        u.spacing = spacing, u.diameter = 0.001, u.speed = speed;
        u.after = 0.006, u.settle = 0.002, u.frame = 0.0005;
        runs.push_back(u);
    };
    if (o.quick) {
        rain(0.00025, 4.03);
        resolved(0.015, 0.06, 2.5);
        pool(0.015, 0.06, 0.1, 0.4, 1.0 / 60);
        pipelineRow(0.01, 100, {0.5, 1.5, 4.0});
    } else {
        for (double d : {0.04, 0.06})
            for (double v : {1.5, 2.5, 5.0}) resolved(0.01, d, v);
        for (double s : {0.015, 0.0075}) resolved(s, 0.06, 2.5);
        for (double v : {2.0, 4.03, 6.0}) rain(0.00025, v);
        rain(0.0002, 4.03);
        pool(0.01, 0.06, 0.1, 0.4, 1.0 / 60);
        pool(0.00025, 0.001, 0.002, 0.0075, 0.0005);
        for (double s : {0.01, 0.00714})
            for (double fr : {20.0, 200.0}) pipelineRow(s, fr, {0.5, 0.85, 1.5, 3.15, 4.0});
    }

    for (const ImpactSetup& u : runs) {
        const Placed p = placeImpact(u);
        CaseSpec spec;
        spec.scene = "impact_" + u.part;
        spec.sceneObject = p.scene;
        spec.solver = "dfsph";
        spec.spacing = u.spacing;
        spec.duration = p.duration;
        spec.bubbles = true;
        spec.subgrid = true;
        spec.frame = u.frame;
        spec.wallLimit = o.quick ? 60 : 900;
        // Where the first resolved air appears: its mean depth below the pool's surface and
        // its volume-equivalent radius, in drop diameters (the crater is about d deep).
        const bool drop = u.diameter > 0;
        double airDepth = NAN, airRadius = NAN;
        const double surface = u.poolDepth * (drop ? u.diameter : u.reference);
        // Air made by 2 d / V after contact: what the contact itself closed in (the crater
        // has barely begun; regular entrainment pinches off tens of d / V later). Counted
        // as the distinct air particles seen after the steps up to then (a void's air may
        // escape again within steps, when the void opens).
        const double early = p.contact + (drop ? 2 * u.diameter / u.speed : 0.0);
        std::set<std::pair<std::uint32_t, std::uint32_t>> seenEarly;
        const StepObserver observe = [&](const sph::Simulation& sim) {
            if (sim.time() <= early) {
                const sph::ParticleView P = sim.view();
                for (std::size_t i = 0; i < P.count; ++i)
                    if (P.phase[i] != sph::kLiquid) {
                        const Entity e = sim.table().entityAt(i);
                        seenEarly.insert({e.index, e.generation});
                    }
            }
            if (std::isfinite(airDepth)) return;
            const sph::ParticleView P = sim.view();
            double y = 0;
            std::size_t n = 0;
            for (std::size_t i = 0; i < P.count; ++i)
                if (P.phase[i] != sph::kLiquid) y += P.position[i].y, ++n;
            if (n == 0) return;
            const double unit = drop ? u.diameter : u.reference;
            airDepth = (surface - y / double(n)) / unit;
            airRadius = std::cbrt(3.0 * double(n) / (4.0 * std::numbers::pi)) * u.spacing / unit;
        };
        const CaseResult r = runCase(spec, observe);
        const double airEarly = double(seenEarly.size());
        const bool ok = r.verdict == Verdict::Stable;
        const double fr = drop ? u.speed * u.speed / (u.gravity * u.diameter) : NAN;
        const double we = drop ? kRho * u.speed * u.speed * u.diameter / u.sigma : NAN;
        const std::string band = drop ? impactBandRegion(fr, we) : "-";
        const std::string reference = !drop ? "no void (nothing moves the pool but its settling)"
                                      : band == "below" ? "no bubble"
                                      : band == "in"    ? "one small bubble (regular)"
                                                        : "irregular: splash bubbles, or none; large bubbles in a narrow range";
        // Resolved entrainment after the contact (a frame's slack: the frame that saw it).
        const bool entrained = std::isfinite(r.firstEntrainment) && r.firstEntrainment >= p.contact - spec.frame;
        // The impact the sub-grid model detected (the first: one drop a run).
        const CaseResult::Impact* im = r.impacts.empty() ? nullptr : &r.impacts.front();
        static const char* regimes[] = {"none", "regular", "irregular"};
        const std::string measured = im ? regimes[std::clamp(im->regime, 0, 2)] : "-";
        double agrees = NAN;
        if (u.part == "pipeline" && im)
            agrees = (band == "below" && im->regime == 0) || (band == "in" && im->regime == 1) ||
                     (band == "above" && im->regime == 2);
        else if (u.part == "pipeline")
            agrees = 0;  // no impact detected
        else if (u.part == "pool")
            agrees = r.airCreated == 0 && r.voidsHandedOver == 0;
        else if (band == "below")
            agrees = !entrained;
        else if (band == "in")
            agrees = entrained;
        // above the band the reference allows both outcomes: no verdict to agree with
        T.addRow({u.part, u.frame, u.spacing, drop ? u.diameter : NAN, drop ? u.diameter / u.spacing : NAN, drop ? u.speed : NAN,
                  u.gravity, u.sigma, fr, we, band, reference, double(r.particles), std::string(verdictName(r.verdict)),
                  ok ? r.costPerSimSecond : NAN, drop ? p.contact : NAN, double(r.airCreated),
                  double(r.voidsHandedOver), double(r.maxVoids), r.firstEntrainment, airDepth, airRadius, airEarly,
                  entrained ? 1.0 : 0.0, double(r.airCreated) > airEarly ? 1.0 : 0.0,
                  double(r.impacts.size()), im ? im->speed : NAN, im ? im->diameter : NAN, im ? im->froude : NAN,
                  im ? im->weber : NAN, measured, im ? double(im->spawned) : NAN,
                  im ? std::log(im->weber / we) : NAN, im ? std::log(im->froude / fr) : NAN, agrees,
                  u.part == "resolved" && u.spacing == 0.01 ? 1.0 : 0.0, r.reason});
        if (o.log) {
            char buf[320];
            std::snprintf(buf, sizeof buf,
                          "  impact %-8s s=%.4g d=%.3g V=%.3g Fr=%.3g We=%.3g (%s): %zu particles, %.3g s/s, air created %zu, "
                          "handed over %zu, impacts %zu%s%s, %s",
                          u.part.c_str(), u.spacing, u.diameter, u.speed, fr, we, band.c_str(), r.particles,
                          r.costPerSimSecond, r.airCreated, r.voidsHandedOver, r.impacts.size(),
                          im ? " measured " : "", im ? measured.c_str() : "", r.reason.c_str());
            o.log(buf);
        }
    }
    return T;
}

}  // namespace mn::bench
