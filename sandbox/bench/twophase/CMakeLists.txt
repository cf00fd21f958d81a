find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_twophase bench_twophase.cpp)
target_link_libraries(bench_twophase PRIVATE minnaert::sph minnaert::flags CLI11::CLI11)
target_compile_definitions(bench_twophase PRIVATE MN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
