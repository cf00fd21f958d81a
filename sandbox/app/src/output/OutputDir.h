#pragma once
// The output folder of a run and the names of the files in it.
#include <string>

namespace mn::app {

class OutputDir {
public:
    // Creates the folder (and parents); throws OutputError when it cannot.
    explicit OutputDir(std::string dir);
    const std::string& dir() const { return dir_; }
    std::string file(const std::string& name) const;  // dir/name
    std::string framePath(int index) const;           // dir/frames/frame_00000.png
    std::string snapshotPath(int index) const;        // dir/particles/particles_00000.vtu
    std::string snapshotRelative(int index) const;    // particles/particles_00000.vtu
    // Removes files of an earlier run that this run would write (frames, snapshots) and
    // marks the folder as a run's (.minnaert-output). Throws OutputError, removing
    // nothing, when the folder holds files of those names but neither the mark nor an
    // earlier run's metrics.json (--out pointed at a folder that is not this program's).
    void clearPrevious() const;

private:
    std::string dir_;
};

}  // namespace mn::app
