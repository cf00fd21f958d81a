#include "VtuWriter.h"

#include <cstring>
#include <ostream>
#include <sstream>

#include "AtomicFile.h"
#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;

namespace {

struct Array {
    const char* name;  // nullptr: the Points array
    const char* type;
    int components;
    const void* data;
    std::uint64_t bytes;
};

template <class T>
void appendRaw(std::ostream& out, const T* data, std::uint64_t bytes) {
    out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    if (bytes) out.write(reinterpret_cast<const char*>(data), std::streamsize(bytes));
}

}  // namespace

void writeVtu(const std::string& path, const ParticleSnapshot& s) {
    static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f must be three packed floats");
    const std::uint64_t n = s.size();
    auto check = [&](std::size_t m, const char* what) {
        if (m != 0 && m != n)
            throw OutputError(path + ": snapshot column '" + what + "' has " + std::to_string(m) +
                              " values for " + std::to_string(n) + " particles");
    };
    check(s.velocity.size(), "velocity");
    check(s.phase.size(), "phase");
    check(s.pressure.size(), "pressure");
    check(s.density.size(), "density");
    check(s.bubble.size(), "bubble");

    std::vector<std::int64_t> connectivity(n), offsets(n);
    for (std::uint64_t i = 0; i < n; ++i) {
        connectivity[i] = std::int64_t(i);
        offsets[i] = std::int64_t(i + 1);
    }
    const std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX

    std::vector<Array> points{{nullptr, "Float32", 3, s.position.data(), n * 12}};
    std::vector<Array> cells{{"connectivity", "Int64", 1, connectivity.data(), n * 8},
                             {"offsets", "Int64", 1, offsets.data(), n * 8},
                             {"types", "UInt8", 1, types.data(), n}};
    std::vector<Array> pointData;
    if (!s.velocity.empty()) pointData.push_back({"velocity", "Float32", 3, s.velocity.data(), n * 12});
    if (!s.phase.empty()) pointData.push_back({"phase", "UInt8", 1, s.phase.data(), n});
    if (!s.pressure.empty()) pointData.push_back({"pressure", "Float32", 1, s.pressure.data(), n * 4});
    if (!s.density.empty()) pointData.push_back({"density", "Float32", 1, s.density.data(), n * 4});
    if (!s.bubble.empty()) pointData.push_back({"bubble", "Int32", 1, s.bubble.data(), n * 4});

    writeFileAtomically(path, [&](std::ostream& out) {
        std::uint64_t offset = 0;
        auto header = [&](const Array& a) {
            out << "        <DataArray type=\"" << a.type << "\"";
            if (a.name) out << " Name=\"" << a.name << "\"";
            out << " NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\""
                << offset << "\"/>\n";
            offset += sizeof(std::uint64_t) + a.bytes;
        };
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
               "header_type=\"UInt64\">\n"
               "  <UnstructuredGrid>\n"
            << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
            << "      <Points>\n";
        for (const Array& a : points) header(a);
        out << "      </Points>\n      <Cells>\n";
        for (const Array& a : cells) header(a);
        out << "      </Cells>\n      <PointData";
        if (!s.phase.empty()) out << " Scalars=\"phase\"";
        out << ">\n";
        for (const Array& a : pointData) header(a);
        out << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n"
               "  <AppendedData encoding=\"raw\">\n   _";
        for (const auto* group : {&points, &cells, &pointData})
            for (const Array& a : *group) appendRaw(out, static_cast<const char*>(a.data), a.bytes);
        out << "\n  </AppendedData>\n</VTKFile>\n";
    });
}

void PvdIndex::add(double time, const std::string& relativeFile) {
    entries_.push_back({time, relativeFile});
    writeFileAtomically(path_, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <Collection>\n";
        out.precision(9);
        for (const Entry& e : entries_)
            out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\""
                << e.file << "\"/>\n";
        out << "  </Collection>\n</VTKFile>\n";
    });
}

}  // namespace mn::app
