# The sandbox app: minnaert-sandbox (window or headless runs of a scene file).
#
# The scene loading and the engine's wiring are the runtime library's
# (minnaert::runtime, runtime/); the app adds its configuration (command line),
# its outputs (writers, progress, MP4, pictures, window UI) and main. Everything
# but main() lives in the static library mn_sandbox_core, so the tests
# (tests/sandbox) can link the output writers. The modules (and their
# MN_HAVE_<MODULE> definitions) come with the runtime; the audio module is
# required (sound.wav goes through its WAV writer, libsndfile).
find_package(CLI11 CONFIG REQUIRED)
find_package(SDL2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MN_APP_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(MN_APP_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(MN_APP_EBUR128 REQUIRED IMPORTED_TARGET libebur128)

add_library(mn_sandbox_core STATIC
  src/AppOptions.cpp
  src/AudioLoadRun.cpp
  src/Display.cpp
  src/FrameBuilder.cpp
  src/FrameCost.cpp
  src/FrameRenderer.cpp
  src/HeadlessApp.cpp
  src/Interrupt.cpp
  src/Progress.cpp
  src/WindowApp.cpp
  src/WindowUi.cpp
  src/output/AtomicFile.cpp
  src/output/BubbleEventCsv.cpp
  src/output/MetricsWriter.cpp
  src/output/Mp4Encoder.cpp
  src/output/OutputDir.cpp
  src/output/SoundReport.cpp
  src/output/VtuWriter.cpp)
target_include_directories(mn_sandbox_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mn_sandbox_core PUBLIC minnaert::runtime minnaert::flags
  CLI11::CLI11 SDL2::SDL2 PkgConfig::MN_APP_IMGUI PkgConfig::MN_APP_EPOXY
  PkgConfig::MN_APP_EBUR128)
target_compile_definitions(mn_sandbox_core PUBLIC MN_SANDBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(m sph bubbles acoustics audio surface render)
  if(TARGET minnaert::${m})
    message(STATUS "minnaert-sandbox: module ${m} linked")
  else()
    message(STATUS "minnaert-sandbox: module ${m} not present (hook left empty)")
  endif()
endforeach()

add_executable(minnaert-sandbox src/main.cpp)
target_link_libraries(minnaert-sandbox PRIVATE mn_sandbox_core)
install(TARGETS minnaert-sandbox RUNTIME DESTINATION bin)
