#pragma once
// Particle snapshots as VTK XML UnstructuredGrid files (.vtu, raw appended
// binary, little endian, UInt64 headers) that ParaView opens, one vertex cell
// per particle, plus a .pvd collection that indexes them by simulated time.
// Each .vtu is written whole (temporary file, then rename) and the .pvd is
// rewritten after every snapshot, so an interrupted run leaves a valid series.
#include <cstdint>
#include <string>
#include <vector>

#include <minnaert/engine/Math.h>
#include <minnaert/runtime/Snapshot.h>

namespace mn::app {

using runtime::ParticleSnapshot;

// Throws OutputError when the file cannot be written.
void writeVtu(const std::string& path, const ParticleSnapshot& s);

class PvdIndex {
public:
    explicit PvdIndex(std::string path) : path_(std::move(path)) {}
    // Adds a dataset (file relative to the .pvd) and rewrites the index.
    void add(double time, const std::string& relativeFile);
    std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        double time;
        std::string file;
    };
    std::string path_;
    std::vector<Entry> entries_;
};

}  // namespace mn::app
