#pragma once
// Bubble events as CSV, one row per event, flushed every frame so that an
// interrupted run keeps every event up to its last frame.
#include <cstdint>
#include <cstdio>
#include <string>

#include <minnaert/runtime/BubblePipeline.h>

namespace mn::app {

using runtime::BubbleEventRow;

class BubbleEventCsv {
public:
    explicit BubbleEventCsv(const std::string& path);  // throws OutputError
    ~BubbleEventCsv();
    BubbleEventCsv(const BubbleEventCsv&) = delete;
    BubbleEventCsv& operator=(const BubbleEventCsv&) = delete;
    void add(const BubbleEventRow& row);
    void flush();
    std::uint64_t rows() const { return rows_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::uint64_t rows_ = 0;
};

}  // namespace mn::app
