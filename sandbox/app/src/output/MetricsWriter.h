#pragma once
// Metrics JSON (per-system timings, counts, density error, real-time factor),
// written whole at the end of a run and on failure or interrupt.
#include <string>

#include <nlohmann/json.hpp>

#include <minnaert/engine/StepTimings.h>

namespace mn::app {

// Per-system timings as a JSON array [{name, runs, meanMs, totalMs, lastMs}].
nlohmann::json timingsToJson(const StepTimings& timings);

// Writes the JSON (indented) atomically; throws OutputError.
void writeJsonFile(const std::string& path, const nlohmann::json& j);

// metrics.json at the start of a run: {"status": "running", ...} padded with
// spaces to kMetricsReserve bytes, so the final file can reuse its disk blocks.
inline constexpr std::size_t kMetricsReserve = 64 * 1024;
void reserveMetricsFile(const std::string& path, const std::string& scene, const std::string& sceneFile);
// The final metrics.json: written whole (temporary file, rename); when that fails
// (a full disk) and the text fits, written over the reserved file in place
// (JSON padded with spaces). Throws OutputError when neither works.
void writeMetricsFile(const std::string& path, const nlohmann::json& j);
// The process's peak resident memory [B] (getrusage), 0 when unknown.
double peakResidentBytes();

}  // namespace mn::app
