find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_render bench_render.cpp PoolScene.cpp)
target_link_libraries(bench_render PRIVATE minnaert::render minnaert::flags CLI11::CLI11)
