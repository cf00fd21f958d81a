add_library(minnaert_engine
  src/Access.cpp
  src/Config.cpp
  src/Engine.cpp
  src/JobGraph.cpp
  src/JobSystem.cpp
  src/Storage.cpp
  src/Trace.cpp)
add_library(minnaert::engine ALIAS minnaert_engine)
set_target_properties(minnaert_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(minnaert_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(minnaert_engine PUBLIC TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json mn_flags)
install(TARGETS minnaert_engine EXPORT minnaertTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
