# Test: install HOTM into a scratch prefix, build the example plugins and their unit tests as an outside project
# with find_package(HOTM) in Release, run the unit tests, and run inputs that name the plugin library and use its
# Types (a material, two heat fluxes and a traction).
set(_prefix ${CMAKE_BINARY_DIR}/plugin_test/install)
set(_work ${CMAKE_BINARY_DIR}/plugin_test)
set(_launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
add_test(NAME plugin_install_hotm
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_prefix})
add_test(NAME plugin_build_out_of_tree
  COMMAND ${CMAKE_COMMAND} -E env --unset=CMAKE_PREFIX_PATH
          sh -c "rm -rf '${_work}/build' && ${CMAKE_COMMAND} -S '${CMAKE_CURRENT_SOURCE_DIR}/standalone' -B '${_work}/build' -DCMAKE_PREFIX_PATH='${_prefix}' -DCMAKE_BUILD_TYPE=Release ${_launcher} >/dev/null && ${CMAKE_COMMAND} --build '${_work}/build' -j2 && test -x '${_work}/build/hotm_example_plugin_tests'")
add_test(NAME plugin_unit_tests_out_of_tree
  COMMAND ${_work}/build/hotm_example_plugin_tests)
add_test(NAME plugin_used_from_xml
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_plugin_test.sh ${_prefix}/bin/hotm ${_work}/build/libhotm_example_plugin.so
          ${CMAKE_CURRENT_SOURCE_DIR}/plugin_input.xml ${CMAKE_CURRENT_SOURCE_DIR}/plugin_mechanics.xml ${_work}/run)
set_tests_properties(plugin_install_hotm PROPERTIES FIXTURES_SETUP hotm_installed LABELS plugin)
set_tests_properties(plugin_build_out_of_tree PROPERTIES FIXTURES_REQUIRED hotm_installed FIXTURES_SETUP plugin_built LABELS plugin)
set_tests_properties(plugin_unit_tests_out_of_tree PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin)
set_tests_properties(plugin_used_from_xml PROPERTIES FIXTURES_REQUIRED "hotm_installed;plugin_built" LABELS plugin)
