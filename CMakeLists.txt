cmake_minimum_required(VERSION 3.24)
# project() must precede find_package(Trilinos): otherwise Debian's multiarch prefix is not searched.
project(HOTM VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)   # Kokkos warns and forces it otherwise
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/packages/hotm/cmake)
include(HotmDependencies)
include(HotmSanitize)   # -DHOTM_SANITIZE=..., -DHOTM_FUZZ=ON (docs/testing.md)

option(HOTM_ENABLE_TESTS "Build unit tests and verification suites" ON)

add_subdirectory(packages/hotm)
add_subdirectory(drivers)

if(HOTM_ENABLE_TESTS)
  enable_testing()
  include(HotmTesting)
  add_subdirectory(unit_tests)
  add_subdirectory(verification)
  add_subdirectory(examples/plugin)   # registers the out-of-tree plugin test only
  add_subdirectory(bench)             # the benchmarks' smoke test
endif()

# Package config so that find_package(HOTM) works outside the tree.
include(CMakePackageConfigHelpers)
configure_package_config_file(packages/hotm/cmake/HOTMConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/HOTMConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HOTM)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/HOTMConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/HOTMConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/HOTMConfigVersion.cmake
              packages/hotm/cmake/HotmDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HOTM)
install(EXPORT HOTMTargets NAMESPACE HOTM:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HOTM)


# The sanitizer stage of scripts/hotm-test (-DHOTM_SANITIZE=..., ctest label `sanitize`; docs/testing.md): the
# unit tests of the input paths in a binary of their own (all the unit tests do not fit CI's time for this stage)
# and the bad-input corpus on 1 rank. A sanitizer report exits 86 (a code HOTM never uses), so it fails the test.
if(HOTM_SANITIZE AND HOTM_ENABLE_TESTS)
  set(HOTM_SANITIZER_ENV
    "ASAN_OPTIONS=detect_leaks=0:detect_odr_violation=0:exitcode=86:print_summary=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMP_NUM_THREADS=1")
  find_package(GTest REQUIRED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_executable(hotm_unit_tests_inputs unit_tests/unit_test_main.cpp
    unit_tests/core/ut_ParameterSchema.cpp unit_tests/core/ut_Registry.cpp
    unit_tests/io/ut_Checkpoint.cpp unit_tests/io/ut_RunDirectory.cpp unit_tests/io/ut_XdmfEscaping.cpp
    unit_tests/mesh/ut_GmshReader.cpp unit_tests/mesh/ut_MeshOverlap.cpp unit_tests/mesh/ut_PowderBedMesh.cpp
    unit_tests/materials/ut_PropertyTable.cpp unit_tests/boundary/ut_HeatFluxes.cpp)
  target_link_libraries(hotm_unit_tests_inputs PRIVATE hotm GTest::gtest)
  target_compile_definitions(hotm_unit_tests_inputs PRIVATE HOTM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/unit_tests/data")
  add_dependencies(hotm_unit_tests_inputs hotm_exe hotm_test_plugin hotm_test_plugin_other_stamp)
  # What the stage builds (the fuzz harnesses join it with HOTM_FUZZ: their corpora are replayed under the sanitizers).
  add_custom_target(hotm_sanitize_stage)
  add_dependencies(hotm_sanitize_stage hotm_unit_tests_inputs)
  # Left out: the cases of those files that mesh or integrate (no input read), a third of the binary's time.
  add_test(NAME sanitize_unit_inputs COMMAND $<TARGET_FILE:hotm_unit_tests_inputs>
           "--gtest_filter=-PowderBedGeometry.BodiesVolumesAndTheGap:GradedBox.*:MeshSizeField.*:HeatFluxes.LaserShadows:HeatFluxes.SuperGaussianNormalisation:HeatFluxes.GaussianTruncatedPowerOnPlane:HeatFluxes.GaussianTiltedPlaneUsesProjectedArea:HeatFluxes.StepAveragedLoadsDepositTheStepsEnergy:PropertyTable.IntegralIsExact"
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/unit_tests)
  add_test(NAME sanitize_bad_inputs_np1
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/unit_tests/bad_inputs/run_bad_inputs.py
            $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR}/unit_tests/bad_inputs)
  set_tests_properties(sanitize_unit_inputs sanitize_bad_inputs_np1 PROPERTIES LABELS sanitize)
  set_tests_properties(sanitize_unit_inputs PROPERTIES ENVIRONMENT "${HOTM_SANITIZER_ENV}")
  set_tests_properties(sanitize_bad_inputs_np1 PROPERTIES ENVIRONMENT "${HOTM_SANITIZER_ENV};HOTM_TEST_PLUGIN_DIR=$<TARGET_FILE_DIR:hotm_test_plugin>;HOTM_LIBRARY=$<TARGET_FILE:hotm>")
endif()

# libFuzzer harnesses of the user-controlled input readers (-DHOTM_FUZZ=ON, Clang; docs/testing.md).
if(HOTM_FUZZ)
  add_subdirectory(unit_tests/fuzz)
endif()
