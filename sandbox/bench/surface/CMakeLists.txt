find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_surface bench_surface.cpp)
target_link_libraries(bench_surface PRIVATE minnaert::surface minnaert::flags CLI11::CLI11)
