# Liquid surface extraction: sparse parallel Marching Cubes of the particles'
# normalised density field, mesh export (PLY, OBJ), diffuse spray/foam/bubble
# particles (Ihmsen et al. 2012). See docs/SURFACE.md, docs/RENDER.md.
mn_add_module(surface
  SOURCES
    src/BlockMesher.cpp
    src/DiffuseParticles.cpp
    src/ImplicitSurface.cpp
    src/MarchingCubesTables.cpp
    src/MeshExport.cpp
    src/MeshMeasures.cpp
    src/MeshSmoothing.cpp
    src/SurfaceExtractor.cpp
    src/SurfaceModule.cpp
    src/SurfaceSettings.cpp)
