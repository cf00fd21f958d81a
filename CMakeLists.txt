cmake_minimum_required(VERSION 3.25)
project(minnaert VERSION 0.1.0 LANGUAGES C CXX)

# Release by default (a single-config generator with no build type given).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MN_SANITIZE_ADDRESS "Build with AddressSanitizer and UBSan" OFF)
option(MN_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(MN_TRACE "Compile trace zones in (off: they compile to nothing)" ON)
option(MN_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(MN_SCALAR "SPH module: its SIMD loops on Highway's portable EMU128 target only (tests that path)" OFF)
option(MN_BUILD_TESTS "Build the doctest suite" ON)
option(MN_BUILD_SANDBOX "Build the sandbox app and benchmarks" ON)

if(MN_SANITIZE_ADDRESS AND MN_SANITIZE_THREAD)
  message(FATAL_ERROR "MN_SANITIZE_ADDRESS and MN_SANITIZE_THREAD cannot be combined")
endif()

include(cmake/MinnaertOptions.cmake)

find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
# Google Highway (libhwy-dev): the SPH hot loops' SIMD layer, dispatched at run time.
find_package(hwy CONFIG REQUIRED)

add_subdirectory(engine)

# Modules: each one links the engine and what it really uses. The engine never
# includes a module.
set(MN_MODULES "sph;acoustics;bubbles;audio;surface;render" CACHE STRING
  "Modules to build (a subset builds faster; the engine is always built)")
foreach(m IN LISTS MN_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/modules/${m}/CMakeLists.txt)
    add_subdirectory(modules/${m})
  endif()
endforeach()

# The scene-to-engine wiring (scene files, the runner, render preparation): above
# the modules, below the sandbox; installed for engines that embed Minnaert. It
# needs the sph module; the other modules are optional.
option(MN_BUILD_RUNTIME "Build the runtime library (needs the sph module)" ON)
if(MN_BUILD_RUNTIME AND TARGET minnaert_sph)
  add_subdirectory(runtime)
elseif(MN_BUILD_RUNTIME)
  message(STATUS "minnaert runtime: not built (needs the sph module)")
endif()

if(MN_BUILD_SANDBOX)
  add_subdirectory(sandbox)
endif()

if(MN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/MinnaertInstall.cmake)
