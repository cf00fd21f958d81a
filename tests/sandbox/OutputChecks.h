#pragma once
// Readers that check the sandbox's output files the way a user's tools would
// open them: PNG through stb_image, WAV through libsndfile, JSON through
// nlohmann, VTU by parsing its header and walking the appended binary blocks.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mn::test {

struct PngInfo {
    bool ok = false;
    int width = 0, height = 0;
    bool uniform = true;  // every pixel the same colour
};
PngInfo readPngInfo(const std::string& path);

struct WavInfo {
    bool ok = false;
    int sampleRate = 0, channels = 0;
    std::int64_t frames = 0;
    double peak = 0, rms = 0;
};
WavInfo readWavInfo(const std::string& path);
// Every sample, interleaved (empty when the file cannot be read).
std::vector<float> readWavSamples(const std::string& path, int* sampleRate = nullptr, int* channels = nullptr);

// Throws when the file is missing or not valid JSON.
nlohmann::json readJsonFile(const std::string& path);

struct VtuInfo {
    bool ok = false;          // header parsed and every appended block has the expected size
    std::string error;
    std::uint64_t points = 0;
    std::vector<std::string> arrays;  // names of the point data arrays
    bool finite = true;       // every position finite
};
VtuInfo readVtuInfo(const std::string& path);

// Some columns of a VTU snapshot: heights, phase and pressure per particle.
struct VtuColumns {
    bool ok = false;
    std::vector<float> y;               // position.y [m]
    std::vector<std::uint8_t> phase;    // empty when absent
    std::vector<float> pressure;        // [Pa]
};
VtuColumns readVtuColumns(const std::string& path);

// Files listed by a .pvd collection (relative to it) and their times.
struct PvdEntry {
    double time = 0;
    std::string file;
};
std::vector<PvdEntry> readPvd(const std::string& path);

struct CsvInfo {
    bool ok = false;
    std::size_t rows = 0;
    std::map<std::string, std::size_t> kinds;  // rows per kind
    std::size_t audible = 0;
    std::vector<double> audibleTimes;  // [s]
};
CsvInfo readBubbleCsv(const std::string& path);

std::string slurpFile(const std::string& path);

}  // namespace mn::test
