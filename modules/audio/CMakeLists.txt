# Audio: wave-table voices, mixer, outputs (SDL2, OpenAL Soft, WAV). It
# consumes mn::audio::VoiceEvent; when the bubbles module is built it also has
# the bubble-to-voice mapping (BubbleVoices.h) and links minnaert::bubbles.
find_package(SDL2 CONFIG REQUIRED)
find_package(OpenAL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)

mn_add_module(audio
  SOURCES
    src/AudioConfig.cpp
    src/AudioOutput.cpp
    src/AudioStream.cpp
    src/LatencyHistogram.cpp
    src/LiveClock.cpp
    src/Limiter.cpp
    src/Mixer.cpp
    src/OpenAlOutput.cpp
    src/PacedOutput.cpp
    src/PopModel.cpp
    src/Realtime.cpp
    src/SdlOutput.cpp
    src/SimClock.cpp
    src/Spatial.cpp
    src/WaveBank.cpp
    src/WaveTable.cpp
    src/WavFile.cpp
    src/WavFileOutput.cpp
    src/WavRecorder.cpp
  LIBS Threads::Threads
  PRIVATE_LIBS SDL2::SDL2 OpenAL::OpenAL PkgConfig::SNDFILE)
if(TARGET minnaert_bubbles)
  target_sources(minnaert_audio PRIVATE src/BubbleVoices.cpp src/VoiceModule.cpp)
  target_link_libraries(minnaert_audio PUBLIC minnaert::bubbles)
  target_compile_definitions(minnaert_audio PUBLIC MN_AUDIO_HAS_BUBBLE_VOICES=1)
endif()
# The mixer's inner loops: let GCC vectorise them at -O2 too.
set_source_files_properties(src/Mixer.cpp PROPERTIES COMPILE_OPTIONS "-O3")
