#include "AppOptions.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "ExitCode.h"

namespace mn::app {

std::string defaultScenesDir() {
    namespace fs = std::filesystem;
    if (fs::is_directory("scenes")) return "scenes";
#ifdef MN_SANDBOX_SOURCE_DIR
    if (fs::is_directory(fs::path(MN_SANDBOX_SOURCE_DIR) / "scenes"))
        return (fs::path(MN_SANDBOX_SOURCE_DIR) / "scenes").string();
#endif
    return "scenes";
}

std::string defaultScenePath() {
    return (std::filesystem::path(defaultScenesDir()) / "default.json").string();
}

namespace {
std::string num(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}
// CLI::Range lets NaN through (every comparison with it is false): a finite range.
CLI::Validator finiteRange(double min, double max) {
    CLI::Validator v(
        [min, max](std::string& s) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(s, x)) return "'" + s + "' is not a number";
            if (!std::isfinite(x)) return "'" + s + "' is not a finite number";
            if (x < min || x > max)
                return "value " + s + " not in range [" + num(min) + " - " +
                       num(max) + "]";
            return {};
        },
        "FLOAT in [" + num(min) + " - " + num(max) + "]");
    return v;
}
}  // namespace

std::optional<int> parseAppOptions(int argc, char** argv, AppOptions& o) {
    CLI::App app{
        "minnaert-sandbox: liquid with air bubbles and their sound.\n"
        "Runs a scene file in a window when a display is available, otherwise headless,\n"
        "writing frames, sound, trace, metrics, bubble events and particle snapshots.\n"
        "Exit codes: 0 ok, 2 bad scene or arguments, 3 simulation failed,\n"
        "4 device or output error, 130 interrupted.",
        "minnaert-sandbox"};
    app.add_option("scene", o.scene, "scene file (JSON); default: scenes/default.json");
    bool headless = false, window = false;
    auto* h = app.add_flag("--headless", headless, "run without a window and write outputs");
    auto* w = app.add_flag("--window", window, "open a window (fails with exit 4 without a display)");
    h->excludes(w);
    app.add_option("--out,-o", o.outDir, "output folder (default: out/<scene name>)");
    app.add_option("--duration,-d", o.duration, "simulated time to run [s]")
        ->check(finiteRange(1e-6, 1e5));
    app.add_option("--threads,-j", o.threads, "worker threads (0: all hardware threads)")
        ->check(CLI::Range(0, 1024));
    app.add_option("--frame-rate", o.frameRate, "frames per simulated second (scene: frameRate)")
        ->check(finiteRange(1.0, 1000.0));
    app.add_option("--frames-every", o.framesEvery, "PNG frame interval [s] (0: no frames)")
        ->check(finiteRange(0.0, 1e5));
    app.add_option("--snapshots-every", o.snapshotsEvery,
                   "particle snapshot interval [s] (0: no snapshots)")
        ->check(finiteRange(0.0, 1e5));
    app.add_option("--width", o.width, "frame width [px]")->check(CLI::Range(16, 8192));
    app.add_option("--height", o.height, "frame height [px]")->check(CLI::Range(16, 8192));
    app.add_flag("--no-audio", o.noAudio, "no sound: no WAV, no audio device");
    app.add_flag("--no-mp4", o.noMp4, "do not make an MP4 even when ffmpeg is present");
    app.add_flag("--no-trace", o.noTrace, "do not record or write the thread trace");
    app.add_flag("--quiet,-q", o.quiet, "no progress bar");
    app.add_flag("--check", o.checkOnly, "load and validate the scene, print a summary, exit");
    app.add_flag("--list-scenes", o.listScenes, "list the shipped scenes and exit");
    app.add_option("--print-graph", o.printGraph,
                   "print the scene's step and frame job graphs (derived from declared reads/writes) and exit")
        ->check(CLI::IsMember({"text", "dot"}));
    app.add_option("--memory-limit", o.memoryLimitMiB,
                   "memory budget for particles [MiB] (default: half the available memory)")
        ->check(finiteRange(1.0, 1e9));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        std::cout << app.help();
        return kExitOk;
    } catch (const CLI::CallForAllHelp& e) {
        std::cout << app.help("", CLI::AppFormatMode::All);
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::cerr << "minnaert-sandbox: " << e.what() << "\n(run with --help for the options)\n";
        return kExitBadInput;
    }
    o.mode = headless ? Mode::Headless : window ? Mode::Window : Mode::Auto;
    if (o.scene.empty()) o.scene = defaultScenePath();
    return std::nullopt;
}

}  // namespace mn::app
