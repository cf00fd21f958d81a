#include "minnaert/audio/WavFile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <sndfile.h>

namespace mn::audio {

WavData readWav(const std::string& path) {
    SF_INFO info{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
    if (!f) throw std::runtime_error("readWav: cannot open '" + path + "': " + sf_strerror(nullptr));
    WavData d;
    d.channels = info.channels;
    d.sampleRate = info.samplerate;
    if (d.channels <= 0 || d.sampleRate <= 0 || info.frames < 0) {
        sf_close(f);
        throw std::runtime_error("readWav: '" + path + "' has no valid audio format");
    }
    d.samples.resize(std::size_t(info.frames) * std::size_t(info.channels));
    const sf_count_t got = sf_readf_float(f, d.samples.data(), info.frames);
    sf_close(f);
    d.samples.resize(std::size_t(got) * std::size_t(info.channels));
    return d;
}

void writeWav(const std::string& path, std::span<const float> interleaved, int channels, int sampleRate, bool pcm16) {
    WavWriter w(path, channels, sampleRate, pcm16);
    w.write(interleaved);
    w.close();
}

WavWriter::WavWriter(const std::string& path, int channels, int sampleRate, WavFormat format)
    : channels_(channels), sampleRate_(sampleRate), path_(path) {
    const bool pcm16 = format.pcm16;
    if (channels <= 0 || sampleRate <= 0)
        throw std::invalid_argument("WavWriter '" + path + "': channels and sample rate must be > 0");
    const std::filesystem::path p(path);
    if (p.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(p.parent_path(), ec);
    }
    SF_INFO info{};
    info.channels = channels;
    info.samplerate = sampleRate;
    info.format = SF_FORMAT_WAV | (pcm16 ? SF_FORMAT_PCM_16 : SF_FORMAT_FLOAT);
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    if (!f) throw std::runtime_error("WavWriter: cannot create '" + path + "': " + sf_strerror(nullptr));
    if (format.headerAlwaysCurrent) sf_command(f, SFC_SET_UPDATE_HEADER_AUTO, nullptr, SF_TRUE);
    if (pcm16) sf_command(f, SFC_SET_CLIPPING, nullptr, SF_TRUE);
    file_ = f;
}

WavWriter::~WavWriter() { close(); }

void WavWriter::write(std::span<const float> interleaved) {
    if (!file_) throw std::logic_error("WavWriter '" + path_ + "': write after close");
    if (interleaved.empty()) return;
    for (float x : interleaved) peak_ = std::max(peak_, std::fabs(x));
    const sf_count_t frames = sf_count_t(interleaved.size() / std::size_t(channels_));
    const sf_count_t put = sf_writef_float(static_cast<SNDFILE*>(file_), interleaved.data(), frames);
    if (put != frames)
        throw std::runtime_error("WavWriter '" + path_ + "': write failed: " +
                                 sf_strerror(static_cast<SNDFILE*>(file_)));
    frames_ += std::uint64_t(put);
}

void WavWriter::close() {
    if (file_) {
        sf_write_sync(static_cast<SNDFILE*>(file_));
        sf_close(static_cast<SNDFILE*>(file_));
    }
    file_ = nullptr;
}

}  // namespace mn::audio
