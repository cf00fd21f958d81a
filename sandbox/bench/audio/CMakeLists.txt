find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_audio bench_audio.cpp)
target_link_libraries(bench_audio PRIVATE minnaert::audio minnaert::flags CLI11::CLI11)
