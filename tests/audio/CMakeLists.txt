find_package(SDL2 CONFIG REQUIRED)
find_package(OpenAL REQUIRED)
mn_add_test(test_audio
  SOURCES
    test_mixer.cpp
    test_stream.cpp
    test_waves.cpp
    test_outputs.cpp
    test_config.cpp
    test_realtime.cpp
    test_load.cpp
    test_bubble_voices.cpp
  LIBS minnaert::audio OpenAL::OpenAL ${CMAKE_DL_LIBS}
  LABELS audio)
target_include_directories(test_audio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
