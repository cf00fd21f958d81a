# Renderer (OpenGL 3.3 core through libepoxy, contexts from SDL2) and headless
# capture (SDL offscreen driver + FBO; PNG written by libpng, read by stb_image).
find_package(SDL2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MN_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(MN_STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(MN_PNG REQUIRED IMPORTED_TARGET libpng)

# Shaders are loaded from files at run time (so they can be edited and
# reloaded); a copy is embedded in the library as the last fallback, so a
# program run from any working directory, installed or not, finds them.
set(MN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
file(GLOB MN_SHADER_FILES CONFIGURE_DEPENDS
  ${MN_SHADER_DIR}/*.vert ${MN_SHADER_DIR}/*.frag ${MN_SHADER_DIR}/*.glsl)
set(MN_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
add_custom_command(OUTPUT ${MN_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${MN_SHADER_DIR} -DOUTPUT=${MN_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${MN_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

mn_add_module(render
  SOURCES
    src/ContainerMesh.cpp
    src/CubeMap.cpp
    src/GlContext.cpp
    src/Image.cpp
    src/OrbitCamera.cpp
    src/ParticleColors.cpp
    src/RenderConfig.cpp
    src/Renderer.cpp
    src/ShaderLibrary.cpp
    src/ShaderProgram.cpp
    ${MN_EMBEDDED_SHADERS}
  PRIVATE_LIBS SDL2::SDL2 PkgConfig::MN_EPOXY PkgConfig::MN_STB PkgConfig::MN_PNG)
target_compile_definitions(minnaert_render PRIVATE
  MN_SHADER_SOURCE_DIR="${MN_SHADER_DIR}"
  MN_SHADER_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/share/minnaert/shaders")
install(DIRECTORY ${MN_SHADER_DIR}/ DESTINATION share/minnaert/shaders)
target_include_directories(minnaert_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
