// The output writers on their own: files that the readers users have
// (stb_image, libsndfile, a VTU parser) open, written whole or kept valid
// while a run goes on.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <filesystem>
#include <random>

#include "ChildProcess.h"
#include "OutputChecks.h"
#include <minnaert/runtime/ParticleBudget.h>
#include "output/MetricsWriter.h"
#include "output/OutputDir.h"
#include <minnaert/runtime/OutputError.h>
#include "output/VtuWriter.h"
#include <minnaert/audio/WavFile.h>

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;
using namespace mn::test;

TEST_CASE("VTU snapshot holds every particle and its columns") {
    const std::string dir = testOutDir("vtu");
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    ParticleSnapshot s;
    const std::size_t n = 1237;
    for (std::size_t i = 0; i < n; ++i) {
        s.position.push_back({u(rng), u(rng), u(rng)});
        s.velocity.push_back({u(rng), u(rng), u(rng)});
        s.phase.push_back(std::uint8_t(i % 2));
        s.pressure.push_back(u(rng) * 1000);
        s.density.push_back(1000 + u(rng));
    }
    const std::string path = dir + "/a.vtu";
    writeVtu(path, s);
    const VtuInfo v = readVtuInfo(path);
    REQUIRE_MESSAGE(v.ok, v.error);
    CHECK(v.points == n);
    CHECK(v.finite);
    CHECK(v.arrays == std::vector<std::string>{"velocity", "phase", "pressure", "density"});
    CHECK_FALSE(std::filesystem::exists(path + ".tmp"));

    // An empty snapshot is still a valid file.
    writeVtu(dir + "/empty.vtu", ParticleSnapshot{});
    const VtuInfo e = readVtuInfo(dir + "/empty.vtu");
    CHECK(e.ok);
    CHECK(e.points == 0);

    // Mismatched columns are refused, not written half.
    s.pressure.pop_back();
    CHECK_THROWS_AS(writeVtu(dir + "/bad.vtu", s), OutputError);
    CHECK_FALSE(std::filesystem::exists(dir + "/bad.vtu"));
}

TEST_CASE("PVD index lists each snapshot with its time and stays valid after every add") {
    const std::string dir = testOutDir("pvd");
    PvdIndex pvd(dir + "/p.pvd");
    for (int i = 0; i < 3; ++i) {
        pvd.add(0.25 * i, "particles/particles_0000" + std::to_string(i) + ".vtu");
        const auto entries = readPvd(dir + "/p.pvd");
        REQUIRE(entries.size() == std::size_t(i + 1));
        CHECK(entries.back().time == doctest::Approx(0.25 * i));
    }
}

TEST_CASE("WAV stays readable while it is written and has exactly the samples written") {
    const std::string dir = testOutDir("wav");
    const std::string path = dir + "/s.wav";
    // The app's sound.wav settings.
    audio::WavWriter w(path, 2, 48000, audio::WavFormat{.pcm16 = true, .headerAlwaysCurrent = true});
    std::vector<float> block(2 * 1600);
    for (std::size_t i = 0; i < 1600; ++i)
        block[2 * i] = block[2 * i + 1] = 0.5f * float(std::sin(2 * M_PI * 440 * double(i) / 48000));
    w.write(block);
    // Mid-run (as after an interrupt with the writer never closed): the header is current.
    const WavInfo mid = readWavInfo(path);
    REQUIRE(mid.ok);
    CHECK(mid.frames == 1600);
    w.write(block);
    w.close();
    const WavInfo end = readWavInfo(path);
    CHECK(end.frames == 3200);
    CHECK(end.sampleRate == 48000);
    CHECK(end.channels == 2);
    CHECK(end.peak == doctest::Approx(0.5).epsilon(0.01));
    CHECK(w.peak() == doctest::Approx(0.5).epsilon(0.01));
}

TEST_CASE("Output folder that cannot be made is an OutputError naming it") {
    const std::string dir = testOutDir("dir");
    {
        std::ofstream f(dir + "/file");
        f << "x";
    }
    CHECK_THROWS_WITH_AS(OutputDir(dir + "/file/sub"), doctest::Contains((dir + "/file/sub").c_str()), OutputError);
}

TEST_CASE("Particle estimate follows volume / spacing^3") {
    const nlohmann::json scene = nlohmann::json::parse(R"({
        "spacing": 0.01,
        "container": {"shape": "box", "size": [1, 1, 1]},
        "fluid": [{"shape": "box", "min": [0, 0, 0], "max": [0.5, 0.2, 0.1]},
                  {"shape": "sphere", "center": [0, 0.5, 0], "radius": 0.05}],
        "drops": [{"center": [0, 0.8, 0], "radius": 0.02}],
        "air": {"blocks": [{"shape": "cylinder", "center": [0, 0, 0], "radius": 0.02, "height": 0.1}]}
    })");
    const ParticleEstimate e = estimateParticles(scene, 0.02);
    const double h3 = 1e-6;
    const double liquid = 0.5 * 0.2 * 0.1 + 4.0 / 3.0 * M_PI * (0.05 * 0.05 * 0.05 + 0.02 * 0.02 * 0.02);
    CHECK(e.liquidParticles == doctest::Approx(liquid / h3));
    CHECK(e.airParticles == doctest::Approx(M_PI * 0.02 * 0.02 * 0.1 / h3));
    CHECK(e.boundaryParticles == doctest::Approx(kBoundaryLayers * 6.0 / 1e-4));
    CHECK(e.bytes > e.total() * 100);
}
