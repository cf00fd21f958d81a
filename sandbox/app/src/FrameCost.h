#pragma once
// What making one picture costs, stage by stage: the surface extraction's stages, the
// rest of the frame's building, drawing, reading the pixels back and writing the PNG.
// Mean and largest per frame, over the frames so far (metrics.json "frameCost", the
// headless run's summary).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mn::app {

class FrameCost {
public:
    // Adds ms to the named stage of the current frame (stages keep their first order).
    void add(const char* name, double ms);
    void endFrame();
    std::uint64_t frames() const { return frames_; }
    double meanMs(const std::string& name) const;
    // {"frames": n, "stages": [{"name", "meanMs", "maxMs"}, ...]}
    nlohmann::json json() const;
    // "surface 12.1 (bin 0.4, field+mesh 9.2, merge 0.3, smooth 2.2), build 0.8, ..." [ms, mean]
    std::string summary() const;

private:
    struct Stage {
        std::string name;
        double frameMs = 0, totalMs = 0, maxMs = 0;
    };
    std::vector<Stage> stages_;
    std::uint64_t frames_ = 0;
};

}  // namespace mn::app
