#include "AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <minnaert/runtime/OutputError.h>

namespace mn::app {
using namespace mn::runtime;

void commitFile(const std::string& tmpPath, const std::string& path) {
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const int err = errno;
        std::remove(tmpPath.c_str());
        throw OutputError(path + ": cannot rename from " + tmpPath + ": " + std::strerror(err));
    }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    const std::string tmp = path + ".tmp";
    // No stray temporary file is left when anything fails (a full disk, a throwing writer).
    try {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw OutputError(tmp + ": cannot open for writing: " + std::strerror(errno));
        errno = 0;
        write(out);
        out.flush();
        if (!out)
            throw OutputError(path + ": write failed: " +
                              (errno ? std::string(std::strerror(errno)) : std::string("disk full?")));
        out.close();
        if (!out) throw OutputError(path + ": write failed on close: " + std::strerror(errno));
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    commitFile(tmp, path);
}

}  // namespace mn::app
