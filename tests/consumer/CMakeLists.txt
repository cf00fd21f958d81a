# Installs this build into a scratch prefix, then configures, builds and runs
# tests/consumer/project against it with find_package(minnaert): the engine
# alone, then three frames of scenes/default.json through minnaert::runtime.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(cbuild ${CMAKE_CURRENT_BINARY_DIR}/build)
set(expect_runtime OFF)
if(TARGET minnaert_runtime)
  set(expect_runtime ON)
endif()
add_test(NAME consumer.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
add_test(NAME consumer.configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${cbuild}
          -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DMN_EXPECT_RUNTIME=${expect_runtime})
add_test(NAME consumer.build COMMAND ${CMAKE_COMMAND} --build ${cbuild} -j2)
add_test(NAME consumer.run COMMAND ${cbuild}/consumer ${PROJECT_SOURCE_DIR}/scenes/default.json)
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP consumer_installed)
set_tests_properties(consumer.configure PROPERTIES FIXTURES_REQUIRED consumer_installed FIXTURES_SETUP consumer_configured)
set_tests_properties(consumer.build PROPERTIES FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built)
set_tests_properties(consumer.run PROPERTIES FIXTURES_REQUIRED consumer_built PASS_REGULAR_EXPRESSION "consumer: all checks passed"
  LABELS consumer)
