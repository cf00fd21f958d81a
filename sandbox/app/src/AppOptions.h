#pragma once
// Command-line options of minnaert-sandbox. Every override beats the scene file.
#include <optional>
#include <string>

#include <minnaert/runtime/Scene.h>

namespace mn::app {

enum class Mode { Auto, Headless, Window };

// The scene overrides (--out, --duration, ...: runtime::SceneOverrides) and the app's own.
struct AppOptions : runtime::SceneOverrides {
    std::string scene;                  // scene file (default: scenes/default.json)
    Mode mode = Mode::Auto;
    bool quiet = false;                 // --quiet: no progress bar
    bool checkOnly = false;             // --check: load and validate the scene, then exit
    bool listScenes = false;            // --list-scenes
    std::string printGraph;             // --print-graph text|dot: the scene's job graphs, then exit
};

// Parses argv. Returns an exit code when the program should stop now
// (--help: 0, a bad argument: 2, with the message printed), or nothing.
std::optional<int> parseAppOptions(int argc, char** argv, AppOptions& out);

// The folder of shipped scenes (MN_SANDBOX_SOURCE_DIR/scenes, or ./scenes).
std::string defaultScenesDir();
std::string defaultScenePath();

}  // namespace mn::app
