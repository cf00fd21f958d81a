# A tiny project that uses an installed Minnaert through find_package, as an
# engine that plugs Minnaert in would: minnaert::runtime brings the engine and
# every module the package was built with.
cmake_minimum_required(VERSION 3.25)
project(minnaert_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(minnaert 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE minnaert::runtime)
