#include "FrameCost.h"

#include <algorithm>
#include <sstream>

namespace mn::app {

void FrameCost::add(const char* name, double ms) {
    for (Stage& s : stages_)
        if (s.name == name) {
            s.frameMs += ms;
            return;
        }
    stages_.push_back({name, ms, 0, 0});
}

void FrameCost::endFrame() {
    for (Stage& s : stages_) {
        s.totalMs += s.frameMs;
        s.maxMs = std::max(s.maxMs, s.frameMs);
        s.frameMs = 0;
    }
    ++frames_;
}

double FrameCost::meanMs(const std::string& name) const {
    for (const Stage& s : stages_)
        if (s.name == name) return frames_ ? s.totalMs / double(frames_) : 0.0;
    return 0.0;
}

nlohmann::json FrameCost::json() const {
    nlohmann::json stages = nlohmann::json::array();
    for (const Stage& s : stages_)
        stages.push_back({{"name", s.name}, {"meanMs", meanMs(s.name)}, {"maxMs", s.maxMs}});
    return {{"frames", frames_}, {"stages", stages}};
}

std::string FrameCost::summary() const {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(1);
    bool first = true, inSub = false;
    for (const Stage& s : stages_) {
        // "surface.bin" and the like go in brackets after "surface".
        const auto dot = s.name.find('.');
        const bool sub = dot != std::string::npos;
        if (sub) {
            o << (inSub ? ", " : " (") << s.name.substr(dot + 1) << ' ' << meanMs(s.name);
            inSub = true;
            continue;
        }
        if (inSub) o << ')';
        inSub = false;
        o << (first ? "" : ", ") << s.name << ' ' << meanMs(s.name);
        first = false;
    }
    if (inSub) o << ')';
    return o.str();
}

}  // namespace mn::app
