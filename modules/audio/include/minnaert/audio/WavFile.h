#pragma once
// WAV reading and writing through libsndfile: the project's one WAV path (the
// recorder, the offline output, the app's sound.wav, the wave bank's tables).
// Not for the audio thread (I/O).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mn::audio {

struct WavData {
    std::vector<float> samples;  // interleaved, channels per frame
    int channels = 0;
    int sampleRate = 0;
    std::size_t frames() const { return channels ? samples.size() / std::size_t(channels) : 0; }
};

// Throws std::runtime_error naming the file and libsndfile's reason.
WavData readWav(const std::string& path);

// 32-bit float WAV (or 16-bit PCM when pcm16). Creates parent directories.
void writeWav(const std::string& path, std::span<const float> interleaved, int channels, int sampleRate,
              bool pcm16 = false);

struct WavFormat {
    bool pcm16 = false;  // 16-bit PCM, float input in [-1, 1] scaled to full range and clipped; else 32-bit float
    // Rewrite the header after every write (SFC_SET_UPDATE_HEADER_AUTO): a run that
    // fails or is interrupted before close() leaves a valid file with the sound so far.
    bool headerAlwaysCurrent = false;
};

// An open WAV file written in pieces (the recorder's writer thread, the app's sound.wav).
// Throws std::runtime_error naming the file when it cannot be created or written.
class WavWriter {
public:
    WavWriter(const std::string& path, int channels, int sampleRate, WavFormat format);
    WavWriter(const std::string& path, int channels, int sampleRate, bool pcm16 = false)
        : WavWriter(path, channels, sampleRate, WavFormat{.pcm16 = pcm16}) {}
    ~WavWriter();
    WavWriter(const WavWriter&) = delete;
    WavWriter& operator=(const WavWriter&) = delete;
    // Interleaved samples, a multiple of channels() long (an empty span writes nothing).
    void write(std::span<const float> interleaved);
    void close();
    std::uint64_t framesWritten() const { return frames_; }
    int channels() const { return channels_; }
    int sampleRate() const { return sampleRate_; }
    float peak() const { return peak_; }  // largest |sample| written (before clipping)
    const std::string& path() const { return path_; }

private:
    void* file_ = nullptr;  // SNDFILE*
    int channels_ = 0, sampleRate_ = 0;
    std::uint64_t frames_ = 0;
    float peak_ = 0;
    std::string path_;
};

}  // namespace mn::audio
