#include "minnaert/engine/Config.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mn {

using nlohmann::json;

namespace {
std::string typeName(const json& j) {
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_boolean()) return "a boolean";
    if (j.is_array()) return "an array";
    if (j.is_object()) return "an object";
    return "null";
}
std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}
std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + ("'" + x + "'");
    return s;
}
}  // namespace

namespace {

// Line and column (1-based) of byte offset `byte` in text.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return {line, col};
}

// A SAX consumer that only follows where the parser is ("fluid.blocks[1].size[0]")
// and, on an error, keeps its position and token: the DOM parser's exceptions
// for numbers out of range carry neither.
class PathTracker {
public:
    using number_integer_t = json::number_integer_t;
    using number_unsigned_t = json::number_unsigned_t;
    using number_float_t = json::number_float_t;
    using string_t = json::string_t;
    using binary_t = json::binary_t;

    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(number_integer_t) { return value(); }
    bool number_unsigned(number_unsigned_t) { return value(); }
    bool number_float(number_float_t, const string_t&) { return value(); }
    bool string(string_t&) { return value(); }
    bool binary(binary_t&) { return value(); }
    bool start_object(std::size_t) {
        stack_.push_back({false, 0, {}});
        return true;
    }
    bool key(string_t& k) {
        stack_.back().key = k;
        return true;
    }
    bool end_object() {
        stack_.pop_back();
        return value();
    }
    bool start_array(std::size_t) {
        stack_.push_back({true, 0, {}});
        return true;
    }
    bool end_array() {
        stack_.pop_back();
        return value();
    }
    bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception&) {
        position_ = position;
        token_ = token;
        failed_ = true;
        return false;
    }

    bool failed() const { return failed_; }
    std::size_t position() const { return position_; }  // bytes read when the error was found
    const std::string& token() const { return token_; }
    std::string path() const {
        std::string p;
        for (const Frame& f : stack_) {
            if (f.array) p += "[" + std::to_string(f.index) + "]";
            else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
        }
        return p;
    }

private:
    struct Frame {
        bool array;
        std::size_t index;
        std::string key;
    };
    bool value() {
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        return true;
    }
    // The element being read is at the top: an array's index counts those before it.
    std::vector<Frame> stack_;
    std::size_t position_ = 0;
    std::string token_;
    bool failed_ = false;
};

}  // namespace

ConfigReader ConfigReader::fromFile(const std::string& path) {
    // Checked before anything is read: a device (/dev/zero) or a FIFO would be read
    // forever or block in open(), a directory would read as an empty file.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw ConfigError(path + ": cannot open the file: " + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw ConfigError(path + ": cannot read the file: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw ConfigError(path + ": is a directory, not a scene file");
    if (!S_ISREG(st.st_mode))
        throw ConfigError(path + ": is not a regular file (a device, FIFO or socket); a scene file must be a plain file");
    const std::string tooBig = path + ": the file is larger than " + std::to_string(kMaxFileBytes) +
                               " bytes (1 MiB), the limit for a scene file";
    if (st.st_size > off_t(kMaxFileBytes)) throw ConfigError(tooBig);
    std::string text(std::size_t(st.st_size), '\0');
    std::size_t got = 0;
    for (;;) {
        if (got == text.size()) {
            if (text.size() > kMaxFileBytes) throw ConfigError(tooBig);
            text.resize(std::min<std::size_t>(text.size() + 4096, kMaxFileBytes + 1));  // the file grew
        }
        const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw ConfigError(path + ": cannot read the file: " + std::strerror(errno));
        }
        if (n == 0) break;
        got += std::size_t(n);
    }
    text.resize(got);
    return fromString(text, path);
}

ConfigReader ConfigReader::fromString(const std::string& text, const std::string& source) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        // e.byte is the offset of the error; turn it into a line and column.
        const auto [line, col] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string what = e.what();
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        throw ConfigError(source + ":" + std::to_string(line) + ":" + std::to_string(col) +
                          ": JSON " + what);
    } catch (const json::exception& e) {
        // Numbers beyond the range of a double (1e400): find where, and in which field.
        PathTracker t;
        json::sax_parse(text, &t);
        if (!t.failed()) throw ConfigError(source + ": JSON " + e.what());
        const std::size_t start = t.position() >= t.token().size() ? t.position() - t.token().size() : 0;
        const auto [line, col] = lineColumn(text, start);
        const std::string field = t.path();
        throw ConfigError(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
                          (field.empty() ? std::string() : field + ": ") + "the number " + t.token() +
                          " is beyond the range of a double (about 1.8e308)");
    }
    if (!j.is_object()) throw ConfigError(source + ": the top level must be a JSON object, not " + typeName(j));
    auto root = std::make_shared<const json>(std::move(j));
    const json* node = root.get();
    return ConfigReader(std::move(root), node, source, "");
}

ConfigReader::ConfigReader(std::shared_ptr<const json> root, const json* node, std::string source,
                           std::string path)
    : root_(std::move(root)), node_(node), source_(std::move(source)), path_(std::move(path)) {}

std::string ConfigReader::where(const std::string& key) const {
    std::string p = path_;
    if (!key.empty()) p += (p.empty() ? "" : ".") + key;
    return source_ + (p.empty() ? "" : ": " + p);
}

void ConfigReader::fail(const std::string& key, const std::string& message) const {
    throw ConfigError(where(key) + ": " + message);
}

bool ConfigReader::has(const std::string& key) const {
    return node_ && node_->contains(key);
}

const json* ConfigReader::get(const std::string& key) {
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) read_.push_back(key);
    if (!node_) return nullptr;
    auto it = node_->find(key);
    return it == node_->end() ? nullptr : &*it;
}

namespace {
void checkRange(const ConfigReader& r, const std::string& key, double v, Range range) {
    if (!std::isfinite(v)) r.fail(key, "must be a finite number");
    const bool low = range.exclusiveMin ? !(v > range.min) : !(v >= range.min);
    if (low || v > range.max) {
        std::string bounds = (range.exclusiveMin ? "(" : "[") + fmt(range.min) + ", " + fmt(range.max) + "]";
        r.fail(key, "value " + fmt(v) + " is out of range " + bounds);
    }
    // Values are used as floats: one that would become 0, a denormal or infinity is nonsense.
    if (v != 0 && std::fabs(v) < FLT_MIN)
        r.fail(key, "value " + fmt(v) + " is too close to 0 (the smallest usable magnitude is " + fmt(FLT_MIN) + ")");
    if (std::fabs(v) > FLT_MAX)
        r.fail(key, "value " + fmt(v) + " is too large (the largest usable magnitude is " + fmt(FLT_MAX) + ")");
}
}  // namespace

double ConfigReader::number(const std::string& key, double fallback, Range range) {
    const json* j = get(key);
    if (!j) return fallback;
    if (!j->is_number()) fail(key, "must be a number, got " + typeName(*j));
    const double v = j->get<double>();
    checkRange(*this, key, v, range);
    return v;
}

double ConfigReader::requiredNumber(const std::string& key, Range range) {
    if (!has(key)) {
        get(key);
        fail(key, "is required (a number)");
    }
    return number(key, 0, range);
}

int ConfigReader::integer(const std::string& key, int fallback, Range range) {
    const json* j = get(key);
    if (!j) return fallback;
    if (!j->is_number()) fail(key, "must be a whole number, got " + typeName(*j));
    // 12, 12.0, 1.2e1 and -0.0 are whole numbers; 1e19 and 1e308 are whole but out of range.
    const double v = j->get<double>();
    if (j->is_number_float() && std::isfinite(v) && v != std::floor(v))
        fail(key, "must be a whole number, got the fraction " + fmt(v));
    checkRange(*this, key, v, range);
    if (v < double(INT_MIN) || v > double(INT_MAX))
        fail(key, "value " + fmt(v) + " is out of range for a whole number here");
    return static_cast<int>(v) + 0;  // -0.0 reads as 0
}

bool ConfigReader::boolean(const std::string& key, bool fallback) {
    const json* j = get(key);
    if (!j) return fallback;
    if (!j->is_boolean()) fail(key, "must be true or false, got " + typeName(*j));
    return j->get<bool>();
}

std::string ConfigReader::string(const std::string& key, const std::string& fallback) {
    const json* j = get(key);
    if (!j) return fallback;
    if (!j->is_string()) fail(key, "must be a string, got " + typeName(*j));
    return j->get<std::string>();
}

std::string ConfigReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& valid) {
    const std::string v = string(key, fallback);
    if (std::find(valid.begin(), valid.end(), v) == valid.end())
        fail(key, "unknown value '" + v + "'; valid values are " + list(valid));
    return v;
}

Vec3f ConfigReader::vec3(const std::string& key, Vec3f fallback, Range range) {
    const json* j = get(key);
    if (!j) return fallback;
    if (!j->is_array() || j->size() != 3)
        fail(key, "must be an array of 3 numbers [x, y, z], got " + typeName(*j));
    Vec3f v;
    for (int i = 0; i < 3; ++i) {
        if (!(*j)[i].is_number()) fail(key, "must be an array of 3 numbers [x, y, z]");
        const double x = (*j)[i].get<double>();
        checkRange(*this, key, x, range);
        v[i] = static_cast<float>(x);
    }
    return v;
}

Vec3f ConfigReader::requiredVec3(const std::string& key, Range range) {
    if (!has(key)) {
        get(key);
        fail(key, "is required (an array of 3 numbers)");
    }
    return vec3(key, {}, range);
}

ConfigReader ConfigReader::object(const std::string& key) {
    const json* j = get(key);
    const std::string p = path_.empty() ? key : path_ + "." + key;
    if (!j) return ConfigReader(root_, nullptr, source_, p);
    if (!j->is_object()) fail(key, "must be an object {...}, got " + typeName(*j));
    return ConfigReader(root_, j, source_, p);
}

std::vector<ConfigReader> ConfigReader::objects(const std::string& key) {
    const json* j = get(key);
    std::vector<ConfigReader> out;
    if (!j) return out;
    if (!j->is_array()) fail(key, "must be an array of objects, got " + typeName(*j));
    const std::string p = path_.empty() ? key : path_ + "." + key;
    for (std::size_t i = 0; i < j->size(); ++i) {
        const json& e = (*j)[i];
        const std::string pi = p + "[" + std::to_string(i) + "]";
        if (!e.is_object()) throw ConfigError(source_ + ": " + pi + ": must be an object, got " + typeName(e));
        out.emplace_back(root_, &e, source_, pi);
    }
    return out;
}

std::vector<double> ConfigReader::numbers(const std::string& key) {
    const json* j = get(key);
    std::vector<double> out;
    if (!j) return out;
    if (!j->is_array()) fail(key, "must be an array of numbers, got " + typeName(*j));
    for (const json& e : *j) {
        if (!e.is_number()) fail(key, "must be an array of numbers");
        out.push_back(e.get<double>());
    }
    return out;
}

void ConfigReader::finish() const {
    if (!node_) return;
    for (auto it = node_->begin(); it != node_->end(); ++it) {
        if (std::find(read_.begin(), read_.end(), it.key()) == read_.end()) {
            std::vector<std::string> valid = read_;
            std::sort(valid.begin(), valid.end());
            throw ConfigError(where(it.key()) + ": unknown field '" + it.key() + "'" +
                              (valid.empty() ? std::string(" (this section takes no fields)")
                                             : "; valid fields here are " + list(valid)));
        }
    }
}

}  // namespace mn
