#include "minnaert/render/Image.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "minnaert/render/RenderError.h"

namespace mn::render {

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
    // Encoded in memory, then written and checked: stb's own file writer ignores
    // write errors (a full disk would leave a truncated PNG).
    std::vector<char> png;
    auto append = [](void* context, void* data, int size) {
        auto* v = static_cast<std::vector<char>*>(context);
        v->insert(v->end(), static_cast<const char*>(data), static_cast<const char*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &png, width, height, 4, pixels, int(stride)))
        throw RenderError("writePng: " + path + ": cannot encode PNG");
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
