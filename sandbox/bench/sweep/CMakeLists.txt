# bench_sweep: speed against accuracy across the modules (docs/BENCHMARKS.md, docs/VALIDATION.md).
# Everything but main() is the static library mn_bench_sweep_core, which the
# tests (tests/bench) link and which other tests may reuse (StabilityClassifier.h,
# Pareto.h, CaseRunner.h).
find_package(CLI11 CONFIG REQUIRED)
# The stability classifier alone (no module dependency): the sandbox app links it
# too, for the verdict in its metrics.json.
add_library(mn_bench_stability STATIC StabilityClassifier.cpp)
target_include_directories(mn_bench_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mn_bench_stability PRIVATE minnaert::flags)
add_library(mn_bench_sweep_core STATIC
  CaseRunner.cpp
  ImpactValidation.cpp
  Csv.cpp
  DropValidation.cpp
  KnobSection.cpp
  LaplaceValidation.cpp
  Pareto.cpp
  ScalingSection.cpp
  Scenes.cpp
  SoundSection.cpp
  StabilitySection.cpp
  SweepSection.cpp
  RiseValidation.cpp
  ValidationSection.cpp
  VoiceValidation.cpp)
target_include_directories(mn_bench_sweep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mn_bench_sweep_core PUBLIC mn_bench_stability minnaert::sph minnaert::flags)
foreach(m bubbles audio surface)
  string(TOUPPER ${m} M)
  if(TARGET minnaert_${m})
    target_link_libraries(mn_bench_sweep_core PUBLIC minnaert::${m})
    target_compile_definitions(mn_bench_sweep_core PUBLIC MN_SWEEP_HAVE_${M}=1)
  else()
    target_compile_definitions(mn_bench_sweep_core PUBLIC MN_SWEEP_HAVE_${M}=0)
  endif()
endforeach()

add_executable(bench_sweep main.cpp)
target_link_libraries(bench_sweep PRIVATE mn_bench_sweep_core CLI11::CLI11)
