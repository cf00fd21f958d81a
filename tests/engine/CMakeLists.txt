mn_add_test(test_engine
  SOURCES test_access.cpp test_job_graph.cpp test_job_system.cpp test_storage.cpp test_trace_jobs.cpp test_config.cpp test_engine.cpp
  LIBS minnaert::engine)
# The concurrency tests on plain std::threads: what CI also runs under
# ThreadSanitizer. (Debian's libtbb is not TSan-instrumented, so TSan cannot
# see TBB's own synchronisation; the TBB job system is tested in test_engine.)
mn_add_test(test_engine_concurrency SOURCES test_ring.cpp test_trace.cpp
  LIBS minnaert::engine LABELS concurrency)
