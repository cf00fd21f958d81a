// minnaert-sandbox: runs a scene in a window when a display is available,
// otherwise headless, and prints where the outputs went. Exit codes in
// ExitCode.h and docs/SANDBOX.md.
#include <filesystem>
#include <iostream>

#include <minnaert/engine/Config.h>
#include <minnaert/engine/JobGraph.h>

#include "AppOptions.h"
#include "Display.h"
#include "ExitCode.h"
#include "HeadlessApp.h"
#include "Interrupt.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#include "WindowApp.h"
#include <minnaert/runtime/OutputError.h>

using namespace mn::app;
using namespace mn::runtime;

namespace {

int listScenes() {
    namespace fs = std::filesystem;
    const std::string dir = defaultScenesDir();
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        try {
            const Scene s = loadScene(f.string(), nullptr);
            std::cout << f.string() << "\n    " << s.run.name << ": " << s.run.description << "\n";
        } catch (const std::exception& e) {
            std::cout << f.string() << "\n    (does not load: " << e.what() << ")\n";
        }
    }
    return kExitOk;
}

}  // namespace

// The engine's two job graphs for this scene, as built from the modules'
// declared reads and writes (docs/ARCHITECTURE.md shows the default scene's).
static int printGraphs(const Scene& scene, const std::string& format) {
    // As a headless run wires it (render.prepare when it saves pictures).
    SceneRunner runner(scene, {.audio = AudioPipeline::Mode::Offline, .frames = scene.run.output.framesEvery > 0});
    const bool dot = format == "dot";
    for (auto [name, graph] : {std::pair{"step", &runner.engine().stepGraph()},
                               std::pair{"frame", &runner.engine().frameGraph()}}) {
        if (dot) {
            std::string text = graph->toDot();
            text.replace(text.find("digraph steps"), 13, std::string("digraph ") + name);
            std::cout << text;
        } else {
            std::cout << "# " << name << " graph\n" << graph->toText() << '\n';
        }
    }
    return kExitOk;
}

int main(int argc, char** argv) {
    AppOptions options;
    if (auto code = parseAppOptions(argc, argv, options)) return *code;
    if (options.listScenes) return listScenes();
    installInterruptHandlers();

    try {
        if (options.mode != Mode::Headless && !options.checkOnly && options.printGraph.empty()) {
            std::string why;
            const bool display = displayAvailable(&why);
            if (display) {
                bool noWindow = false;
                const int code = runWindow(options.scene, options, &noWindow);
                if (!noWindow || options.mode == Mode::Window) return code;
                std::cerr << "minnaert-sandbox: no window; running headless\n";
            } else if (options.mode == Mode::Window) {
                std::cerr << "minnaert-sandbox: --window: no display (" << why << ")\n";
                return kExitDeviceOrOutput;
            } else {
                std::cerr << "minnaert-sandbox: no display (" << why << "): running headless\n";
            }
        }
        const Scene scene = loadScene(options.scene, &options);
        if (options.checkOnly) {
            std::cout << describeScene(scene) << "\n  window (live sound): "
                      << liveWorkerPolicy(scene, true).text() << "\nscene OK\n";
            return kExitOk;
        }
        if (!options.printGraph.empty()) return printGraphs(scene, options.printGraph);
        return runHeadless(scene, options);
    } catch (const mn::ConfigError& e) {
        std::cerr << "minnaert-sandbox: bad scene: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const OutputError& e) {
        std::cerr << "minnaert-sandbox: output error: " << e.what() << '\n';
        return kExitDeviceOrOutput;
    } catch (const std::exception& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << '\n';
        return kExitSimulationFailed;
    }
}
