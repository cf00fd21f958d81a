# A tiny project that uses an installed Minnaert through find_package, as an
# engine that plugs Minnaert in would: minnaert::runtime brings the engine and
# every module the package was built with (a package built without the runtime:
# the engine alone).
cmake_minimum_required(VERSION 3.25)
project(minnaert_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(minnaert 0.1 REQUIRED)
add_executable(consumer main.cpp)
if(TARGET minnaert::runtime)
  target_link_libraries(consumer PRIVATE minnaert::runtime)
  target_compile_definitions(consumer PRIVATE MN_CONSUMER_RUNTIME=1)
elseif(MN_EXPECT_RUNTIME)
  message(FATAL_ERROR "the installed package has no minnaert::runtime, but the build made one")
else()
  target_link_libraries(consumer PRIVATE minnaert::engine)
endif()
