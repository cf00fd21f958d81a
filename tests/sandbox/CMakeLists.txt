# Sandbox tests: the output writers and scene loading as units, and the
# minnaert-sandbox executable run as a child process (shipped scenes headless,
# bad scene files, an interrupted run). The output checks read PNG with
# stb_image and WAV with libsndfile, as a user's tools would.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MN_TEST_SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(MN_TEST_STB REQUIRED IMPORTED_TARGET stb)
mn_add_test(test_sandbox
  SOURCES
    ChildProcess.cpp
    OutputChecks.cpp
    test_outputs.cpp
    test_sound_report.cpp
    test_scene_loading.cpp
    test_runs.cpp
    test_graph_doc.cpp
    test_access_scenes.cpp
    test_render_prep.cpp
    test_behaviour.cpp
    test_audio_pipeline.cpp
    test_bad_input.cpp
    test_audio_load.cpp
    test_surface_grid.cpp
  LIBS mn_sandbox_core PkgConfig::MN_TEST_SNDFILE PkgConfig::MN_TEST_STB
  LABELS sandbox)
add_dependencies(test_sandbox minnaert-sandbox)
target_compile_definitions(test_sandbox PRIVATE
  MN_SANDBOX_EXE="$<TARGET_FILE:minnaert-sandbox>"
  MN_SANDBOX_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")

# The fuzzing of issue 21 (mutated shipped scenes and command lines, each run
# under a time limit): its own executable so `ctest -L fuzz` runs it alone.
mn_add_test(test_sandbox_fuzz
  SOURCES
    ChildProcess.cpp
    OutputChecks.cpp
    test_fuzz.cpp
  LIBS mn_sandbox_core PkgConfig::MN_TEST_SNDFILE PkgConfig::MN_TEST_STB
  LABELS fuzz)
add_dependencies(test_sandbox_fuzz minnaert-sandbox)
target_compile_definitions(test_sandbox_fuzz PRIVATE
  MN_SANDBOX_EXE="$<TARGET_FILE:minnaert-sandbox>"
  MN_SANDBOX_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
