#pragma once
// A scene file loaded and checked: the sandbox's keys, every module's section,
// the particle estimate against the memory budget, then scene.finish() for
// unknown top-level keys. Any problem throws mn::ConfigError naming the file,
// the field and what is wrong (exit code 2).
#include <optional>
#include <string>
#include <vector>

#include "ModuleConfigs.h"
#include "ParticleBudget.h"
#include "RunConfig.h"

namespace mn::app {

struct AppOptions;

struct Scene {
    std::string path;
    RunConfig run;
    ModuleConfigs modules;
    ParticleEstimate estimate;
    double memoryBudget = 0;  // [B]
    std::vector<std::string> ignoredSections;  // keys of modules not built into this binary
    std::vector<std::string> warnings;         // accepted but doubtful (a block partly outside the container)
};

// options: the command-line overrides (may be null). memoryBudget <= 0: the default.
Scene loadScene(const std::string& path, const AppOptions* options);

// One paragraph about the scene for the terminal (--check and run start).
std::string describeScene(const Scene& scene);

}  // namespace mn::app
