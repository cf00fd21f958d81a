# The sandbox app: minnaert-sandbox (window or headless runs of a scene file).
#
# Everything but main() lives in the static library mn_sandbox_core, so the
# tests (tests/sandbox) can link the output writers and the scene loader.
# Modules are optional: each one that exists is linked and switched on with a
# MN_HAVE_<MODULE> definition; a missing one leaves its hook empty. The audio
# module is required (sound.wav goes through its WAV writer, libsndfile).
find_package(CLI11 CONFIG REQUIRED)
find_package(SDL2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MN_APP_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(MN_APP_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(MN_APP_EBUR128 REQUIRED IMPORTED_TARGET libebur128)

add_library(mn_sandbox_core STATIC
  src/AppOptions.cpp
  src/AudioLoadRun.cpp
  src/AudioPipeline.cpp
  src/BubblePipeline.cpp
  src/Display.cpp
  src/FrameBuilder.cpp
  src/FrameCost.cpp
  src/FrameRenderer.cpp
  src/HeadlessApp.cpp
  src/Interrupt.cpp
  src/ModuleConfigs.cpp
  src/ParticleBudget.cpp
  src/Plausibility.cpp
  src/Progress.cpp
  src/RunConfig.cpp
  src/Scene.cpp
  src/SceneRunner.cpp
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
target_link_libraries(mn_sandbox_core PUBLIC minnaert::engine minnaert::flags
  CLI11::CLI11 SDL2::SDL2 PkgConfig::MN_APP_IMGUI PkgConfig::MN_APP_EPOXY
  PkgConfig::MN_APP_EBUR128)
target_compile_definitions(mn_sandbox_core PUBLIC MN_SANDBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(m sph bubbles acoustics audio surface render)
  if(TARGET minnaert::${m})
    string(TOUPPER ${m} M)
    target_link_libraries(mn_sandbox_core PUBLIC minnaert::${m})
    target_compile_definitions(mn_sandbox_core PUBLIC MN_HAVE_${M}=1)
    message(STATUS "minnaert-sandbox: module ${m} linked")
  else()
    message(STATUS "minnaert-sandbox: module ${m} not present (hook left empty)")
  endif()
endforeach()

# The sweep bench's stability classifier (sandbox/bench/sweep) for metrics.json's verdict.
if(TARGET mn_bench_stability)
  target_link_libraries(mn_sandbox_core PUBLIC mn_bench_stability)
  target_compile_definitions(mn_sandbox_core PUBLIC MN_HAVE_STABILITY=1)
endif()

add_executable(minnaert-sandbox src/main.cpp)
target_link_libraries(minnaert-sandbox PRIVATE mn_sandbox_core)
install(TARGETS minnaert-sandbox RUNTIME DESTINATION bin)
