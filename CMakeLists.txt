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

# libFuzzer harnesses of the user-controlled input readers (-DHOTM_FUZZ=ON, Clang; docs/testing.md).
if(HOTM_FUZZ)
  add_subdirectory(unit_tests/fuzz)
endif()
