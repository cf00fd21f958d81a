#include "OutputChecks.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include <sndfile.h>
#include <stb_image.h>

namespace mn::test {

std::string slurpFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

PngInfo readPngInfo(const std::string& path) {
    PngInfo info;
    int n = 0;
    unsigned char* data = stbi_load(path.c_str(), &info.width, &info.height, &n, 4);
    if (!data) return info;
    info.ok = true;
    const std::size_t px = std::size_t(info.width) * std::size_t(info.height);
    for (std::size_t i = 1; i < px && info.uniform; ++i)
        if (std::memcmp(data + 4 * i, data, 4) != 0) info.uniform = false;
    stbi_image_free(data);
    return info;
}

WavInfo readWavInfo(const std::string& path) {
    WavInfo w;
    SF_INFO si{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &si);
    if (!f) return w;
    w.ok = true;
    w.sampleRate = si.samplerate;
    w.channels = si.channels;
    w.frames = si.frames;
    std::vector<float> buf(4096 * std::size_t(si.channels));
    double sum = 0;
    std::int64_t count = 0;
    for (;;) {
        const sf_count_t got = sf_readf_float(f, buf.data(), 4096);
        if (got <= 0) break;
        for (std::size_t i = 0; i < std::size_t(got) * std::size_t(si.channels); ++i) {
            w.peak = std::max(w.peak, double(std::fabs(buf[i])));
            sum += double(buf[i]) * buf[i];
            ++count;
        }
    }
    w.rms = count ? std::sqrt(sum / double(count)) : 0;
    sf_close(f);
    return w;
}

std::vector<float> readWavSamples(const std::string& path, int* sampleRate, int* channels) {
    SF_INFO si{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &si);
    if (!f) return {};
    std::vector<float> out(std::size_t(si.frames) * std::size_t(si.channels));
    const sf_count_t got = sf_readf_float(f, out.data(), si.frames);
    out.resize(std::size_t(std::max<sf_count_t>(got, 0)) * std::size_t(si.channels));
    sf_close(f);
    if (sampleRate) *sampleRate = si.samplerate;
    if (channels) *channels = si.channels;
    return out;
}

nlohmann::json readJsonFile(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error(path + ": missing");
    return nlohmann::json::parse(f);
}

namespace {
std::uint64_t attrU64(const std::string& tag, const char* name, bool* found) {
    const std::string key = std::string(name) + "=\"";
    const auto p = tag.find(key);
    if (p == std::string::npos) {
        *found = false;
        return 0;
    }
    *found = true;
    return std::stoull(tag.substr(p + key.size()));
}
std::string attr(const std::string& tag, const char* name) {
    const std::string key = std::string(name) + "=\"";
    const auto p = tag.find(key);
    if (p == std::string::npos) return {};
    const auto e = tag.find('"', p + key.size());
    return tag.substr(p + key.size(), e - p - key.size());
}
std::size_t typeSize(const std::string& t) {
    if (t == "Float32" || t == "Int32" || t == "UInt32") return 4;
    if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
    if (t == "UInt8" || t == "Int8") return 1;
    return 0;
}
}  // namespace

VtuInfo readVtuInfo(const std::string& path) {
    VtuInfo v;
    const std::string s = slurpFile(path);
    if (s.empty()) {
        v.error = "empty or missing";
        return v;
    }
    const auto piece = s.find("<Piece ");
    const auto appended = s.find("<AppendedData encoding=\"raw\">");
    if (piece == std::string::npos || appended == std::string::npos ||
        s.find("</VTKFile>") == std::string::npos) {
        v.error = "not a complete raw-appended VTU file";
        return v;
    }
    bool found = false;
    const std::string pieceTag = s.substr(piece, s.find('>', piece) - piece);
    v.points = attrU64(pieceTag, "NumberOfPoints", &found);
    if (!found) {
        v.error = "no NumberOfPoints";
        return v;
    }
    const std::size_t dataStart = s.find('_', appended) + 1;
    // Walk every DataArray header: its block must sit at its offset with the right size.
    std::size_t at = piece;
    bool inPointData = false;
    while ((at = s.find("<", at + 1)) < appended) {
        const std::string tag = s.substr(at, s.find('>', at) - at);
        if (tag.rfind("<PointData", 0) == 0) inPointData = true;
        if (tag.rfind("</PointData", 0) == 0) inPointData = false;
        if (tag.rfind("<DataArray", 0) != 0) continue;
        const std::string type = attr(tag, "type");
        const std::string name = attr(tag, "Name");
        const std::uint64_t comps = attrU64(tag, "NumberOfComponents", &found);
        const std::uint64_t offset = attrU64(tag, "offset", &found);
        if (!found || typeSize(type) == 0) {
            v.error = "bad DataArray header: " + tag;
            return v;
        }
        if (dataStart + offset + 8 > s.size()) {
            v.error = "offset past the end in " + name;
            return v;
        }
        std::uint64_t bytes = 0;
        std::memcpy(&bytes, s.data() + dataStart + offset, 8);
        if (bytes != v.points * comps * typeSize(type) || dataStart + offset + 8 + bytes > s.size()) {
            v.error = "block '" + name + "' holds " + std::to_string(bytes) + " bytes, expected " +
                      std::to_string(v.points * comps * typeSize(type));
            return v;
        }
        if (name.empty() && type == "Float32" && comps == 3) {  // Points
            const float* p = reinterpret_cast<const float*>(s.data() + dataStart + offset + 8);
            for (std::uint64_t i = 0; i < 3 * v.points; ++i)
                if (!std::isfinite(p[i])) v.finite = false;
        }
        if (inPointData) v.arrays.push_back(name);
    }
    v.ok = true;
    return v;
}

VtuColumns readVtuColumns(const std::string& path) {
    VtuColumns c;
    if (!readVtuInfo(path).ok) return c;
    const std::string s = slurpFile(path);
    const auto piece = s.find("<Piece ");
    const auto appended = s.find("<AppendedData encoding=\"raw\">");
    bool found = false;
    const std::uint64_t n = attrU64(s.substr(piece, s.find('>', piece) - piece), "NumberOfPoints", &found);
    const std::size_t dataStart = s.find('_', appended) + 1;
    std::size_t at = piece;
    while ((at = s.find("<", at + 1)) < appended) {
        const std::string tag = s.substr(at, s.find('>', at) - at);
        if (tag.rfind("<DataArray", 0) != 0) continue;
        const std::string type = attr(tag, "type");
        const std::string name = attr(tag, "Name");
        const std::uint64_t comps = attrU64(tag, "NumberOfComponents", &found);
        const char* data = s.data() + dataStart + attrU64(tag, "offset", &found) + 8;
        if (name.empty() && type == "Float32" && comps == 3) {
            const float* p = reinterpret_cast<const float*>(data);
            for (std::uint64_t i = 0; i < n; ++i) c.y.push_back(p[3 * i + 1]);
        } else if (name == "phase" && type == "UInt8") {
            c.phase.assign(reinterpret_cast<const std::uint8_t*>(data), reinterpret_cast<const std::uint8_t*>(data) + n);
        } else if (name == "pressure" && type == "Float32") {
            const float* p = reinterpret_cast<const float*>(data);
            c.pressure.assign(p, p + n);
        }
    }
    c.ok = c.y.size() == n && c.pressure.size() == n;
    return c;
}

std::vector<PvdEntry> readPvd(const std::string& path) {
    std::vector<PvdEntry> out;
    const std::string s = slurpFile(path);
    static const std::regex re("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[1].str()), (*it)[2].str()});
    return out;
}

CsvInfo readBubbleCsv(const std::string& path) {
    CsvInfo c;
    std::ifstream f(path);
    if (!f) return c;
    std::string line;
    if (!std::getline(f, line) || line.rfind("time_s,kind,", 0) != 0) return c;
    c.ok = true;
    while (std::getline(f, line)) {
        if (line.empty()) continue;
        std::vector<std::string> cols;
        std::stringstream ss(line);
        std::string col;
        while (std::getline(ss, col, ',')) cols.push_back(col);
        if (cols.size() != 15) {
            c.ok = false;
            return c;
        }
        ++c.rows;
        ++c.kinds[cols[1]];
        if (cols[14] == "1") {
            ++c.audible;
            c.audibleTimes.push_back(std::stod(cols[0]));
        }
    }
    return c;
}

}  // namespace mn::test
