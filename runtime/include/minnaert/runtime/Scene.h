#pragma once
// A scene file loaded and checked: the sandbox's keys, every module's section,
// the particle estimate against the memory budget, then scene.finish() for
// unknown top-level keys. Any problem throws mn::ConfigError naming the file,
// the field and what is wrong (exit code 2).
#include <optional>
#include <string>
#include <vector>

#include "minnaert/runtime/ModuleConfigs.h"
#include "minnaert/runtime/ParticleBudget.h"
#include "minnaert/runtime/RunConfig.h"

namespace mn::runtime {

// Settings that beat the scene file's (a host's command line); unset: the file's.
struct SceneOverrides {
    std::optional<std::string> outDir;      // output.dir
    std::optional<double> duration;         // [s]
    std::optional<int> threads;             // 0: all hardware threads
    std::optional<double> frameRate;        // [1/s]
    std::optional<double> framesEvery;      // output.framesEvery [s] (0: no pictures)
    std::optional<double> snapshotsEvery;   // output.snapshotsEvery [s] (0: none)
    std::optional<int> width, height;       // render.width/height
    bool noAudio = false;                   // output.wav false
    bool noMp4 = false;                     // output.mp4 "off"
    bool noTrace = false;                   // output.trace false
    std::optional<double> memoryLimitMiB;   // the particle memory budget (default: half the available memory)
};

struct Scene {
    std::string path;
    RunConfig run;
    ModuleConfigs modules;
    ParticleEstimate estimate;
    double memoryBudget = 0;  // [B]
    std::vector<std::string> ignoredSections;  // keys of modules not built into this binary
    std::vector<std::string> warnings;         // accepted but doubtful (a block partly outside the container)
};

// Reads and checks the scene file at path, then applies the overrides (may be null).
Scene loadScene(const std::string& path, const SceneOverrides* overrides = nullptr);

// One paragraph about the scene for the terminal (--check and run start).
std::string describeScene(const Scene& scene);

}  // namespace mn::runtime
