#pragma once
// The sandbox's own scene keys: name, description, duration, threads,
// frameRate and output {...} (see docs/SCENES.md).
#include <string>

namespace mn {
class ConfigReader;
}

namespace mn::runtime {

struct OutputConfig {
    std::string dir;              // "" : out/<name>
    double framesEvery = 0;       // PNG frame interval [s] (default 1/frameRate: every frame); 0: none
    double snapshotsEvery = 0.25;  // particle snapshot interval [s]; 0: none
    bool wav = true;              // the run's sound as WAV (headless)
    bool trace = true;            // Chrome/Perfetto trace JSON
    bool metrics = true;          // metrics JSON
    bool bubbleEvents = true;     // bubble events CSV
    std::string mp4 = "auto";     // "auto" (when ffmpeg is on PATH), "off"
};

struct RunConfig {
    std::string name;          // scene name (default: the file's stem)
    std::string description;
    double duration = 4.0;     // simulated time of a headless run [s]
    int threads = 0;           // worker threads; 0: all hardware threads
    double frameRate = 30.0;   // frames per simulated second [1/s]
    OutputConfig output;

    double frameDt() const { return 1.0 / frameRate; }
};

// Reads the sandbox's keys from the scene root (fileStem names an unnamed scene).
RunConfig readRunConfig(ConfigReader& scene, const std::string& fileStem);

}  // namespace mn::runtime
