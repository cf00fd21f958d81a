# bench_bubbles: clustering + tracking (+ sub-grid) time against air particle count,
# and (when the sph module is built) one SPH step at the same particle count.
find_package(CLI11 CONFIG REQUIRED)
add_executable(bench_bubbles bench_bubbles.cpp)
target_link_libraries(bench_bubbles PRIVATE minnaert::bubbles minnaert::flags CLI11::CLI11)
if(TARGET minnaert::sph)
  target_link_libraries(bench_bubbles PRIVATE minnaert::sph)
  target_compile_definitions(bench_bubbles PRIVATE MN_BENCH_WITH_SPH=1)
endif()
