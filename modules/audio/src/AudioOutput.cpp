#include "minnaert/audio/AudioOutput.h"

#include <chrono>
#include <thread>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/OpenAlOutput.h"
#include "minnaert/audio/PacedOutput.h"
#include "minnaert/audio/SdlOutput.h"
#include "minnaert/audio/WavFileOutput.h"

namespace mn::audio {

void AudioOutput::applyPriorityWhenSeen(const std::atomic<long>& tid, const AudioConfig& config,
                                        double timeout) {
    if (priority_.applied) return;  // once per output (start after stop keeps it)
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (tid.load(std::memory_order_acquire) == 0 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const long t = tid.load(std::memory_order_acquire);
    if (t == 0) {
        priority_ = PriorityResult{};
        priority_.asked = config.threadPriority;
        priority_.refused = "the device's audio thread did not run within " +
                            std::to_string(int(timeout * 1000)) + " ms: its priority is the driver's";
        return;
    }
    priority_ = applyThreadPriority(t, config.threadPriority, config.realtimePriority);
}

std::unique_ptr<AudioOutput> makeAudioOutput(AudioStream& stream) {
    switch (stream.config().output) {
        case OutputKind::Sdl: return std::make_unique<SdlOutput>(stream);
        case OutputKind::OpenAl: return std::make_unique<OpenAlOutput>(stream, stream.config().openalLoopback);
        case OutputKind::Wav: return std::make_unique<WavFileOutput>(stream, stream.config().wavPath);
        case OutputKind::Paced: return std::make_unique<PacedOutput>(stream);
        case OutputKind::None: return nullptr;
    }
    return nullptr;
}

}  // namespace mn::audio
