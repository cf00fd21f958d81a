find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE minnaert::engine CLI11::CLI11)
