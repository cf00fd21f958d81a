#include "PngWriter.h"

#include <cstring>
#include <ostream>
#include <vector>

#include <stb_image_write.h>

#include "AtomicFile.h"
#include "OutputError.h"

namespace mn::app {

void writePng(const std::string& path, int width, int height, std::span<const std::uint8_t> rgba,
              bool bottomUp) {
    const std::size_t stride = std::size_t(width) * 4;
    if (rgba.size() < stride * std::size_t(height))
        throw OutputError(path + ": frame buffer smaller than " + std::to_string(width) + "x" +
                          std::to_string(height));
    std::vector<std::uint8_t> flipped;
    const std::uint8_t* pixels = rgba.data();
    if (bottomUp) {
        flipped.resize(stride * std::size_t(height));
        for (int y = 0; y < height; ++y)
            std::memcpy(&flipped[stride * std::size_t(y)],
                        rgba.data() + stride * std::size_t(height - 1 - y), stride);
        pixels = flipped.data();
    }
    // Encoded in memory, then written and checked like every other file: stb's own
    // file writer ignores write errors (a full disk left a truncated PNG).
    std::vector<char> png;
    auto append = [](void* context, void* data, int size) {
        auto* v = static_cast<std::vector<char>*>(context);
        v->insert(v->end(), static_cast<const char*>(data), static_cast<const char*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &png, width, height, 4, pixels, int(stride)))
        throw OutputError(path + ": cannot encode PNG");
    writeFileAtomically(path, [&](std::ostream& out) { out.write(png.data(), std::streamsize(png.size())); });
}

}  // namespace mn::app
