#pragma once
// Reading configuration (scene files) with errors that name the problem.
//
// ConfigReader wraps one JSON object together with its place in the file
// ("scenes/drop.json: fluid.blocks[1].size"). Every get names the field it
// reads; finish() reports any field that nobody read (a typo, an unknown
// option) with the list of valid names. Values are checked against ranges and
// enumerations at read time. Modules each read their own section, so one
// declaration (the get call with its default and range) feeds loader and docs.
//
//   ConfigReader r = ConfigReader::fromFile("scenes/drop.json");
//   double h = r.number("spacing", 0.01, {.min = 1e-4, .max = 1.0});
//   std::string s = r.choice("solver", "dfsph", {"wcsph", "tait", "dfsph"});
//   ConfigReader fluid = r.object("fluid");
//   r.finish();  // throws ConfigError: "scenes/drop.json: unknown field 'solvr' ..."
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "minnaert/engine/Math.h"

namespace mn {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Range {
    double min = -1e300;
    double max = 1e300;
    bool exclusiveMin = false;  // min < value instead of min <= value
};

class ConfigReader {
public:
    // The largest scene file fromFile reads [bytes]; a larger one is refused unread.
    static constexpr std::size_t kMaxFileBytes = std::size_t(1) << 20;
    // Parses a file; a syntax error names the file, line and column. Only a regular
    // file up to kMaxFileBytes is read (a directory, device or FIFO is refused).
    static ConfigReader fromFile(const std::string& path);
    static ConfigReader fromString(const std::string& text, const std::string& source = "<string>");
    ConfigReader(std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node,
                 std::string source, std::string path);

    bool has(const std::string& key) const;
    double number(const std::string& key, double fallback, Range range = {});
    double requiredNumber(const std::string& key, Range range = {});
    int integer(const std::string& key, int fallback, Range range = {});
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key, const std::string& fallback);
    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& valid);
    Vec3f vec3(const std::string& key, Vec3f fallback, Range range = {});
    Vec3f requiredVec3(const std::string& key, Range range = {});
    // A nested object (an empty reader when absent and optional).
    ConfigReader object(const std::string& key);
    // An array of objects.
    std::vector<ConfigReader> objects(const std::string& key);
    std::vector<double> numbers(const std::string& key);

    // Throws ConfigError for any field not read, listing the valid ones.
    void finish() const;
    // Throws ConfigError naming this place: "file: path.key: message".
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    std::string where(const std::string& key = "") const;
    const nlohmann::json* node() const { return node_; }
    const std::string& source() const { return source_; }

private:
    const nlohmann::json* get(const std::string& key);
    std::shared_ptr<const nlohmann::json> root_;
    const nlohmann::json* node_;  // null: absent optional section
    std::string source_, path_;
    std::vector<std::string> read_;
};

}  // namespace mn
