# A user's plugin project: builds libhotm_example_plugin.so (four example modules) against an installed HOTM, and
# its unit tests (GoogleTest), from a build directory of its own:
#   cmake -S . -B <build> -DCMAKE_PREFIX_PATH=<HOTM install prefix> -DCMAKE_BUILD_TYPE=Release
#   cmake --build <build> -j2 && ctest --test-dir <build>
cmake_minimum_required(VERSION 3.24)
project(hotm_example_plugin LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # an unoptimised plugin slows every step
endif()
find_package(HOTM 0.1 REQUIRED)
add_library(hotm_example_plugin SHARED
  ../src/LinearRampFlux.cpp
  ../src/RingLaserFlux.cpp
  ../src/LinearConductivityMaterial.cpp
  ../src/RampedPressureTraction.cpp)
target_link_libraries(hotm_example_plugin PRIVATE HOTM::hotm)

# Unit tests: an executable linked with the plugin library (its registrations run when it loads).
find_package(GTest)
if(GTest_FOUND)
  enable_testing()
  add_executable(hotm_example_plugin_tests ../tests/test_plugins.cpp)
  target_link_libraries(hotm_example_plugin_tests PRIVATE hotm_example_plugin HOTM::hotm GTest::gtest_main)
  # The linker must keep the library although no symbol of it is referenced.
  target_link_options(hotm_example_plugin_tests PRIVATE -Wl,--no-as-needed)
  add_test(NAME hotm_example_plugin_tests COMMAND hotm_example_plugin_tests)
endif()
