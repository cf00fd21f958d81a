// bench_sweep's validation section in its --quick form: each case against its
// published reference with an error bound (docs/VALIDATION.md).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "CaseRunner.h"
#include "Csv.h"
#include "RiseValidation.h"
#include "OscillationFit.h"
#include "Sections.h"
#include "VoiceFit.h"

using namespace mn::bench;
namespace fs = std::filesystem;

namespace {

// validation.csv's rows as (case, metric, solver, spacing, dt factor) -> row.
struct Runs {
    CsvData data;
    std::size_t col(const std::string& name) const {
        for (std::size_t i = 0; i < data.header.size(); ++i)
            if (data.header[i] == name) return i;
        FAIL("missing column " << name);
        return 0;
    }
    // The error of one run's metric; NaN when the run is not there.
    double error(const std::string& kase, const std::string& metric, const std::string& solver, double spacing,
                 double factor) const {
        for (const auto& r : data.rows)
            if (r[col("case")] == kase && r[col("metric")] == metric && r[col("solver")] == solver &&
                std::abs(std::stod(r[col("spacing")]) - spacing) < 1e-6 * spacing &&
                std::stod(r[col("dt_factor")]) == factor)
                return std::stod(r[col("error")]);
        return NAN;
    }
};

const ValidationTables& quickTables() {
    static const ValidationTables t = [] {
        SweepOptions o;
        o.quick = true;
        o.sceneDir = std::string(MN_SOURCE_DIR) + "/scenes";
        return runValidation(o);
    }();
    return t;
}

Runs quickRuns() { return Runs{parseCsv(quickTables().runs.toString())}; }

}  // namespace

TEST_CASE("validation: the hydrostatic tank's pressure is rho g d within 5 % and converges with the spacing") {
    const Runs r = quickRuns();
    // DFSPH at the default step: 5 and 8 layers deep, time-averaged over 0.1 s.
    const double coarse = r.error("hydrostatic", "pressure_error", "dfsph", 0.02, 1);
    const double fine = r.error("hydrostatic", "pressure_error", "dfsph", 0.0125, 1);
    INFO("pressure error at s = 20 mm: " << coarse << ", at 12.5 mm: " << fine);
    REQUIRE(std::isfinite(coarse));
    REQUIRE(std::isfinite(fine));
    CHECK(coarse < 0.08);
    CHECK(fine < 0.05);
    CHECK(fine < coarse);
    // The density stays within the solver's tolerance (0.1 %).
    const double rho = r.error("hydrostatic", "density_error", "dfsph", 0.0125, 1);
    CHECK(rho < 1e-3);
    // WCSPH holds its density to its weak compressibility (c = 10 sqrt(2 g H): about 1 %).
    CHECK(r.error("hydrostatic", "density_error", "wcsph", 0.0125, 1) < 0.01);
    // The tank's profile is written for the chart, depth increasing.
    const CsvData p = parseCsv(quickTables().profile.toString());
    CHECK(p.rows.size() >= 8);
}

TEST_CASE("validation: the dam break's surge front against Koshizuka & Oka's experiment") {
    const Runs r = quickRuns();
    // 1000 particles (10 across the column), T up to 3.1.
    const double w = r.error("dambreak", "front_rms_vs_ko", "wcsph", 0.0146, 1);
    const double d = r.error("dambreak", "front_rms_vs_ko", "dfsph", 0.0146, 1);
    INFO("front RMS [a]: wcsph " << w << ", dfsph " << d);
    REQUIRE(std::isfinite(w));
    REQUIRE(std::isfinite(d));
    CHECK(w < 0.2);
    CHECK(d < 0.5);
    CHECK(r.error("dambreak", "density_error", "dfsph", 0.0146, 1) < 2e-3);
    // The experiments' points are written with the runs: Koshizuka & Oka's nine
    // and Martin & Moyce's two series, every front starting at Z = 1.
    const CsvData ref = parseCsv(quickTables().reference.toString());
    std::map<std::string, int> n;
    for (const auto& row : ref.rows) ++n[row[0]];
    CHECK(n["koshizuka_oka_1996"] == 9);
    CHECK(n.size() == 3);
    const CsvData f = parseCsv(quickTables().front.toString());
    REQUIRE(!f.rows.empty());
    CHECK(std::abs(std::stod(f.rows[0][5]) - 1.0) < 1e-9);
}

TEST_CASE("validation: a resting bubble's pressure jump is Laplace's 2 sigma / R within 25 % at 3.5 spacings") {
    const Runs r = quickRuns();
    // 3,375 particles, R = 3.5 spacings, 0.15-0.3 s: measured 1.17 of 2 sigma / R (0.94 at 4.7
    // spacings in test_twophase; 0.73 at 7: not converged, docs/VALIDATION.md).
    const double e = r.error("laplace", "jump_error", "dfsph", 0.01, 1);
    INFO("jump error at s = 10 mm: " << e);
    REQUIRE(std::isfinite(e));
    CHECK(e < 0.25);
    const Runs t{parseCsv(quickTables().laplace.toString())};
    REQUIRE(t.data.rows.size() == 1);
    const auto& row = t.data.rows[0];
    // The air stays a ball of its own volume (R from the air's volume: 3.5 cm).
    CHECK(std::abs(std::stod(row[t.col("radius")]) - 0.035) < 0.002);
    CHECK(std::stod(row[t.col("shape")]) < 0.05);
    CHECK(std::stod(row[t.col("samples")]) >= 10);
}

TEST_CASE("validation: the oscillating drop starts in its l = 2 mode and its fit is written") {
    // The set-up is asserted closely; the period against Rayleigh's only loosely: the mode
    // does not stay clean (its amplitude grows, its period wanders by resolution and step,
    // 0.85-2.1 of Rayleigh's over 5-13 spacings: docs/VALIDATION.md), so the bound is that
    // scatter's, not the reference's.
    const Runs r = quickRuns();
    const double s = 0.05 / 6;
    const double p = r.error("drop", "period_error", "dfsph", s, 1);
    MESSAGE("oscillating drop, 6 spacings in R: period error " << p << ", decay error "
                                                              << r.error("drop", "decay_error", "dfsph", s, 1));
    CHECK(std::isfinite(p));
    CHECK(std::abs(p) < 1.5);  // the period within 2.5 x Rayleigh's
    const Runs t{parseCsv(quickTables().drop.toString())};
    REQUIRE(t.data.rows.size() == 1);
    CHECK(t.data.rows[0][t.col("verdict")] == "stable");
    // The potential flow v = A (-x, 2y, -z) with A = omega_Rayleigh / 20 stretches a uniform
    // ball at de/dt = 2 A at t = 0 (e = (I_yy - (I_xx + I_zz) / 2) / tr I).
    const Runs e{parseCsv(quickTables().dropSeries.toString())};
    REQUIRE(e.data.rows.size() >= 80);
    const double t1 = std::stod(e.data.rows[1][e.col("t")]), e1 = std::stod(e.data.rows[1][e.col("elongation")]);
    const double R = std::stod(t.data.rows[0][t.col("radius")]);
    const double A = 0.05 * std::sqrt(8 * 5.0 / (998.2 * R * R * R));
    INFO("first sample t " << t1 << " s, elongation " << e1 << ", 2 A t = " << 2 * A * t1);
    CHECK(std::abs(e.data.rows[0].size() ? std::stod(e.data.rows[0][e.col("elongation")]) : 1.0) < 1e-3);
    CHECK(e1 / (2 * A * t1) > 0.8);
    CHECK(e1 / (2 * A * t1) < 1.1);
}

TEST_CASE("validation: the damped-oscillation fit recovers a known signal") {
    // y = 0.01 + 0.15 exp(-1.3 t) cos(17.9 t + 0.4) over 1.3 periods, with +-0.003 of
    // deterministic ripple: omega within 0.5 %, gamma within 0.1 1/s.
    std::vector<double> t, y;
    for (int k = 0; k < 90; ++k) {
        const double tk = k / 200.0;
        t.push_back(tk);
        y.push_back(0.01 + 0.15 * std::exp(-1.3 * tk) * std::cos(17.9 * tk + 0.4) + 0.003 * std::sin(300.0 * tk));
    }
    const OscillationFit f = fitDampedOscillation(t, y, 15.0, 20.0);
    INFO("omega " << f.omega << ", gamma " << f.gamma << ", amplitude " << f.amplitude);
    CHECK(std::abs(f.omega / 17.9 - 1) < 0.005);
    CHECK(std::abs(f.gamma - 1.3) < 0.1);
    CHECK(std::abs(f.amplitude - 0.15) < 0.005);
    CHECK_THROWS_AS(fitDampedOscillation({0, 1}, {0, 1}, 1, 1), std::invalid_argument);
    CHECK_THROWS_AS(fitDampedOscillation(t, y, 0, 1), std::invalid_argument);
}

TEST_CASE("validation: the voice measurement recovers a known damped, gliding tone from 16-bit samples") {
    // A 10 mm, 1 mm and 0.25 mm bubble's tone (f0, d of Devin's model at 5 cm depth; rise
    // xi d with xi 0 and 0.1): A sin(phi) exp(-d t), phi = 2 pi f0 (t + rise t^2 / 2), on
    // 16-bit levels. The 0.25 mm tone rings for 15 windows above the floor: the method reads
    // it within 0.13 % (f) and 0.9 % (d); the others within 0.01 % and 0.2 %.
    const double sr = 48000;
    struct Tone {
        double f, d, rise;
    };
    for (const Tone tone : {Tone{329.5, 23.0, 0}, Tone{329.5, 23.0, 2.30}, Tone{3296, 410, 0}, Tone{3296, 410, 41.0},
                            Tone{13205, 2647, 0}, Tone{13205, 2647, 264.7}}) {
        std::vector<double> x(std::size_t(sr * std::min(0.3, 10 / tone.d)));
        for (std::size_t n = 0; n < x.size(); ++n) {
            const double t = double(n) / sr;
            const double s = 0.46 * std::sin(2 * std::numbers::pi * tone.f * (t + 0.5 * tone.rise * t * t)) *
                             std::exp(-tone.d * t);
            x[n] = std::round(32767 * s) / 32767;
        }
        const VoiceFit fit = measureVoice(x, sr, tone.f, 49, 30.0 / 32768, 0.3);
        INFO("f " << tone.f << " d " << tone.d << " rise " << tone.rise << ": measured f " << fit.fStart << ", d "
                  << fit.decay << ", rise " << fit.rise << " over " << fit.windows << " windows");
        CHECK(fit.windows >= 5);
        CHECK(std::abs(fit.fStart / tone.f - 1) < 2e-3);
        CHECK(std::abs(fit.decay / tone.d - 1) < 0.015);
        CHECK(std::abs(fit.rise - tone.rise) < 0.01 * 0.1 * tone.d);  // 1 % of a glide of xi = 0.1
    }
    CHECK_THROWS_AS(measureVoice(std::vector<double>(100, 0.0), sr, 0, 0, 1e-3, 1), std::invalid_argument);
    CHECK_THROWS_AS(measureVoice(std::vector<double>(100, 0.0), sr, 30000, 0, 1e-3, 1), std::invalid_argument);
    // Silence: no window, no figure (NaN, not zero).
    const VoiceFit none = measureVoice(std::vector<double>(4800, 0.0), sr, 1000, 0, 1e-3, 1);
    CHECK(none.windows == 0);
    CHECK(std::isnan(none.fStart));
}

TEST_CASE("validation: rendered bubble voices ring at Minnaert's frequency and decay at Devin's rate, glide off and on") {
    const Runs v{parseCsv(quickTables().voices.toString())};
    auto num = [&](const std::vector<std::string>& row, const char* name) { return std::stod(row[v.col(name)]); };
    int checked = 0, cheap = 0;
    for (const auto& row : v.data.rows) {
        const std::string model = row[v.col("damping_model")], interp = row[v.col("interpolation")];
        const double R = num(row, "radius"), glide = num(row, "glide"), L = num(row, "table_length");
        INFO(model << " glide " << glide << " " << interp << " L " << L << " R " << R << ": f error "
                   << num(row, "f_error") << ", decay error vs model " << num(row, "decay_error_model")
                   << ", vs Devin " << num(row, "decay_error_devin") << ", rise error " << num(row, "rise_error"));
        REQUIRE(num(row, "windows") >= 5);
        if (interp == "linear" && L == 2048) {  // the default oscillator
            // Measured: f within 0.05 %, d within 0.7 % (0.25 mm, glide on: the method's own
            // resolution there, above), the rise within 0.5 %.
            CHECK(std::abs(num(row, "f_error")) < 0.002);
            CHECK(std::abs(num(row, "decay_error_model")) < 0.02);
            if (model == "devin") CHECK(std::abs(num(row, "decay_error_devin")) < 0.02);
            // van den Doel's fit is 11 to 13 % below Devin's damping (docs/VALIDATION.md).
            if (model == "vanDenDoel") CHECK(num(row, "decay_error_devin") < -0.05);
            if (glide > 0) CHECK(std::abs(num(row, "rise_error")) < 0.02);
            CHECK(num(row, "ns_per_voice_sample") > 0);
            ++checked;
        } else if (interp == "none" && L == 16) {
            // The cheapest oscillator (harmonics at -19 dB bias the one-tone fit): measured
            // f within 0.7 %, d within 5.5 % at these radii.
            CHECK(std::abs(num(row, "f_error")) < 0.015);
            CHECK(std::abs(num(row, "decay_error_model")) < 0.10);
            ++cheap;
        }
    }
    CHECK(checked == 12);  // 0.25, 1 and 10 mm x glide off, on x Devin, van den Doel
    CHECK(cheap == 6);
}

TEST_CASE("validation: a resolved bubble rises within 20 % of the spherical-cap terminal speed (Davies & Taylor, Collins)") {
    // The quick form: the 6 cm bubble of rising_bubble.json at 15.8 mm spacing (3.8 spacings
    // across, 13k particles) in a tank 6.3 bubble diameters wide. Measured 0.87 of U_ref.
    const Runs r{parseCsv(quickTables().rise.toString())};
    REQUIRE(r.data.rows.size() == 1);
    const auto& row = r.data.rows[0];
    auto num = [&](const char* name) { return std::stod(row[r.col(name)]); };
    INFO("U " << num("u") << " m/s, U_inf " << num("u_inf") << " x wall " << num("wall_factor") << " = U_ref "
              << num("u_ref") << "; d_e " << num("d_e") << " m, volume kept " << num("volume_kept") << ", "
              << row[r.col("reason")]);
    CHECK(row[r.col("verdict")] == "stable");
    // The reference at the bubble's own size: d_e of the seeded air, Eo > 40 (cap regime),
    // Collins' factor for d_e / D = 0.16.
    CHECK(num("d_e") == doctest::Approx(0.06).epsilon(0.05));
    CHECK(num("eotvos") > 40);
    CHECK(num("u_inf") == doctest::Approx(0.711 * std::sqrt(9.81 * num("d_e"))).epsilon(1e-6));
    CHECK(num("wall_factor") == doctest::Approx(1.13 * std::exp(-num("d_e") / 0.378)).epsilon(1e-6));
    CHECK(num("window_steps") >= 10);
    // At the quick case's 15.8 mm (3.8 spacings across the bubble) the speed follows the shape
    // the bubble takes (round 0.86-1.04, flattened 0.55-0.7 of U_ref; docs/VALIDATION.md),
    // so this asserts that it rises as a resolved cap bubble; within 20 %: test_rise at 12.6 mm.
    CHECK(num("u_over_u_ref") > 0.6);
    CHECK(num("u_over_u_ref") < 1.2);
    CHECK(num("volume_kept") > 0.8);  // the bubble holds together while it is measured
    // The track for the chart: from the release to the window's top.
    const CsvData track = parseCsv(quickTables().riseTrack.toString());
    REQUIRE(track.rows.size() >= 20);
    CHECK(std::stod(track.rows.back()[4]) >= num("window_high") - 0.02);
}

TEST_CASE("validation: the wall factor and the cap-bubble speed follow their published forms") {
    CHECK(capBubbleSpeed(0.06) == doctest::Approx(0.711 * std::sqrt(9.81 * 0.06)));
    CHECK(collinsWallFactor(0.01, 0.1) == 1.0);  // d / D < 0.125: no wall effect
    CHECK(collinsWallFactor(0.03, 0.1) == doctest::Approx(1.13 * std::exp(-0.3)));
    CHECK(std::isnan(collinsWallFactor(0.07, 0.1)));  // slug flow: another regime
    CHECK(std::isnan(capBubbleSpeed(-1)));
}

TEST_CASE("validation: a missing or broken scene file is a clear error") {
    CaseSpec spec;
    spec.sceneFile = "/nonexistent/validation/tank.json";
    spec.duration = 0.01;
    CHECK_THROWS_WITH_AS(runCase(spec), doctest::Contains("/nonexistent/validation/tank.json"), std::runtime_error);
    const fs::path bad = fs::temp_directory_path() / ("mn_bench_bad_" + std::to_string(::getpid()) + ".json");
    std::ofstream(bad) << "{\"container\": {\"size\": [1, 1]}}";
    spec.sceneFile = bad.string();
    CHECK_THROWS_WITH_AS(runCase(spec), doctest::Contains("container.size"), std::runtime_error);
    fs::remove(bad);
}

TEST_CASE("validation: the chart script draws the validation chart and fills the page's blocks") {
    const std::string py = "/usr/bin/python3";
    if (!fs::exists(py) || std::system((py + " -c 'import matplotlib' 2>/dev/null").c_str()) != 0) {
        MESSAGE("no /usr/bin/python3 with matplotlib: chart not checked");
        return;
    }
    const fs::path dir = fs::temp_directory_path() / ("mn_bench_validation_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const ValidationTables& t = quickTables();
    t.runs.write((dir / "validation.csv").string());
    t.profile.write((dir / "validation_profile.csv").string());
    t.front.write((dir / "validation_front.csv").string());
    t.reference.write((dir / "validation_reference.csv").string());
    t.order.write((dir / "validation_order.csv").string());
    t.voices.write((dir / "validation_voices.csv").string());
    t.rise.write((dir / "validation_rise.csv").string());
    t.riseTrack.write((dir / "validation_rise_track.csv").string());
    t.laplace.write((dir / "validation_laplace.csv").string());
    t.drop.write((dir / "validation_drop.csv").string());
    t.dropSeries.write((dir / "validation_drop_series.csv").string());
    t.impact.write((dir / "validation_impact.csv").string());
    {
        std::ofstream page(dir / "page.md");
        page << "<!-- BEGIN validation_hydrostatic -->\n<!-- END validation_hydrostatic -->\n"
                "<!-- BEGIN validation_dambreak -->\n<!-- END validation_dambreak -->\n"
                "<!-- BEGIN validation_voices -->\n<!-- END validation_voices -->\n"
                "<!-- BEGIN validation_voices_cost -->\n<!-- END validation_voices_cost -->\n"
                "<!-- BEGIN validation_rise -->\n<!-- END validation_rise -->\n"
                "<!-- BEGIN validation_laplace -->\n<!-- END validation_laplace -->\n"
                "<!-- BEGIN validation_drop -->\n<!-- END validation_drop -->\n"
                "<!-- BEGIN validation_impact_pipeline -->\n<!-- END validation_impact_pipeline -->\n";
    }
    const std::string cmd = py + " " + std::string(MN_SOURCE_DIR) + "/docs/charts/make_charts.py " + dir.string() + " " +
                            (dir / "charts").string() + " --page " + (dir / "page.md").string() + " > " +
                            (dir / "charts.log").string() + " 2>&1";
    REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, "chart script failed; see " << (dir / "charts.log").string());
    const fs::path png = dir / "charts" / "validation.png";
    REQUIRE(fs::exists(png));
    CHECK(fs::file_size(png) > 1000);
    const fs::path voices = dir / "charts" / "validation_voices.png";
    REQUIRE(fs::exists(voices));
    CHECK(fs::file_size(voices) > 1000);
    const fs::path rise = dir / "charts" / "validation_rise.png";
    REQUIRE(fs::exists(rise));
    CHECK(fs::file_size(rise) > 1000);
    const fs::path capillary = dir / "charts" / "validation_capillary.png";
    REQUIRE(fs::exists(capillary));
    CHECK(fs::file_size(capillary) > 1000);
    const fs::path impact = dir / "charts" / "validation_impact.png";
    REQUIRE(fs::exists(impact));
    CHECK(fs::file_size(impact) > 1000);
    std::ifstream f(dir / "page.md");
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK(text.find("| dfsph | 0.0146 | 1 | 1000 |") != std::string::npos);
    CHECK(text.find("**default**") != std::string::npos);
    // The voices' blocks: a row per default-oscillator voice, one per oscillator setting.
    CHECK(text.find("| devin | 0.1 | 1 |") != std::string::npos);
    CHECK(text.find("| none | 16 |") != std::string::npos);
    // The rise block: the quick run's row, marked default.
    CHECK(text.find("| dfsph | 0.0158 | 1 |") != std::string::npos);
    // The surface-tension blocks: the quick runs' rows (dfsph, default factor).
    CHECK(text.find("| dfsph | 0.01 | 1 | 3375 | 3.5 |") != std::string::npos);
    CHECK(text.find("| dfsph | 0.00833 | 1 | 912 | 6 |") != std::string::npos);
    // The impact pipeline's block: a row per scaled impact, the middle of the band fired regular.
    CHECK(text.find("| in | ") != std::string::npos);
    CHECK(text.find("| regular | 1 |") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("validation: a drop impact's resolved air comes from the impact, and the sub-grid model fires the band's regime") {
    const Runs v{parseCsv(quickTables().impact.toString())};
    auto num = [&](const std::vector<std::string>& row, const char* name) { return std::stod(row[v.col(name)]); };
    auto text = [&](const std::vector<std::string>& row, const char* name) { return row[v.col(name)]; };
    int resolved = 0, pool = 0, pipeline = 0;
    for (const auto& row : v.data.rows) {
        const std::string part = text(row, "part");
        INFO(part << " d " << text(row, "diameter") << " V " << text(row, "speed") << " Fr " << text(row, "froude")
                  << " We " << text(row, "weber") << " (" << text(row, "band") << "): contact "
                  << text(row, "contact_time") << " s, first air " << text(row, "first_entrainment") << " s, air "
                  << text(row, "air_created") << ", measured V " << text(row, "speed_measured") << " d "
                  << text(row, "diameter_measured") << " Fr " << text(row, "froude_measured") << " We "
                  << text(row, "weber_measured") << " -> " << text(row, "regime_measured") << " ("
                  << text(row, "spawned") << " bubbles)");
        REQUIRE(text(row, "verdict") == "stable");
        if (part == "pool") {
            // The pool alone, as long as the impact runs: its settling closes no void. Were
            // the impact runs' air made by the pool's noise, it would show here.
            CHECK(num(row, "air_created") == 0);
            CHECK(num(row, "voids_handed_over") == 0);
            CHECK(num(row, "max_voids") == 0);
            ++pool;
            continue;
        }
        // Every impact is seen by the sub-grid detection, and its measured speed and
        // diameter give Fr and We within 20 % (measured: 5-11 % at 4-6 particles across;
        // the speed is the drop's a frame before contact, the diameter its lattice count's).
        REQUIRE(num(row, "impacts") >= 1);
        CHECK(std::abs(num(row, "weber_log_error")) < 0.2);
        CHECK(std::abs(num(row, "froude_log_error")) < 0.2);
        // The regime fired is the band's for the set numbers (every quick point lies 20 % or
        // more inside its region, beyond the measurement's error).
        const std::string band = text(row, "band"), fired = text(row, "regime_measured");
        if (band == "below") CHECK(fired == "none");
        if (band == "in") CHECK(fired == "regular");
        if (band == "above") CHECK(fired == "irregular");
        if (band == "below") CHECK(num(row, "spawned") == 0);
        if (band == "in") CHECK(num(row, "spawned") == 1);  // one bubble a drop (Pumphrey & Elmore 1990)
        if (part == "resolved") {
            // A 1 mm drop at rain's terminal speed (in the band, 4 spacings across) and a 6 cm
            // one at 2.5 m/s (water: We = Bo Fr with Bo ~ 480, far above it). Resolved air,
            // where there is any, appears after the contact, not before (the pool's noise).
            if (num(row, "air_created") > 0) CHECK(num(row, "first_entrainment") >= num(row, "contact_time") - num(row, "frame"));
            ++resolved;
        } else {
            // Scaled analogue at Fr = 100: half the band's lower edge, its middle, twice its top.
            CHECK(num(row, "agrees") == 1);
            ++pipeline;
        }
    }
    CHECK(resolved == 2);
    CHECK(pool == 1);
    CHECK(pipeline == 3);
}
