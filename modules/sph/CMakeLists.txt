# The SPH module. Sources are globbed so new forces/solvers (one file each, e.g.
# src/forces/SurfaceTension_Thesis.cpp) need no CMake edit: add the file and one
# line in src/forces/ForceRegistry.cpp (or src/solvers/SolverRegistry.cpp).
file(GLOB MN_SPH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
# MN_SPH_CORE_ONLY: build only the single-phase core (for working on it while
# the two-phase sources are in flux). Off by default.
option(MN_SPH_CORE_ONLY "Build the SPH module without src/twophase and the two-phase forces" OFF)
if(MN_SPH_CORE_ONLY)
  list(FILTER MN_SPH_SOURCES EXCLUDE REGEX "/src/twophase/")
  list(FILTER MN_SPH_SOURCES EXCLUDE REGEX "/src/forces/(SurfaceTension|Buoyancy|Drag)_")
endif()
mn_add_module(sph SOURCES ${MN_SPH_SOURCES})
target_include_directories(minnaert_sph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The fluid lists' 16-lane tests (src/NeighbourListsAvx512.cpp; its own functions get
# the AVX-512 target by pragma, and the build takes them at run time only on a CPU that
# has it). No fused multiply-adds in the list files: the distances must round alike in
# every path (also should MN_NATIVE allow FMA).
set(MN_SPH_USE_AVX512 OFF)
if(NOT MN_SCALAR AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(MN_SPH_USE_AVX512 ON)
endif()
target_compile_definitions(minnaert_sph PRIVATE MN_SPH_AVX512=$<BOOL:${MN_SPH_USE_AVX512}>)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/NeighbourLists.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/BoundaryListCache.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/NeighbourListsAvx512.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
