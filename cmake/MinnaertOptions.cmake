# Compile flags shared by every Minnaert target: mn_configure_target(<target>).
add_library(mn_flags INTERFACE)
add_library(minnaert::flags ALIAS mn_flags)
target_compile_options(mn_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra>
  # GCC vectorises sqrtf only without errno; see docs/ARCHITECTURE.md (performance notes).
  $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno -fno-trapping-math>)
if(MN_NATIVE)
  target_compile_options(mn_flags INTERFACE -march=native)
endif()
if(MN_SANITIZE_ADDRESS)
  target_compile_options(mn_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(mn_flags INTERFACE -fsanitize=address,undefined)
endif()
if(MN_SANITIZE_THREAD)
  target_compile_options(mn_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(mn_flags INTERFACE -fsanitize=thread)
endif()
if(MN_TRACE)
  target_compile_definitions(mn_flags INTERFACE MN_TRACE_ENABLED=1)
else()
  target_compile_definitions(mn_flags INTERFACE MN_TRACE_ENABLED=0)
endif()
install(TARGETS mn_flags EXPORT minnaertTargets)

# mn_add_module(<name> SOURCES ... LIBS ...): a module library minnaert_<name>,
# alias minnaert::<name>, public headers under modules/<name>/include.
function(mn_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(minnaert_${name} ${M_SOURCES})
  add_library(minnaert::${name} ALIAS minnaert_${name})
  set_target_properties(minnaert_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(minnaert_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(minnaert_${name} PUBLIC minnaert::engine ${M_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  install(TARGETS minnaert_${name} EXPORT minnaertTargets
    ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
  install(DIRECTORY include/ DESTINATION include)
endfunction()
