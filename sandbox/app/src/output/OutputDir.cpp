#include "OutputDir.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "OutputError.h"

namespace mn::app {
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

void OutputDir::clearPrevious() const {
    std::error_code ec;
    for (const char* sub : {"frames", "particles"}) {
        for (const auto& e : fs::directory_iterator(fs::path(dir_) / sub, ec)) {
            const auto ext = e.path().extension();
            if (ext == ".png" || ext == ".vtu" || ext == ".tmp") fs::remove(e.path(), ec);
        }
    }
    for (const char* name : {"sound.wav", "sound_report.json", "trace.json", "metrics.json",
                             "bubble_events.csv", "particles.pvd", "run.mp4"}) {
        fs::remove(fs::path(dir_) / name, ec);
        fs::remove(fs::path(dir_) / (std::string(name) + ".tmp"), ec);  // left by a killed run
    }
}

}  // namespace mn::app
