#pragma once
// Bubble events as CSV, one row per event, flushed every frame so that an
// interrupted run keeps every event up to its last frame.
#include <cstdint>
#include <cstdio>
#include <string>

namespace mn::app {

struct BubbleEventRow {
    double time = 0;            // simulated time [s]
    const char* kind = "";      // created, merged, split, popped, subgrid...
    std::int64_t bubble = -1;   // bubble id
    std::int64_t other = -1;    // the other bubble of a merge/split (-1: none)
    double radius = 0;          // [m]
    double x = 0, y = 0, z = 0;  // position [m]
    double depth = 0;           // below the free surface [m]
    double frequency = 0;       // Minnaert frequency [Hz] (0: not computed / culled)
    double damping = 0;         // amplitude decay rate [1/s]
    double glide = 0;           // van den Doel's xi [-]
    double amplitude = 0;       // relative amplitude [-]
    bool subgrid = false;       // a sub-grid (unresolved) bubble
    bool audible = false;       // acoustics says it is heard: a voice is asked for
    std::int64_t ends = -1;     // the bubble whose ring it ends (burst, absorbed; -1: none)
};

class BubbleEventCsv {
public:
    explicit BubbleEventCsv(const std::string& path);  // throws OutputError
    ~BubbleEventCsv();
    BubbleEventCsv(const BubbleEventCsv&) = delete;
    BubbleEventCsv& operator=(const BubbleEventCsv&) = delete;
    void add(const BubbleEventRow& row);
    void flush();
    std::uint64_t rows() const { return rows_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::uint64_t rows_ = 0;
};

}  // namespace mn::app
