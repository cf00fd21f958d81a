mn_add_test(test_surface
  SOURCES
    MarchingCubesTest.cpp
    ParticleSurfaceTest.cpp
    SurfaceConfigTest.cpp
    DiffuseParticlesTest.cpp
    MeshExportTest.cpp
    MeshSmoothingTest.cpp
    SurfaceModuleTest.cpp
    GridFieldTest.cpp
  LIBS minnaert::surface
  LABELS surface)
# the case-table test reads the module's private table header
target_include_directories(test_surface PRIVATE ${PROJECT_SOURCE_DIR}/modules/surface/src)
