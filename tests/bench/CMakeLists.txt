# Tests of bench_sweep's harness: Pareto front, CSV, stability
# classifier (synthetic series and real runs), a tiny sweep and its chart.
if(TARGET mn_bench_sweep_core)
  mn_add_test(test_bench
    SOURCES test_cases.cpp test_pareto_csv.cpp test_stability.cpp test_sweep_output.cpp
    LIBS mn_bench_sweep_core
    LABELS bench)
  # The validation cases in --quick form, each with an error bound against its
  # reference (`ctest -L bench_validation`; `-L bench` matches it too).
  mn_add_test(test_bench_validation
    SOURCES test_validation.cpp
    LIBS mn_bench_sweep_core
    LABELS bench_validation)
endif()
