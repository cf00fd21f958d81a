#include "minnaert/audio/SdlOutput.h"

#include <SDL.h>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/Realtime.h"

namespace mn::audio {

SdlOutput::SdlOutput(AudioStream& stream) : stream_(stream) {
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0)
        throw AudioDeviceError(std::string("SDL audio: cannot initialise (") + SDL_GetError() +
                               "); headless runs need SDL_AUDIODRIVER=dummy or disk, or choose audio.output \"wav\"/\"none\"");
    const AudioConfig& c = stream.config();
    SDL_AudioSpec want{}, have{};
    want.freq = c.sampleRate;
    want.format = AUDIO_F32SYS;
    want.channels = 2;
    want.samples = std::uint16_t(c.bufferFrames);
    want.callback = &SdlOutput::callback;
    want.userdata = this;
    device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
    if (device_ == 0) {
        const std::string why = SDL_GetError();
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        throw AudioDeviceError("SDL audio: cannot open an output device (" + why + ")");
    }
    frames_ = have.samples;
    rate_ = have.freq;
    const char* d = SDL_GetCurrentAudioDriver();
    driver_ = d ? d : "?";
}

SdlOutput::~SdlOutput() {
    if (device_) {
        SDL_CloseAudioDevice(device_);  // waits for a running callback
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
    }
}

void SdlOutput::callback(void* user, std::uint8_t* stream, int bytes) {
    auto* self = static_cast<SdlOutput*>(user);
    // Once: the thread id, for start() to set this thread's priority (a syscall on the first call only).
    if (self->tid_.load(std::memory_order_relaxed) == 0)
        self->tid_.store(currentThreadId(), std::memory_order_release);
    self->stream_.render(reinterpret_cast<float*>(stream), bytes / int(2 * sizeof(float)));
}

void SdlOutput::start() {
    SDL_PauseAudioDevice(device_, 0);
    applyPriorityWhenSeen(tid_, stream_.config());
}
void SdlOutput::stop() {
    if (device_) SDL_PauseAudioDevice(device_, 1);
}

std::string SdlOutput::description() const {
    return "SDL2 audio (driver " + driver_ + ", " + std::to_string(rate_) + " Hz, " + std::to_string(frames_) +
           " frames per callback, audio thread " + priority_.text() + ")";
}

}  // namespace mn::audio
