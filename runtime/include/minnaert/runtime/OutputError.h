#pragma once
// An output file or device could not be written or opened (exit code 4).
#include <stdexcept>

namespace mn::runtime {

class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace mn::runtime
