# minnaert::runtime: the scene-to-engine wiring an engine that embeds Minnaert
# links (docs/ARCHITECTURE.md "Embedding"). It reads a scene file (JSON -> Scene,
# every module's section), builds the engine with every module the scene
# switches on (SceneRunner), steps frames, runs the sound (AudioPipeline) and
# prepares what the renderer draws (the frame system render.prepare).
# Each module that is built is linked and switched on with MN_HAVE_<MODULE>
# (public: the headers hold a module's config only when it is there).
add_library(minnaert_runtime
  src/AudioPipeline.cpp
  src/BubblePipeline.cpp
  src/ModuleConfigs.cpp
  src/ParticleBudget.cpp
  src/Plausibility.cpp
  src/RunConfig.cpp
  src/Scene.cpp
  src/SceneRunner.cpp)
add_library(minnaert::runtime ALIAS minnaert_runtime)
set_target_properties(minnaert_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(minnaert_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(minnaert_runtime PUBLIC minnaert::engine nlohmann_json::nlohmann_json
  PRIVATE minnaert::flags)
foreach(m sph bubbles acoustics audio surface render)
  if(TARGET minnaert::${m})
    string(TOUPPER ${m} M)
    target_link_libraries(minnaert_runtime PUBLIC minnaert::${m})
    target_compile_definitions(minnaert_runtime PUBLIC MN_HAVE_${M}=1)
  endif()
endforeach()
if(TARGET minnaert::render AND TARGET minnaert::sph)
  target_sources(minnaert_runtime PRIVATE src/RenderPrep.cpp)
endif()
# The run's stability verdict (Plausibility) uses the sweep bench's classifier,
# which has no dependency; it is compiled in so that the installed library is
# whole.
set(MN_STABILITY_DIR ${PROJECT_SOURCE_DIR}/sandbox/bench/sweep)
if(EXISTS ${MN_STABILITY_DIR}/StabilityClassifier.cpp)
  target_sources(minnaert_runtime PRIVATE ${MN_STABILITY_DIR}/StabilityClassifier.cpp)
  target_include_directories(minnaert_runtime PRIVATE ${MN_STABILITY_DIR})
  target_compile_definitions(minnaert_runtime PRIVATE MN_HAVE_STABILITY=1)
endif()
install(TARGETS minnaert_runtime EXPORT minnaertTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
