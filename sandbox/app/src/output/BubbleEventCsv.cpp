#include "BubbleEventCsv.h"

#include <cerrno>
#include <cstring>

#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;

BubbleEventCsv::BubbleEventCsv(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw OutputError(path + ": cannot create: " + std::strerror(errno));
    std::fputs("time_s,kind,bubble,other,radius_m,x_m,y_m,z_m,depth_m,frequency_hz,damping_per_s,"
               "glide,amplitude,subgrid,audible\n",
               file_);
    flush();
}

BubbleEventCsv::~BubbleEventCsv() {
    if (file_) std::fclose(file_);
}

void BubbleEventCsv::add(const BubbleEventRow& r) {
    std::fprintf(file_, "%.6f,%s,%lld,%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d\n",
                 r.time, r.kind, static_cast<long long>(r.bubble), static_cast<long long>(r.other),
                 r.radius, r.x, r.y, r.z, r.depth, r.frequency, r.damping, r.glide, r.amplitude,
                 r.subgrid ? 1 : 0, r.audible ? 1 : 0);
    ++rows_;
}

void BubbleEventCsv::flush() {
    if (std::fflush(file_) != 0) throw OutputError(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace mn::app
