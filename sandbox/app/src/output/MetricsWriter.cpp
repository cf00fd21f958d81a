#include "MetricsWriter.h"

#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>

#include "AtomicFile.h"
#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;

nlohmann::json timingsToJson(const StepTimings& timings) {
    nlohmann::json a = nlohmann::json::array();
    for (const StepTimings::Entry& e : timings.entries())
        a.push_back({{"name", e.name},
                     {"runs", e.runs},
                     {"meanMs", e.meanMs()},
                     {"totalMs", e.totalMs},
                     {"lastMs", e.lastMs}});
    return a;
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
    writeFileAtomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
}

void reserveMetricsFile(const std::string& path, const std::string& scene, const std::string& sceneFile) {
    const nlohmann::json j{{"scene", scene}, {"sceneFile", sceneFile}, {"status", "running"}};
    std::string text = j.dump(2) + '\n';
    if (text.size() < kMetricsReserve) text.resize(kMetricsReserve, ' ');
    text.back() = '\n';
    writeFileAtomically(path, [&](std::ostream& out) { out.write(text.data(), std::streamsize(text.size())); });
}

void writeMetricsFile(const std::string& path, const nlohmann::json& j) {
    const std::string text = j.dump(2) + '\n';
    try {
        writeFileAtomically(path, [&](std::ostream& out) { out << text; });
        return;
    } catch (const OutputError& first) {
        // In place over the reserved file: no new blocks needed.
        std::FILE* f = std::fopen(path.c_str(), "r+b");
        if (!f) throw;
        std::fseek(f, 0, SEEK_END);
        const long size = std::ftell(f);
        if (size < 0 || std::size_t(size) < text.size()) {
            std::fclose(f);
            throw;
        }
        std::string padded = text;
        padded.resize(std::size_t(size), ' ');
        padded.back() = '\n';
        std::rewind(f);
        const bool ok = std::fwrite(padded.data(), 1, padded.size(), f) == padded.size() && std::fflush(f) == 0;
        const bool closed = std::fclose(f) == 0;
        if (!ok || !closed) throw OutputError(std::string(first.what()) + "; writing in place failed too");
    }
}

double peakResidentBytes() {
    struct rusage u {};
    if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
    return double(u.ru_maxrss) * 1024.0;  // Linux: KiB
}

}  // namespace mn::app
