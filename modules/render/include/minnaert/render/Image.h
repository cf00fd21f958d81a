#pragma once
// An 8-bit RGBA image (rows top to bottom), PNG input/output through
// stb_image(_write) (Debian's libstb-dev), and a per-pixel comparison for
// reference-image tests. This is the project's one PNG writer: the app's frames
// and the benchmarks' pictures go through it.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mn::render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, first row is the top

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

// Writes the whole file or nothing: encoded in memory, written to "<path>.tmp"
// with every write checked, then renamed over path (a reader or an interrupted
// run never sees a truncated PNG). Creates parent directories. Throws
// RenderError naming the path on failure.
void writePng(const std::string& path, const Image& image);
// rgba: width*height*4 bytes; bottomUp: the first row is the bottom (glReadPixels).
void writePng(const std::string& path, int width, int height, std::span<const std::uint8_t> rgba,
              bool bottomUp = false);
Image readPng(const std::string& path);

struct ImageDifference {
    int maxChannelDifference = 0;   // largest |a - b| over all pixels and RGB channels
    double meanAbsDifference = 0;   // mean |a - b| over RGB channels
    double fractionOverTolerance = 0;  // pixels with any RGB channel differing by more than tolerance
};
// Images must have equal size (RenderError otherwise).
ImageDifference compareImages(const Image& a, const Image& b, int tolerance);

}  // namespace mn::render
