#include "minnaert/render/Image.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <png.h>
#include <stb_image.h>

#include "minnaert/render/RenderError.h"

namespace mn::render {

namespace {

struct PngSink {
    std::vector<char>* out;
    std::string* error;
};

void pngWrite(png_structp png, png_bytep data, png_size_t size) {
    auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
    bool failed = false;
    try {
        sink->out->insert(sink->out->end(), reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size);
    } catch (const std::exception&) {
        failed = true;  // (libpng's error jump is taken outside the handler)
    }
    if (failed) png_error(png, "out of memory for the encoded PNG");
}
void pngFlush(png_structp) {}
void pngFail(png_structp png, png_const_charp message) {
    auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
    if (sink->error->empty()) *sink->error = message;
    png_longjmp(png, 1);
}
void pngWarn(png_structp, png_const_charp) {}

// Rows of 4-byte RGBA pixels (RGB written when rgb: the fourth byte dropped) to PNG bytes
// appended to out; false (and why) on a libpng error. Only plain data lives across the
// setjmp.
bool encodePng(const std::uint8_t* pixels, int width, int height, std::size_t stride, bool rgb,
               std::vector<char>& out, std::string& why) {
    PngSink sink{&out, &why};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, pngFail, pngWarn);
    if (!png) {
        why = "png_create_write_struct failed";
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        if (why.empty()) why = "libpng error";
        return false;
    }
    png_set_write_fn(png, &sink, pngWrite, pngFlush);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_write_info(png, info);
    if (rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows stay RGBA
    for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(pixels + stride * std::size_t(y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

void writePng(const std::string& path, int width, int height, std::span<const std::uint8_t> rgba, bool bottomUp) {
    const std::size_t stride = std::size_t(std::max(width, 0)) * 4;
    if (width <= 0 || height <= 0 || rgba.size() < stride * std::size_t(height))
        throw RenderError("writePng: " + path + ": frame buffer smaller than " + std::to_string(width) + "x" +
                          std::to_string(height) + " RGBA");
    std::vector<std::uint8_t> flipped;
    const std::uint8_t* pixels = rgba.data();
    if (bottomUp) {
        flipped.resize(stride * std::size_t(height));
        for (int y = 0; y < height; ++y)
            std::memcpy(&flipped[stride * std::size_t(y)], rgba.data() + stride * std::size_t(height - 1 - y), stride);
        pixels = flipped.data();
    }
    // Encoded in memory (libpng, zlib level 1 and the Sub filter: a 1280 x 720 frame in about
    // 16 ms against about 100 ms with stb_image_write's own deflate, and a smaller file),
    // then written and checked, so that a full disk never leaves a truncated PNG. An opaque
    // frame is written as RGB.
    bool opaque = true;
    for (int y = 0; y < height && opaque; ++y) {
        const std::uint8_t* row = pixels + stride * std::size_t(y);
        for (int x = 0; x < width; ++x)
            if (row[4 * x + 3] != 255) {
                opaque = false;
                break;
            }
    }
    std::vector<char> png;
    png.reserve(stride * std::size_t(height) / 2);
    std::string why;
    if (!encodePng(pixels, width, height, stride, opaque, png, why))
        throw RenderError("writePng: " + path + ": cannot encode PNG: " + why);
    const std::filesystem::path p(path);
    std::error_code ec;
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw RenderError("writePng: cannot create " + tmp + ": " + std::strerror(errno));
        out.write(png.data(), std::streamsize(png.size()));
        out.close();
        if (!out) {
            const int err = errno;
            std::filesystem::remove(tmp, ec);
            throw RenderError("writePng: cannot write " + tmp + ": " + std::strerror(err));
        }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message();
        std::filesystem::remove(tmp, ec);
        throw RenderError("writePng: cannot rename " + tmp + " to " + path + ": " + why);
    }
}

void writePng(const std::string& path, const Image& image) {
    if (image.rgba.size() != std::size_t(std::max(image.width, 0)) * std::size_t(std::max(image.height, 0)) * 4)
        throw RenderError("writePng: " + path + ": image has no pixels or a wrong buffer size");
    writePng(path, image.width, image.height, image.rgba, false);
}

Image readPng(const std::string& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        throw RenderError("readPng: cannot read " + path + ": " + (why ? why : "unknown error"));
    }
    Image image{w, h, std::vector<std::uint8_t>(data, data + std::size_t(w) * h * 4)};
    stbi_image_free(data);
    return image;
}

ImageDifference compareImages(const Image& a, const Image& b, int tolerance) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
        throw RenderError("compareImages: sizes differ (" + std::to_string(a.width) + "x" +
                          std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                          std::to_string(b.height) + ")");
    ImageDifference d;
    const std::size_t pixels = std::size_t(a.width) * a.height;
    if (pixels == 0) return d;
    double sum = 0;
    std::size_t over = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
            worst = std::max(worst, diff);
            sum += diff;
        }
        d.maxChannelDifference = std::max(d.maxChannelDifference, worst);
        if (worst > tolerance) ++over;
    }
    d.meanAbsDifference = sum / double(pixels * 3);
    d.fractionOverTolerance = double(over) / double(pixels);
    return d;
}

}  // namespace mn::render
