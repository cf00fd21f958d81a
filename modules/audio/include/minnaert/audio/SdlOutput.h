#pragma once
// SDL2 audio device whose callback runs AudioStream::render (float32 stereo,
// config.sampleRate, config.bufferFrames; SDL converts if the device differs).
// Headless: SDL_AUDIODRIVER=dummy (real-time pace) or disk (SDL_DISKAUDIOFILE).
// No driver or device: AudioDeviceError naming SDL's reason.
// The callback thread is SDL's: its first call stores its thread id, and start()
// applies the priority policy to it (AudioOutput::priority()).
#include <atomic>
#include <cstdint>

#include "minnaert/audio/AudioOutput.h"

namespace mn::audio {

class SdlOutput final : public AudioOutput {
public:
    explicit SdlOutput(AudioStream& stream);
    ~SdlOutput() override;
    SdlOutput(const SdlOutput&) = delete;
    SdlOutput& operator=(const SdlOutput&) = delete;
    void start() override;
    void stop() override;
    std::string description() const override;
    int deviceFrames() const { return frames_; }

private:
    static void callback(void* user, std::uint8_t* stream, int bytes);
    AudioStream& stream_;
    std::uint32_t device_ = 0;
    int frames_ = 0, rate_ = 0;
    std::string driver_;
    std::atomic<long> tid_{0};  // SDL's callback thread, stored by its first call
};

}  // namespace mn::audio
