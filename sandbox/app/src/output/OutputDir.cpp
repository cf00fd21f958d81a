#include "OutputDir.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;
namespace fs = std::filesystem;

OutputDir::OutputDir(std::string dir) : dir_(std::move(dir)) {
    std::error_code ec;
    for (const char* sub : {"", "frames", "particles"}) {
        fs::create_directories(fs::path(dir_) / sub, ec);
        if (ec) throw OutputError(dir_ + ": cannot create output folder: " + ec.message());
    }
    const fs::path probe = fs::path(dir_) / ".write-test";
    if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
        std::fclose(f);
        fs::remove(probe, ec);
    } else {
        throw OutputError(dir_ + ": output folder is not writable");
    }
}

std::string OutputDir::file(const std::string& name) const { return (fs::path(dir_) / name).string(); }

std::string OutputDir::framePath(int index) const {
    char name[64];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", index);
    return file(name);
}

std::string OutputDir::snapshotRelative(int index) const {
    char name[64];
    std::snprintf(name, sizeof name, "particles/particles_%05d.vtu", index);
    return name;
}

std::string OutputDir::snapshotPath(int index) const { return file(snapshotRelative(index)); }

namespace {
// The files a run writes at the folder's top (and their temporaries).
constexpr const char* kRunFiles[] = {"sound.wav", "sound_report.json", "trace.json", "metrics.json",
                                     "bubble_events.csv", "particles.pvd", "run.mp4"};

// The mark a run leaves in its folder (clearPrevious), so a later run knows the folder.
constexpr const char* kMark = ".minnaert-output";

// A previous run's metrics.json: JSON naming a scene and a status (written at a run's start).
bool isRunMetrics(const fs::path& path) {
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    return j.is_object() && j.contains("scene") && j.contains("status");
}
}  // namespace

void OutputDir::clearPrevious() const {
    std::error_code ec;
    const fs::path dir(dir_);
    // Only a previous run's files are removed: when the folder holds files of a run's
    // names but neither a run's mark nor its metrics.json (--out pointed at someone's
    // folder), nothing is.
    if (!fs::exists(dir / kMark, ec) && !isRunMetrics(dir / "metrics.json")) {
        for (const char* name : kRunFiles)
            if (fs::exists(dir / name, ec))
                throw OutputError(dir_ + ": holds " + name +
                                  " but no metrics.json of an earlier run: not an output folder of this program "
                                  "(choose another --out, or remove the file)");
        for (const char* sub : {"frames", "particles"})
            for (const auto& e : fs::directory_iterator(dir / sub, ec)) {
                const auto ext = e.path().extension();
                if (ext == ".png" || ext == ".vtu")
                    throw OutputError(dir_ + ": holds " + (fs::path(sub) / e.path().filename()).string() +
                                      " but no metrics.json of an earlier run: not an output folder of this program "
                                      "(choose another --out, or remove the file)");
            }
    }
    for (const char* sub : {"frames", "particles"}) {
        for (const auto& e : fs::directory_iterator(dir / sub, ec)) {
            const auto ext = e.path().extension();
            if (ext == ".png" || ext == ".vtu" || ext == ".tmp") fs::remove(e.path(), ec);
        }
    }
    for (const char* name : kRunFiles) {
        fs::remove(dir / name, ec);
        fs::remove(dir / (std::string(name) + ".tmp"), ec);  // left by a killed run
    }
    if (std::FILE* f = std::fopen((dir / kMark).c_str(), "w")) {
        std::fputs("An output folder of minnaert-sandbox: a run here replaces its files.\n", f);
        std::fclose(f);
    }
}

}  // namespace mn::app
