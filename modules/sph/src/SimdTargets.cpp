#include "minnaert/sph/SimdTargets.h"

#include <stdexcept>

#include "NeighbourSearch.h"
#include "hwy/highway.h"
#include "hwy/targets.h"

// This file is compiled with the same HWY_* definitions as the per-target sources, so
// HWY_TARGETS (read by SupportedAndGeneratedTargets) is the set they were compiled for.

namespace mn::sph {

namespace {
// Read once, before setSimdTarget narrows what Highway reports as supported.
const std::vector<std::int64_t>& allTargets() {
    static const std::vector<std::int64_t> all = hwy::SupportedAndGeneratedTargets();
    return all;
}
}  // namespace

std::vector<std::string> simdTargets() {
    std::vector<std::string> names;
    for (const std::int64_t t : allTargets()) names.emplace_back(hwy::TargetName(t));
    return names;
}

std::string simdTarget() { return hwy::TargetName(searchTarget()); }

void setSimdTarget(const std::string& name) {
    const std::vector<std::int64_t>& all = allTargets();
    if (name.empty()) {
        hwy::SetSupportedTargetsForTest(0);  // back to what the CPU supports
        return;
    }
    std::string choices;
    for (const std::int64_t t : all) {
        if (name == hwy::TargetName(t)) {
            hwy::SetSupportedTargetsForTest(t);
            return;
        }
        choices += (choices.empty() ? "" : ", ") + std::string(hwy::TargetName(t));
    }
    throw std::invalid_argument("SIMD target '" + name + "' is not compiled in or not supported by this CPU (choices: " +
                                choices + ")");
}

}  // namespace mn::sph
