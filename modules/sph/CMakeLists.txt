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
# The SIMD layer: Google Highway. The sources below are each compiled once per SIMD
# target (hwy/foreach_target.h) and dispatched at run time; MN_SCALAR compiles only
# Highway's portable EMU128 target. No fused multiply-adds in them nor in the list
# build: every target must round alike (also should MN_NATIVE allow FMA).
target_link_libraries(minnaert_sph PRIVATE hwy::hwy)
# Highway 1.0.3 replaces its portable 4-lane EMU128 target by the 1-lane SCALAR one on
# GCC < 12.3 for GCC bug 106322 (vectorised 16-bit multiply-high). These loops use only
# 32-bit lanes, and the pair sums need 4 lanes on every target: keep EMU128.
target_compile_definitions(minnaert_sph PRIVATE HWY_BROKEN_EMU128=0)
if(MN_SCALAR)
  target_compile_definitions(minnaert_sph PRIVATE HWY_COMPILE_ONLY_EMU128=1)
endif()
set(MN_SPH_SIMD_SOURCES
  src/NeighbourSearchSimd.cpp        # candidate tests, full vector width
  src/solvers/DFSPH.cpp              # factor, rate and velocity pair loops (PairLanes.h)
  src/forces/Viscosity_XSPH.cpp
  src/forces/Viscosity_Thesis.cpp)
list(TRANSFORM MN_SPH_SIMD_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/NeighbourLists.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/BoundaryListCache.cpp ${MN_SPH_SIMD_SOURCES}
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
